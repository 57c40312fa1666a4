"""natgrad: exact references and verdicts with power for policy-gradient estimators.

After Peters, Vijayakumar & Schaal, *Reinforcement Learning for Humanoid Robotics*. The closed
forms (LQ systems finite and infinite horizon, finite MDPs, the movement-primitive reaching task),
samplers of seeded batches that see the same episodes as natgrad's C++ streams, and the harness:
``verify_unbiased(estimator, problem, options)`` and its siblings call ``estimator(batch)`` once
per batch and return pass, fail or inconclusive with the power to see a bias of delta.
"""
from ._natgrad import *  # noqa: F401,F403
from ._natgrad import __version__  # noqa: F401
from .autograd import (TorchMdpPolicy, gaussian_policy_from_torch,  # noqa: F401
                       mdp_policy_from_torch)
from . import _natgrad as _extension

# The public API (help(natgrad), `from natgrad import *`): the extension's names and the
# autograd readers; the submodules natgrad.strategies and natgrad.autograd are imported by name.
__all__ = sorted([name for name in dir(_extension) if not name.startswith("_")] +
                 ["TorchMdpPolicy", "gaussian_policy_from_torch", "mdp_policy_from_torch"])
del _extension
