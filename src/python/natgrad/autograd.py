"""A Gaussian linear policy of your own PyTorch code as natgrad's ParameterisedGaussianPolicy.

``policy_map(theta)`` returns ``(K, Sigma)``: the gain (m x n) and the covariance (m x m,
symmetric positive definite) of u ~ N(K x, Sigma), as differentiable functions of a 1-D
tensor ``theta``: ``torch.diag(torch.exp(2 * log_std))``, ``L @ L.T``, a softplus, a frozen
part. natgrad takes the gain Jacobian dvecK/dtheta and the covariance derivatives
dSigma/dtheta_p from ``torch.autograd.functional.jacobian`` in float64, so the references and
verdicts are exact in *your* theta (docs/python.md, "Your own parameterisation").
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
