"""A PyTorch GPOMDP verified by natgrad: its score comes from torch.autograd on a
torch.distributions.Normal policy. It passes; the same code with causality reversed (each
step's score weighted by the costs *before* it instead of after) fails. Run by the test suite;
exits 0 if both verdicts come out so.

GPOMDP (Baxter & Bartlett; the paper's eq. 12 with time-variant baselines): a step's action can
only change the costs after it, so
    grad J_N ~ mean over episodes of sum_t grad log pi(u_t|x_t) (sum_{k>=t} gamma^k c_k - b_t),
the surrogate whose autograd gradient this is: sum_t log pi(u_t|x_t) * (cost-to-go_t - b_t),
with b_t the mean cost-to-go of the *other* episodes at step t (so the estimate stays unbiased).
"""
import sys

import numpy as np
import torch

import natgrad
from reinforce_numpy import double_integrator, policy


def gpomdp(batch, causal=True):
    p = batch.policy
    K = torch.tensor(p.K, requires_grad=True)
    eta = torch.tensor(p.eta, requires_grad=True)
    sigma = p.sigma_min + torch.sigmoid(-eta)                 # sigma_min + 1/(1 + exp(eta))
    x = torch.from_numpy(batch.states)                        # [M, T, n], no copy
    u = torch.from_numpy(batch.actions)                       # [M, T, m]
    log_pi = torch.distributions.Normal(x @ K.T, sigma).log_prob(u).sum(dim=2)   # [M, T]

    discount = batch.gamma ** np.arange(batch.costs.shape[1])
    weighted = batch.costs * discount                         # gamma^t c_t, [M, T]
    if causal:
        to_go = np.flip(np.cumsum(np.flip(weighted, axis=1), axis=1), axis=1)
    else:
        to_go = np.cumsum(weighted, axis=1)
    M = len(to_go)
    baseline = (to_go.sum(axis=0) - to_go) / (M - 1)          # leave-one-out, per step
    weight = torch.from_numpy(np.ascontiguousarray(to_go - baseline))
    surrogate = (log_pi * weight).sum() / M
    dK, deta = torch.autograd.grad(surrogate, (K, eta))
    return torch.cat([dK.reshape(-1), deta]).numpy()         # theta = [vec K (row-major); eta]


def main():
    torch.set_num_threads(1)  # one batch is small: threads would cost more than they save
    problem = natgrad.Problem.finite_horizon_lq(double_integrator(), policy(), 5)
    options = natgrad.VerdictOptions(relative_tolerance=0.1, seed=7)
    good = natgrad.verify_unbiased(gpomdp, problem, options)
    print(good, end="\n\n")
    broken = natgrad.verify_unbiased(lambda b: gpomdp(b, causal=False), problem, options)
    print(broken)
    return 0 if good.passed and broken.verdict == natgrad.Verdict.FAIL else 1


if __name__ == "__main__":
    sys.exit(main())
