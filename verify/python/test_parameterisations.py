"""References and verdicts in the user's own parameterisation theta -> (K, Sigma): each named
map's gradient is the derivative of its own J (finite differences in NumPy); a PyTorch map read
by autograd is the same policy as the named map it writes out, a full covariance by its
Cholesky factor included; a NumPy GPOMDP on the user's scores passes and a 50 % longer one
fails."""
import numpy as np
import pytest

import natgrad

MAPS = ["fixed", "std", "log_std", "softplus_std", "logistic_std", "cholesky"]


def two_action_system():
    """Provenance: a coupled 2-state, 2-action system, gamma = 0.95, mu0 != 0."""
    A = np.array([[0.9, 0.2], [-0.1, 0.8]])
    B = np.array([[0.5, 0.0], [0.1, 0.4]])
    return natgrad.LqSystem(A, B, np.eye(2), np.diag([0.3, 0.2]), 0.01 * np.eye(2),
                            0.02 * np.eye(2), np.array([1.0, -0.5]), 0.95)


def parameterisation(name):
    return natgrad.GaussianParameterisation(2, 2, name, fixed_covariance=np.diag([0.4, 0.2]),
                                            sigma_min=0.1)


def theta_of(name):
    count = parameterisation(name).parameter_count
    return np.concatenate([[-0.6, -0.2, 0.1, -0.5], [0.8, -0.4, 0.6][:count - 4]])


def richardson_difference(f, theta, h):
    """Central differences at h and h/2 combined to cancel the h^2 term: error O(h^4)."""
    def central(step):
        return np.array([(f(theta + step * e) - f(theta - step * e)) / (2 * step)
                         for e in np.eye(len(theta))])
    return (4 * central(h / 2) - central(h)) / 3


@pytest.mark.parametrize("name", MAPS)
def test_each_map_gives_the_derivative_of_its_own_cost(name):
    system, theta = two_action_system(), theta_of(name)
    at = parameterisation(name).at
    finite = natgrad.FiniteHorizonLqReference(system, at(theta), 10)
    infinite = natgrad.DiscountedLqReference(system, at(theta))
    for ref, cost in [(finite, lambda t: natgrad.FiniteHorizonLqReference(system, at(t), 10).J),
                      (infinite, lambda t: natgrad.DiscountedLqReference(system, at(t)).J)]:
        fd = richardson_difference(cost, theta, 1e-4)
        # O(h^4) truncation and eps |J| / h round-off: 1e-7 of |grad J| + |J| (as for
        # natgrad's own map in test_references.py).
        assert np.max(np.abs(fd - ref.gradient)) <= 1e-7 * (np.max(np.abs(ref.gradient)) + ref.J)
        assert np.allclose(ref.fisher @ ref.natural_gradient, ref.gradient, rtol=1e-10,
                           atol=1e-10 * np.max(np.abs(ref.gradient)))


def test_natgrads_policy_is_one_parameterisation():
    paper = natgrad.GaussianLinearPolicy(np.array([[-0.6, -0.2], [0.1, -0.5]]),
                                         np.array([0.8, -0.4]), 0.1)
    general = natgrad.parameterised(paper)
    system = two_action_system()
    a = natgrad.FiniteHorizonLqReference(system, paper, 10)
    b = natgrad.FiniteHorizonLqReference(system, general, 10)
    assert np.allclose(a.gradient, b.gradient, rtol=1e-12, atol=0)
    assert np.allclose(a.fisher, b.fisher, rtol=1e-12, atol=1e-14)
    x, u = np.array([0.3, -1.0]), np.array([0.2, 0.4])
    assert np.allclose(paper.score(x, u), general.score(x, u), rtol=1e-12, atol=0)


def torch_maps():
    torch = pytest.importorskip("torch")

    def log_std(theta):  # the named map 'log_std', written out
        return theta[:4].reshape(2, 2), torch.diag(torch.exp(2 * theta[4:]))

    def cholesky(theta):  # a full covariance: Sigma = L L', L row by row
        L = torch.zeros(2, 2, dtype=theta.dtype)
        L = L.index_put((torch.tensor([0, 1, 1]), torch.tensor([0, 0, 1])), theta[4:])
        return theta[:4].reshape(2, 2), L @ L.T

    return {"log_std": log_std, "cholesky": cholesky}


@pytest.mark.parametrize("name", ["log_std", "cholesky"])
def test_torch_map_by_autograd_is_the_named_map(name):
    theta = theta_of(name)
    policy = natgrad.gaussian_policy_from_torch(torch_maps()[name], theta)
    named = parameterisation(name).at(theta)
    assert np.allclose(policy.K, named.K, rtol=0, atol=1e-15)
    assert np.allclose(policy.covariance, named.covariance, rtol=1e-14, atol=1e-15)
    assert np.allclose(policy.gain_jacobian, named.gain_jacobian, rtol=0, atol=0)
    x, u = np.array([0.3, -1.0]), np.array([0.2, 0.4])
    assert np.allclose(policy.score(x, u), named.score(x, u), rtol=1e-13, atol=1e-13)
    system = two_action_system()
    assert np.allclose(natgrad.DiscountedLqReference(system, policy).gradient,
                       natgrad.DiscountedLqReference(system, named).gradient, rtol=1e-12, atol=0)


def test_torch_map_refuses_what_is_not_a_gain_and_a_covariance():
    torch = pytest.importorskip("torch")
    with pytest.raises(ValueError, match="must return \\(K, Sigma\\)"):
        natgrad.gaussian_policy_from_torch(lambda t: t, np.zeros(3))
    with pytest.raises(ValueError, match="theta must be 1-D"):
        natgrad.gaussian_policy_from_torch(lambda t: (t, t), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="positive definite"):
        natgrad.gaussian_policy_from_torch(
            lambda t: (t.reshape(1, 1), -torch.ones(1, 1, dtype=t.dtype)), np.ones(1))


def gpomdp(batch):
    """GPOMDP without a baseline on the batch's scores, in the problem's theta."""
    cumulative = np.cumsum(batch.scores, axis=1)  # sum_{k <= t} grad log pi_k
    return np.einsum("etk,et->k", cumulative, batch.discounted_costs) / batch.episodes


def test_torch_verdicts_in_a_full_covariance():
    policy = natgrad.gaussian_policy_from_torch(torch_maps()["cholesky"], theta_of("cholesky"))
    problem = natgrad.Problem.finite_horizon_lq(two_action_system(), policy, 4)
    assert problem.labels == [f"theta[{p}]" for p in range(7)]
    options = natgrad.VerdictOptions(relative_tolerance=0.25, seed=21)
    good = natgrad.verify_unbiased(gpomdp, problem, options)
    assert good.verdict == natgrad.Verdict.PASS, str(good)
    longer = natgrad.verify_unbiased(lambda b: 1.5 * gpomdp(b), problem, options)
    assert longer.verdict == natgrad.Verdict.FAIL, str(longer)
