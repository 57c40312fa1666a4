"""MushroomRL's REINFORCE, GPOMDP and eNAC, as that library ships them, verified by natgrad.

The model is MushroomRL's own LQR (``LQR.generate(dimensions=1)``: x' = x + u, reward
-(0.9 x^2 + 0.1 u^2), a fixed start x_0 = 1, no noise) under its DiagonalGaussianPolicy,
theta = [K; sigma]. natgrad builds the same model (its cost is minus the reward) in the same
theta, checks MushroomRL's environment and policy against it (the sampler check), then gives
each estimator natgrad's episodes through the estimator's own ``fit`` and ``_compute_gradient``,
unchanged, and judges the mean against the exact gradient. See mushroomrl.md for the findings.

    MUSHROOM_RL_SOURCE=<a MushroomRL checkout> PYTHONPATH=build/python \\
        python3 docs/case-studies/verify_mushroomrl.py

Exit status 0 when the verdicts are the documented ones, 1 otherwise, 77 (skipped) when
MUSHROOM_RL_SOURCE does not name a MushroomRL checkout.
"""
import os
import sys

import numpy as np

import natgrad

HORIZON, GAMMA = 10, 0.9  # costs c_0 ... c_10: MushroomRL's horizon of 11 steps
K, SIGMA = -0.5, 0.5       # the policy's weights [K; sigma]
OPTIONS = dict(relative_tolerance=0.1, seed=1)


def import_mushroom():
    source = os.environ.get("MUSHROOM_RL_SOURCE", "")
    if not os.path.isfile(os.path.join(source, "mushroom_rl", "__init__.py")):
        print("skipped: MUSHROOM_RL_SOURCE does not name a MushroomRL checkout "
              f"(got {source!r}); this case study needs MushroomRL's source and its imports "
              "(SciPy, scikit-learn, OpenCV, pygame, tqdm)")
        sys.exit(77)
    sys.path.insert(0, source)
    import mushroom_rl  # noqa: F401
    return source


def mushroom_model():
    from mushroom_rl.approximators import Regressor
    from mushroom_rl.approximators.parametric import LinearApproximator
    from mushroom_rl.environments import LQR
    from mushroom_rl.policy import DiagonalGaussianPolicy

    env = LQR.generate(dimensions=1, horizon=HORIZON + 1, initial_state=np.array([1.0]),
                       gamma=GAMMA)
    mean = Regressor(LinearApproximator, input_shape=(1,), output_shape=(1,))
    policy = DiagonalGaussianPolicy(mean, np.array([SIGMA]))
    policy.set_weights(np.array([K, SIGMA]))
    return env, policy


def leave_one_out_reinforce():
    """The repair: each episode's baseline from the other episodes of the batch only."""
    from mushroom_rl.algorithms.policy_search import REINFORCE

    class LeaveOneOutREINFORCE(REINFORCE):
        def _compute_gradient(self, J):
            numerator, denominator = np.array(self.baseline_num), np.array(self.baseline_den)
            gradients = []
            for i, J_episode in enumerate(J):
                others = np.arange(len(J)) != i
                baseline = numerator[others].sum(axis=0) / denominator[others].sum(axis=0)
                baseline[~np.isfinite(baseline)] = 0.0
                gradients.append(self.list_sum_d_log_pi[i] * (J_episode - baseline))
            self.list_sum_d_log_pi, self.baseline_num, self.baseline_den = [], [], []
            return np.mean(gradients, axis=0)
    return LeaveOneOutREINFORCE


def mushroom_estimator(algorithm, statistic="gradient"):
    """A natgrad batch estimator running `algorithm`'s own fit on the batch's episodes: its
    update is replaced by a capture of what it would have stepped along (the gradient, or
    eNAC's natural gradient), and the result is negated (natgrad's J is a cost)."""
    from mushroom_rl.rl_utils.optimizers import AdaptiveOptimizer

    env, policy = mushroom_model()
    agent = algorithm(env.info, policy, AdaptiveOptimizer(eps=0.01))
    captured = []
    agent._update_parameters = lambda J: captured.append(agent._compute_gradient(J))

    def estimate(batch):
        dataset = []
        for e in range(batch.episodes):
            for t in range(HORIZON + 1):
                following = batch.states[e, t + 1] if t < HORIZON else batch.final_states[e]
                dataset.append((batch.states[e, t], batch.actions[e, t], -batch.costs[e, t],
                                following, False, t == HORIZON))
        agent.fit(dataset)
        return -np.asarray(captured.pop(), dtype=float)
    return estimate


