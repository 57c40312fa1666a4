"""Finite-MDP references and problems for a policy of the user's own: a TabularMdpPolicy of
natgrad's Gibbs policy has the Gibbs policy's references; so has the Gibbs policy written as a
Python subclass of MdpPolicy (evaluated on demand), whose problem draws the Gibbs policy's
episodes and gets its verdict, also once the subclass's instance is out of Python's hands; a
PyTorch network read by autograd (natgrad.mdp_policy_from_torch) has the gradient that central
differences of its own J give (its parameters moved in the module itself, an independent
route), and evaluated on demand (natgrad.TorchMdpPolicy) the tabulated one's references; bad tables and bad returns are refused with the rule they broke."""
import gc

import numpy as np
import pytest

import natgrad

# Both sides run one C++ code on the same numbers but for grad pi / pi after pi * score (two
# roundings an entry).
TABULATED_TOLERANCE = 1e-12
# Central differences at h = 1e-5 of a smooth J: O(h^2) truncation, O(eps/h) round-off.
DIFFERENCE_TOLERANCE = 1e-7


def assert_close(actual, expected, tolerance):
    actual, expected = np.asarray(actual, dtype=float), np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape
    scale = max(1.0, np.max(np.abs(expected), initial=0.0))
    assert np.max(np.abs(actual - expected), initial=0.0) <= tolerance * scale


def random_mdp(states=6, actions=3, gamma=0.9, seed=3):
    """Provenance: NumPy's default_rng(seed); dense transitions, costs in [0, 1)."""
    rng = np.random.default_rng(seed)
    P = rng.random((actions, states, states)) + 0.1
    P /= P.sum(axis=2, keepdims=True)
    start = np.full(states, 1.0 / states)
    return natgrad.FiniteMdp(P, rng.random((states, actions)), start, gamma), rng


def test_a_tabulated_gibbs_policy_has_the_gibbs_policys_references():
    mdp, rng = random_mdp()
    gibbs = natgrad.GibbsPolicy(6, 3, rng.standard_normal((18, 4)), rng.standard_normal(4))
    table = natgrad.tabulate(gibbs)
    assert isinstance(table, natgrad.MdpPolicy)
    for s in range(6):
        assert_close(table.probabilities(s), gibbs.probabilities(s), 0.0)
        assert_close(table.scores(s), gibbs.scores(s), TABULATED_TOLERANCE)
    for make in (lambda p: natgrad.FiniteMdpReference(mdp, p),
                 lambda p: natgrad.EpisodicMdpReference(mdp, p, 5)):
        assert_close(make(table).gradient, make(gibbs).gradient, TABULATED_TOLERANCE)
        assert_close(make(table).fisher, make(gibbs).fisher, TABULATED_TOLERANCE)
    problem = natgrad.Problem.episodic_mdp(mdp, table, 5)
    assert_close(problem.targets.gradient, natgrad.EpisodicMdpReference(mdp, gibbs, 5).gradient,
                 TABULATED_TOLERANCE)
    assert problem.labels[0] == "theta[0]"


def test_a_restricted_policy_has_the_selected_entries_of_the_full_gradient():
    mdp, rng = random_mdp()
    gibbs = natgrad.GibbsPolicy(6, 3, rng.standard_normal((18, 4)), rng.standard_normal(4))
    part = natgrad.restricted_mdp_policy(gibbs, [3, 1])
    assert part.parameter_count == 2
    full = natgrad.FiniteMdpReference(mdp, gibbs)
    assert_close(natgrad.FiniteMdpReference(mdp, part).gradient, full.gradient[[3, 1]],
                 TABULATED_TOLERANCE)
    assert natgrad.Problem.episodic_mdp(mdp, part, 4).labels == ["theta[0]", "theta[1]"]
    with pytest.raises(ValueError, match=r"free parameter index 4 must lie in \[0, 4\)"):
        natgrad.restricted_mdp_policy(gibbs, [4])


class NumpySoftmax(natgrad.MdpPolicy):
    """The Gibbs policy pi(a|s) proportional to exp(theta' phi(s, a)) in NumPy, evaluated on
    demand: a user's own class, not natgrad's."""

    def __init__(self, states, actions, features, theta):
        super().__init__(states, actions, len(theta))
        self.actions, self.features, self.theta = actions, features, theta

    def block(self, s):
        return self.features[s * self.actions:(s + 1) * self.actions]  # (A, d)

    def probabilities(self, s):
        logits = self.block(s) @ self.theta
        p = np.exp(logits - logits.max())
        return p / p.sum()

    def scores(self, s):
        phi = self.block(s)
        return (phi - self.probabilities(s) @ phi).T  # (d, A)


