"""A NumPy REINFORCE verified by natgrad: it passes, and the same code with the return left
undiscounted fails. Run by the test suite; exits 0 if both verdicts come out so.

REINFORCE (episodic likelihood ratio, eq. 12 of the paper with a constant baseline):
    grad J_N ~ mean over episodes of (sum_t grad log pi(u_t|x_t)) (R - b),  R = sum_t gamma^t c_t,
with b the mean return of the *other* episodes (independent of the episode it multiplies, so the
estimate stays unbiased). The score is computed here from the raw states and actions of the
Gaussian linear policy u ~ N(Kx, diag(sigma^2)), sigma = sigma_min + 1/(1 + exp(eta)).
"""
import sys

import numpy as np

import natgrad


def episode_scores(batch):
    """sum_t grad_theta log pi(u_t|x_t) per episode, [M, m*n + m], theta = [vec K; eta]."""
    K, eta, sigma = batch.policy.K, batch.policy.eta, batch.policy.sigma
    x, u = batch.states, batch.actions                       # [M, T, n], [M, T, m]
    e = u - x @ K.T                                          # u - Kx, [M, T, m]
    dK = np.einsum("mti,mtj->mij", e / sigma**2, x)          # e_i x_j / sigma_i^2
    s = 1.0 / (1.0 + np.exp(eta))
    dsigma = -s * (1.0 - s)                                  # d sigma / d eta
    deta = ((e**2 / sigma**3 - 1.0 / sigma) * dsigma).sum(axis=1)
    return np.concatenate([dK.reshape(len(x), -1), deta], axis=1)


def reinforce(batch, discounted=True):
    gamma = batch.gamma if discounted else 1.0
    steps = batch.costs.shape[1]
    returns = batch.costs @ gamma ** np.arange(steps)        # R per episode
    M = len(returns)
    baseline = (returns.sum() - returns) / (M - 1)           # leave-one-out mean
    return (episode_scores(batch) * (returns - baseline)[:, None]).mean(axis=0)


def double_integrator():
    """x' = Ax + Bu + w at 0.1 s steps, gamma = 0.9 (the C++ custom-estimator example's)."""
    A = np.array([[1.0, 0.1], [0.0, 1.0]])
    I = np.eye(2)
    return natgrad.LqSystem(A=A, B=np.array([[0.0], [0.1]]), Q=I, R=[[0.1]], Sigma0=0.001 * I,
                            SigmaT=0.01 * I, mu0=[1.0, 0.0], gamma=0.9)


def policy():
    return natgrad.GaussianLinearPolicy(K=[[-1.0, -0.5]], eta=[-2.0], sigma_min=0.1)


def main():
    problem = natgrad.Problem.finite_horizon_lq(double_integrator(), policy(), 5)
    options = natgrad.VerdictOptions(relative_tolerance=0.1, false_failure_rate=1e-4,
                                     false_pass_rate=0.05, seed=7)
    good = natgrad.verify_unbiased(reinforce, problem, options)
    print(good, end="\n\n")
    broken = natgrad.verify_unbiased(lambda b: reinforce(b, discounted=False), problem, options)
    print(broken)
    return 0 if good.passed and broken.verdict == natgrad.Verdict.FAIL else 1


if __name__ == "__main__":
    sys.exit(main())