def mushroom_sampler():
    """MushroomRL's environment and policy drawing episodes: (states, costs) for the sampler
    check, the seed fixing NumPy's global generator that both draw from."""
    env, policy = mushroom_model()

    def draw(episodes, seed):
        np.random.seed(seed % 2**32)
        states, costs = np.zeros((episodes, HORIZON + 1, 1)), np.zeros((episodes, HORIZON + 1))
        for e in range(episodes):
            x, _ = env.reset()
            for t in range(HORIZON + 1):
                u, _ = policy.draw_action(x)
                following, reward, _, _ = env.step(u)
                states[e, t], costs[e, t] = x, -reward
                x = following
        return states, costs
    return draw


def main():
    import_mushroom()
    from mushroom_rl.algorithms.policy_search import GPOMDP, REINFORCE, eNAC

    env, _ = mushroom_model()
    system = natgrad.LqSystem(env.A, env.B, env.Q, env.R, np.zeros((1, 1)), np.zeros((1, 1)),
                              np.array([1.0]), GAMMA)
    policy = natgrad.GaussianParameterisation(1, 1, "std").at(np.array([K, SIGMA]))
    problem = natgrad.Problem.finite_horizon_lq(system, policy, HORIZON)
    target = problem.targets.gradient
    print(f"natgrad's exact gradient of J_N in theta = [K; sigma]: {target}")

    expected, got = {}, {}
    sampler = natgrad.verify_lq_sampler(mushroom_sampler(), system, policy, HORIZON,
                                        natgrad.VerdictOptions(**OPTIONS))
    expected["MushroomRL's LQR and policy (sampler check)"] = natgrad.Verdict.PASS
    got["MushroomRL's LQR and policy (sampler check)"] = sampler
    for name, algorithm in [("REINFORCE", REINFORCE), ("GPOMDP", GPOMDP),
                            ("REINFORCE, leave-one-out baseline", leave_one_out_reinforce())]:
        for M in (2, 5, 25):
            options = natgrad.VerdictOptions(batch_sizes=[M], **OPTIONS)
            report = natgrad.verify_unbiased(mushroom_estimator(algorithm), problem, options)
            key = f"{name}, {M} episodes a batch"
            expected[key] = (natgrad.Verdict.PASS if "leave-one-out" in name
                             else natgrad.Verdict.FAIL)
            got[key] = report
            mean = report.sizes[0].mean
            print(f"{key}: mean / grad J along grad J = {mean @ target / (target @ target):.3f}")
    limit = natgrad.verify_consistent(mushroom_estimator(eNAC), problem,
                                      problem.targets.episodic_nac_limit,
                                      natgrad.VerdictOptions(batch_sizes=[20], **OPTIONS))
    expected["eNAC against the episodic-NAC limit"] = natgrad.Verdict.PASS
    got["eNAC against the episodic-NAC limit"] = limit
    natural = natgrad.verify_consistent(mushroom_estimator(eNAC), problem,
                                        problem.targets.natural_gradient,
                                        natgrad.VerdictOptions(batch_sizes=[20], **OPTIONS))
    expected["eNAC against F_N^-1 grad J_N"] = natgrad.Verdict.FAIL
    got["eNAC against F_N^-1 grad J_N"] = natural

    wrong = 0
    for key, report in got.items():
        mark = "as expected" if report.verdict == expected[key] else "UNEXPECTED"
        wrong += report.verdict != expected[key]
        p = report.sizes[0].p_value
        p_text = f"<= {p:.2g}" if p < 1e-307 else f"= {p:.3g}"  # natgrad's least p-value: a bound
        print(f"{key}: {report.verdict.name.lower()} ({mark}), p {p_text}, "
              f"{report.episodes} episodes")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