def test_a_policy_written_in_python_has_the_gibbs_policys_references_and_verdicts():
    mdp, rng = random_mdp()
    features, theta = rng.standard_normal((18, 4)), rng.standard_normal(4)
    gibbs = natgrad.GibbsPolicy(6, 3, features, theta)
    mine = NumpySoftmax(6, 3, features, theta)
    assert (mine.state_count, mine.action_count, mine.parameter_count) == (6, 3, 4)
    for make in (lambda p: natgrad.FiniteMdpReference(mdp, p),
                 lambda p: natgrad.EpisodicMdpReference(mdp, p, 5)):
        assert_close(make(mine).gradient, make(gibbs).gradient, TABULATED_TOLERANCE)
        assert_close(make(mine).fisher, make(gibbs).fisher, TABULATED_TOLERANCE)
    # The problem holds the only reference to its policy: the Python methods must stay.
    problem = natgrad.Problem.episodic_mdp(mdp, NumpySoftmax(6, 3, features, theta), 5)
    part = natgrad.restricted_mdp_policy(NumpySoftmax(6, 3, features, theta), [2])
    gc.collect()
    gibbs_problem = natgrad.Problem.episodic_mdp(mdp, gibbs, 5)
    ours, theirs = problem.sample(50, seed=4), gibbs_problem.sample(50, seed=4)
    assert (ours.states == theirs.states).all() and (ours.actions == theirs.actions).all()
    assert_close(ours.scores, theirs.scores, TABULATED_TOLERANCE)
    assert_close(natgrad.FiniteMdpReference(mdp, part).gradient,
                 natgrad.FiniteMdpReference(mdp, gibbs).gradient[[2]], TABULATED_TOLERANCE)

    def reinforce(batch):
        return (batch.scores.sum(axis=1) * batch.discounted_costs.sum(axis=1)[:, None]).mean(0)

    options = natgrad.VerdictOptions(relative_tolerance=0.3, seed=5)
    report = natgrad.verify_unbiased(reinforce, problem, options)
    assert report.verdict == natgrad.Verdict.PASS, str(report)
    assert report.episodes == natgrad.verify_unbiased(reinforce, gibbs_problem, options).episodes


def test_a_python_policys_bad_returns_are_refused_naming_the_state_and_the_shape():
    mdp, rng = random_mdp()

    class Short(NumpySoftmax):
        def probabilities(self, s):
            return np.full(2, 0.5)

    class Silent(natgrad.MdpPolicy):
        def probabilities(self, s):
            return np.full(3, 1 / 3)

    features = rng.standard_normal((18, 4))
    with pytest.raises(ValueError, match=r"probabilities\(0\) must return an array of A "
                                         r"probabilities, got \(2,\)"):
        natgrad.FiniteMdpReference(mdp, Short(6, 3, features, np.zeros(4)))
    with pytest.raises(ValueError, match=r"a Python MdpPolicy must define scores\(state\)"):
        natgrad.FiniteMdpReference(mdp, Silent(6, 3, 4))
    with pytest.raises(ValueError, match="MdpPolicy: parameters must be >= 1, got 0"):
        Silent(6, 3, 0)
    with pytest.raises(TypeError, match="policy: must be a natgrad.MdpPolicy"):
        natgrad.Problem.episodic_mdp(mdp, "softmax", 5)


def network(torch, seed=4):
    """Provenance: torch.manual_seed(seed); 2 features -> 3 tanh units -> 3 logits."""
    torch.manual_seed(seed)
    return torch.nn.Sequential(torch.nn.Linear(2, 3), torch.nn.Tanh(), torch.nn.Linear(3, 3))


