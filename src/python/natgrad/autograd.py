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
(docs/python.md, "Your own MDP policy").
"""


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


def mdp_policy_from_torch(module, features):
    """The TabularMdpPolicy of a PyTorch module of logits at its current parameters.

    ``features`` is an array (S, f) of the states' inputs; ``module`` (a ``torch.nn.Module``)
    maps it to logits (S, A). Evaluated on a float64 copy: the module itself is not changed.
    Raises ValueError if features is not 2-D, the module has no parameters or its logits are
    not (S, A), and as TabularMdpPolicy.
    """
    import copy

    import torch
    from torch.nn.utils import parameters_to_vector, stateless

    from ._natgrad import TabularMdpPolicy

    x = torch.as_tensor(features, dtype=torch.float64)
    if x.dim() != 2:
        raise ValueError(f"features must be 2-D (S, f), got shape {tuple(x.shape)}")
    network = copy.deepcopy(module).double()
    shapes = [(name, p.shape) for name, p in network.named_parameters()]
    if not shapes:
        raise ValueError("the module has no parameters: theta would be empty")
    theta = parameters_to_vector(network.parameters()).detach()

    def probabilities(t):
        parameters, at = {}, 0
        for name, shape in shapes:
            count = shape.numel()
            parameters[name] = t[at:at + count].reshape(shape)
            at += count
        logits = stateless.functional_call(network, parameters, (x,))
        if logits.dim() != 2 or logits.shape[0] != x.shape[0]:
            raise ValueError(f"module(features) must return logits of shape (S, A) = "
                             f"({x.shape[0]}, A), got {tuple(logits.shape)}")
        return torch.softmax(logits, dim=1)

    pi = probabilities(theta)
    jacobian = torch.autograd.functional.jacobian(probabilities, theta, vectorize=True)
    return TabularMdpPolicy(pi.detach().numpy(), jacobian.detach().contiguous().numpy())
