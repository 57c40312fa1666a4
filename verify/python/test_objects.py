"""natgrad's value types as Python objects: each pickles back to an equal object (the same
references to the last bit, so that multiprocessing, joblib or Ray can ship them), reprs say
what they are, and VerdictOptions' repr is the expression that makes it again."""
import pathlib
import pickle

import numpy as np
import pytest

import natgrad
from natgrad import Stopping, VerdictOptions  # noqa: F401 (eval of the repr)

DOCS_EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "docs" / "examples"


def round_trip(value):
    return pickle.loads(pickle.dumps(value))


def test_an_lq_system_and_its_policy_pickle_to_the_same_references():
    system, policy = natgrad.cart_pole(0.99), natgrad.cart_pole_centre_policy()
    ref = natgrad.DiscountedLqReference(system, policy)
    again = natgrad.DiscountedLqReference(round_trip(system), round_trip(policy))
    assert again.J == ref.J and (again.gradient == ref.gradient).all()
    assert repr(system) == "<natgrad.LqSystem: n = 4, m = 1, gamma = 0.99>"
    assert repr(policy) == ("<natgrad.GaussianLinearPolicy: n = 4, m = 1, sigma_min = 0.1, "
                            "theta = [10, 15, -90, -25, 0]>")


def test_a_finite_mdp_and_its_gibbs_policy_pickle_to_the_same_references():
    mdp, gibbs = natgrad.read_mdp_file(DOCS_EXAMPLES / "terminal_mdp.json")
    copy, policy = round_trip(mdp), round_trip(gibbs)
    assert copy.terminal_states == [2]
    for a in range(2):
        assert (copy.transition(a) == mdp.transition(a)).all()
    ref, again = natgrad.FiniteMdpReference(mdp, gibbs), natgrad.FiniteMdpReference(copy, policy)
    assert again.J == ref.J and (again.fisher == ref.fisher).all()
    assert repr(mdp) == "<natgrad.FiniteMdp: 3 states, 2 actions, gamma = 0.9, terminal [2]>"
    assert repr(gibbs) == "<natgrad.GibbsPolicy: 3 states, 2 actions, theta = [0.5, -0.5]>"


def test_verdict_options_pickle_and_their_repr_makes_them_again():
    options = VerdictOptions(relative_tolerance=0.1, absolute_tolerance=[0.5, 1e-3], seed=7,
                             batch_sizes=[2, 20], stopping=Stopping.FIXED_SIZE)
    for again in (round_trip(options), eval(repr(options))):
        assert repr(again) == repr(options)
        assert (again.seed, again.batch_sizes, again.stopping) == (7, [2, 20],
                                                                    Stopping.FIXED_SIZE)
        assert np.array_equal(again.absolute_tolerance, [0.5, 1e-3])
    options.progress = print
    assert repr(options).endswith("progress=<callback>)")
    with pytest.raises(TypeError, match="progress callback cannot be pickled"):
        pickle.dumps(options)


def test_a_verdicts_seed_is_an_int_none_or_a_generator():
    assert VerdictOptions(seed=np.uint64(2**64 - 1)).seed == 2**64 - 1
    # A seeded Generator gives one draw of 64 bits: the same seed every run.
    drawn = VerdictOptions(seed=np.random.default_rng(3)).seed
    assert drawn == VerdictOptions(seed=np.random.default_rng(3)).seed
    assert drawn == int(np.random.default_rng(3).integers(0, 2**64, dtype=np.uint64))
    # None: fresh bits (the report names them, so the verdict still replays).
    assert VerdictOptions(seed=None).seed != VerdictOptions(seed=None).seed
    options = VerdictOptions()
    options.seed = np.random.default_rng(3)
    assert options.seed == drawn
    with pytest.raises(ValueError, match=r"seed: must lie in \[0, 2\*\*64\), got -1"):
        VerdictOptions(seed=-1)
    for wrong in (1.5, True, "7"):
        with pytest.raises(TypeError, match="seed: must be an int in"):
            VerdictOptions(seed=wrong)