def test_a_torch_policys_gradient_is_the_derivative_of_its_cost():
    torch = pytest.importorskip("torch")
    from torch.nn.utils import parameters_to_vector, vector_to_parameters

    mdp, rng = random_mdp()
    features = rng.standard_normal((6, 2))
    net = network(torch).double()
    policy = natgrad.mdp_policy_from_torch(net, features)
    theta = parameters_to_vector(net.parameters()).detach().clone()
    assert policy.parameter_count == theta.numel() == 21

    def cost(t):
        vector_to_parameters(t, net.parameters())
        with torch.no_grad():
            pi = torch.softmax(net(torch.as_tensor(features)), dim=1).numpy()
        # The policy's own chain, densely: J = p0' (I - gamma P_pi)^-1 c_pi.
        P = sum(pi[:, a, None] * mdp.transition(a) for a in range(3))
        c = (pi * mdp.costs).sum(axis=1)
        return mdp.start @ np.linalg.solve(np.eye(6) - mdp.gamma * P, c)

    h = 1e-5
    differences = np.array([(cost(theta + h * e) - cost(theta - h * e)) / (2 * h)
                            for e in torch.eye(theta.numel(), dtype=torch.float64)])
    vector_to_parameters(theta, net.parameters())
    ref = natgrad.FiniteMdpReference(mdp, policy)
    assert_close(ref.J, cost(theta), 1e-12)
    assert_close(ref.gradient, differences, DIFFERENCE_TOLERANCE)


def test_a_torch_policy_evaluated_on_demand_is_the_tabulated_one():
    torch = pytest.importorskip("torch")
    mdp, rng = random_mdp()
    features = rng.standard_normal((6, 2))
    net = network(torch)
    table = natgrad.mdp_policy_from_torch(net, features)
    on_demand = natgrad.TorchMdpPolicy(net, features)
    assert isinstance(on_demand, natgrad.MdpPolicy)
    assert on_demand.parameter_count == table.parameter_count == 21
    for s in range(6):
        assert_close(on_demand.probabilities(s), table.probabilities(s), TABULATED_TOLERANCE)
        assert_close(on_demand.scores(s), table.scores(s), TABULATED_TOLERANCE)
    for make in (lambda p: natgrad.FiniteMdpReference(mdp, p),
                 lambda p: natgrad.EpisodicMdpReference(mdp, p, 4)):
        assert_close(make(on_demand).gradient, make(table).gradient, TABULATED_TOLERANCE)
        assert_close(make(on_demand).fisher, make(table).fisher, TABULATED_TOLERANCE)
    with pytest.raises(ValueError, match="features must be 2-D"):
        natgrad.TorchMdpPolicy(net, np.zeros(2))


def test_the_torch_reader_leaves_the_module_as_it_was():
    torch = pytest.importorskip("torch")
    net = network(torch)
    before = [p.detach().clone() for p in net.parameters()]
    natgrad.mdp_policy_from_torch(net, np.zeros((4, 2)))
    assert all(p.dtype == torch.float32 and torch.equal(p, q)
               for p, q in zip(net.parameters(), before))
    with pytest.raises(ValueError, match="features must be 2-D"):
        natgrad.mdp_policy_from_torch(net, np.zeros(2))
    with pytest.raises(ValueError, match=r"must return logits of shape \(S, A\)"):
        natgrad.mdp_policy_from_torch(torch.nn.Sequential(torch.nn.Linear(2, 3),
                                                          torch.nn.Flatten(0)), np.zeros((4, 2)))
    with pytest.raises(ValueError, match="the module has no parameters"):
        natgrad.mdp_policy_from_torch(torch.nn.Flatten(0), np.zeros((4, 2)))


def test_tables_that_no_policy_could_be_are_refused():
    pi = np.array([[0.5, 0.5], [1.0, 0.0]])
    jacobian = np.array([[[0.1], [-0.1]], [[0.0], [0.0]]])
    assert natgrad.TabularMdpPolicy(pi, jacobian).parameter_count == 1
    with pytest.raises(ValueError, match=r"pi\(\.\|s\) at state 1 must be A = 2 numbers >= 0 "):
        natgrad.TabularMdpPolicy(np.array([[0.5, 0.5], [0.9, 0.0]]), jacobian)
    with pytest.raises(ValueError, match="must sum to 0 over the actions"):
        natgrad.TabularMdpPolicy(pi, np.array([[[0.1], [0.1]], [[0.0], [0.0]]]))
    with pytest.raises(ValueError, match=r"pi\(a\|s\) = 0 at \(s, a\) = \(1, 1\)"):
        natgrad.TabularMdpPolicy(pi, np.array([[[0.1], [-0.1]], [[-0.2], [0.2]]]))
    with pytest.raises(ValueError, match=r"jacobian: must be an array of shape \(S, A, d\)"):
        natgrad.TabularMdpPolicy(pi, np.zeros((2, 2)))
