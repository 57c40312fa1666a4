"""Policies of your own PyTorch code as natgrad's policies, their derivatives by autograd.

A Gaussian linear policy as natgrad's ParameterisedGaussianPolicy:

``policy_map(theta)`` returns ``(K, Sigma)``: the gain (m x n) and the covariance (m x m,
symmetric positive definite) of u ~ N(K x, Sigma), as differentiable functions of a 1-D
tensor ``theta``: ``torch.diag(torch.exp(2 * log_std))``, ``L @ L.T``, a softplus, a frozen
part. natgrad takes the gain Jacobian dvecK/dtheta and the covariance derivatives
dSigma/dtheta_p from ``torch.autograd.functional.jacobian`` in float64, so the references and
verdicts are exact in *your* theta (docs/python.md, "Your own parameterisation").

A policy on a finite MDP as natgrad's TabularMdpPolicy: ``module(features)`` returns the
logits (S x A) of pi(.|s) = softmax for the states' features (S x f), theta is the module's
parameters in the order of ``module.parameters()`` (``parameters_to_vector``), and the
Jacobian d pi(a|s)/d theta comes from ``torch.autograd.functional.jacobian`` in float64
(docs/python.md, "Your own MDP policy"); or, for an MDP too large to tabulate, as a
TorchMdpPolicy that natgrad evaluates state by state.
"""
from ._natgrad import MdpPolicy


def gaussian_policy_from_torch(policy_map, theta):
    """The ParameterisedGaussianPolicy of ``policy_map`` at ``theta`` (a 1-D array or tensor).

    Raises ValueError if theta is not 1-D or policy_map does not return a pair (K, Sigma) of
    2-D tensors, and as ParameterisedGaussianPolicy (shapes, a symmetric positive definite
    Sigma).
    """
    import torch  # only when asked: natgrad itself does not need PyTorch

    from ._natgrad import ParameterisedGaussianPolicy

    point = torch.as_tensor(theta, dtype=torch.float64).detach().clone()
    if point.dim() != 1:
        raise ValueError(f"theta must be 1-D, got shape {tuple(point.shape)}")

    def pair(t):
        result = policy_map(t)
        if not (isinstance(result, (tuple, list)) and len(result) == 2
                and all(isinstance(r, torch.Tensor) and r.dim() == 2 for r in result)):
            raise ValueError("policy_map(theta) must return (K, Sigma), two 2-D tensors")
        return tuple(r.to(torch.float64) for r in result)

    K, Sigma = pair(point)
    dK, dSigma = torch.autograd.functional.jacobian(pair, point)
    d = point.shape[0]
    gain_jacobian = dK.reshape(K.shape[0] * K.shape[1], d)  # row-major vec K
    covariance_derivatives = dSigma.permute(2, 0, 1)  # (d, m, m)
    return ParameterisedGaussianPolicy(K.detach().numpy(), Sigma.detach().numpy(),
                                       gain_jacobian.detach().numpy(),
                                       covariance_derivatives.detach().contiguous().numpy())


def _torch_logits(module, features):
    """(theta, logits) for a float64 copy of ``module``: ``logits(t, rows)`` are its logits for
    ``features[rows]`` at parameters ``t`` (a 1-D tensor in the order of
    ``parameters_to_vector``), differentiable in ``t``. The module itself is not changed."""
    import copy

    import torch
    from torch.nn.utils import parameters_to_vector, stateless

    x = torch.as_tensor(features, dtype=torch.float64)
    if x.dim() != 2:
        raise ValueError(f"features must be 2-D (S, f), got shape {tuple(x.shape)}")
    network = copy.deepcopy(module).double()
    shapes = [(name, p.shape) for name, p in network.named_parameters()]
    if not shapes:
        raise ValueError("the module has no parameters: theta would be empty")
    theta = parameters_to_vector(network.parameters()).detach()

    def logits(t, rows):
        parameters, at = {}, 0
        for name, shape in shapes:
            count = shape.numel()
            parameters[name] = t[at:at + count].reshape(shape)
            at += count
        inputs = x[rows]
        value = stateless.functional_call(network, parameters, (inputs,))
        if value.dim() != 2 or value.shape[0] != inputs.shape[0]:
            raise ValueError(f"module(features) must return logits of shape (S, A) = "
                             f"({x.shape[0]}, A), got {tuple(value.shape)}")
        return value

    return theta, logits


def mdp_policy_from_torch(module, features):
    """The TabularMdpPolicy of a PyTorch module of logits at its current parameters.

    ``features`` is an array (S, f) of the states' inputs; ``module`` (a ``torch.nn.Module``)
    maps it to logits (S, A). Evaluated on a float64 copy: the module itself is not changed.
    Raises ValueError if features is not 2-D, the module has no parameters or its logits are
    not (S, A), and as TabularMdpPolicy.
    """
    import torch

    from ._natgrad import TabularMdpPolicy

    theta, logits = _torch_logits(module, features)

    def probabilities(t):
        return torch.softmax(logits(t, slice(None)), dim=1)

    jacobian = torch.autograd.functional.jacobian(probabilities, theta, vectorize=True)
    return TabularMdpPolicy(probabilities(theta).detach().numpy(),
                            jacobian.detach().contiguous().numpy())


class TorchMdpPolicy(MdpPolicy):
    """A PyTorch module of logits as a policy evaluated on demand, state by state.

    The same policy as ``mdp_policy_from_torch(module, features)`` without its table of
    S*A*(d + 1) numbers: a state's scores come from one Jacobian of log pi(.|s) by autograd
    (float64, a copy of the module) whenever natgrad asks for them, so it serves MDPs too
    large to tabulate at the cost of autograd calls (docs/benchmarks.md). Raises as
    mdp_policy_from_torch.
    """

    def __init__(self, module, features):
        theta, logits = _torch_logits(module, features)
        super().__init__(len(features), logits(theta, slice(0, 1)).shape[1], theta.numel())
        self._theta, self._logits = theta, logits

    def probabilities(self, state):
        import torch

        with torch.no_grad():
            return torch.softmax(self._logits(self._theta, slice(state, state + 1))[0], 0).numpy()

    def scores(self, state):
        import torch

        rows = slice(state, state + 1)
        jacobian = torch.autograd.functional.jacobian(  # (A, d): d log pi(a|s) / d theta
            lambda t: torch.log_softmax(self._logits(t, rows)[0], 0), self._theta, vectorize=True)
        return jacobian.T.contiguous().numpy()
