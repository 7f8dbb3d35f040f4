"""Quarter-car models as :class:`qsusp.linear.LinearModel` batches.

All models are built from second-order matrices (eq 3.4),

    M x'' + Cd x' + K x = Fk x0 + Fc x0',

so a passive, three-mass or actively controlled quarter car differs only in its
matrices. Parameters broadcast: arrays of Ks, Cs, gains give a batch of designs.
"""

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .linear import LinearModel

if TYPE_CHECKING:
    from .vehicle import QuarterCar

__all__ = ["from_second_order", "two_mass", "three_mass"]


def from_second_order(M: ArrayLike, Cd: ArrayLike, K: ArrayLike, Fk: ArrayLike, Fc: ArrayLike, body: int, wheel: int,
                      tyre_stiffness: float, tyre_damping: float = 0.0, name: str = "model",
                      dofs: tuple[str, ...] = ()) -> LinearModel:
    """State space (states: displacements then velocities) of a second-order model.

    Parameters
    ----------
    M, Cd, K : ndarray, shape (..., r, r)
        Mass, damping and stiffness matrices.
    Fk, Fc : ndarray, shape (..., r)
        Road displacement and road velocity force vectors.
    body, wheel : int
        Indices of the body and wheel degrees of freedom.
    tyre_stiffness, tyre_damping : float
        Kt and Ct, for the tyre load output Kt (x0 - x1) + Ct (x0' - x1').
    name : str
    dofs : tuple of str, optional
        Names of the degrees of freedom.

    Returns
    -------
    LinearModel
    """
    M, Cd, K = (np.asarray(m, dtype=float) for m in (M, Cd, K))
    Fk, Fc = np.asarray(Fk, dtype=float), np.asarray(Fc, dtype=float)
    shape = np.broadcast_shapes(M.shape[:-2], Cd.shape[:-2], K.shape[:-2], Fk.shape[:-1], Fc.shape[:-1])
    r = M.shape[-1]
    Minv = np.linalg.inv(M)
    A = np.zeros(shape + (2 * r, 2 * r))
    A[..., :r, r:] = np.eye(r)
    A[..., r:, :r] = -Minv @ K
    A[..., r:, r:] = -Minv @ Cd
    B = np.zeros(shape + (2 * r, 2))
    B[..., r:, 0] = np.einsum("...ij,...j->...i", Minv, Fk)
    B[..., r:, 1] = np.einsum("...ij,...j->...i", Minv, Fc)
    C = np.zeros(shape + (3, 2 * r))
    D = np.zeros(shape + (3, 2))
    C[..., 0, :] = A[..., r + body, :]
    D[..., 0, :] = B[..., r + body, :]
    C[..., 1, wheel] = -tyre_stiffness
    C[..., 1, r + wheel] = -tyre_damping
    D[..., 1, :] = [tyre_stiffness, tyre_damping]
    C[..., 2, wheel] = 1.0
    C[..., 2, body] = -1.0
    states = tuple(dofs) + tuple(f"{d}_dot" for d in dofs)
    return LinearModel(A, B, C, D, name=name, states=states)


def _coupling(k):
    """Stiffness (or damping) matrix block of an element joining dofs 0 and 1."""
    k = np.asarray(k, dtype=float)[..., None, None]
    return k * np.array([[1.0, -1.0], [-1.0, 1.0]])


def two_mass(vehicle: "QuarterCar", ks: ArrayLike = 0.0, cs: ArrayLike = 0.0, gains: ArrayLike | None = None,
             road_relative: bool = False, name: str = "two-mass quarter car") -> LinearModel:
    """The quarter car of Fig 4.1 (eq 4.1), optionally with an actuator force u.

    Degrees of freedom are the wheel x1 and the body x2. The actuator acts between
    them with the sign that reproduces the thesis's tables (body on +u, wheel on -u; the
    other sign fails Tables 5.1 and 5.2, ``tests/test_optimal.py``): the body
    equation is mb x2'' = ... + u and the wheel equation mw x1'' = ... - u.

    Parameters
    ----------
    vehicle : QuarterCar
    ks, cs : array_like
        Suspension spring stiffness (N/m) and damping (N s/m); broadcast together.
    gains : array_like, shape (..., 4), optional
        Actuator law u = k1 s1 + k2 s2 + k3 x1' + k4 x2'. With ``road_relative``
        False, (s1, s2) = (x1, x2) (the limited-state law of eq 5.5); with True,
        (s1, s2) = (x1 - x0, x2 - x0) (the full-state law of section 2.3.1).
    road_relative : bool, optional
    name : str, optional

    Returns
    -------
    LinearModel
        States (x1, x2, x1', x2').
    """
    ks, cs = np.broadcast_arrays(np.asarray(ks, dtype=float), np.asarray(cs, dtype=float))
    mw, mb, kt, ct = vehicle.wheel_mass, vehicle.body_mass, vehicle.tyre_stiffness, vehicle.tyre_damping
    K = _coupling(ks) + np.diag([kt, 0.0])
    Cd = _coupling(cs) + np.diag([ct, 0.0])
    Fk = np.broadcast_to(np.array([kt, 0.0]), ks.shape + (2,)).copy()
    Fc = np.array([ct, 0.0])
    if gains is not None:
        g = np.asarray(gains, dtype=float)
        # u = g[:2] . x + g[2:] . x' (- (g1 + g2) x0 when road relative); +u on body, -u on wheel.
        sign = np.array([-1.0, 1.0])[:, None]
        K = K - sign * g[..., None, :2]
        Cd = Cd - sign * g[..., None, 2:]
        if road_relative:
            Fk = Fk + np.array([-1.0, 1.0]) * (-(g[..., 0] + g[..., 1]))[..., None]
    M = np.diag([mw, mb])
    return from_second_order(M, Cd, K, Fk, Fc, body=1, wheel=0, tyre_stiffness=kt, tyre_damping=ct,
                             name=name, dofs=("x1", "x2"))


def three_mass(vehicle: "QuarterCar", ks: ArrayLike, cs: ArrayLike, absorber_mass: ArrayLike, ka: ArrayLike,
               ca: ArrayLike, name: str = "three-mass quarter car") -> LinearModel:
    """The quarter car with a dynamic absorber on the wheel (Fig 4.12, eq 4.5).

    Parameters
    ----------
    vehicle : QuarterCar
    ks, cs : array_like
        Suspension stiffness and damping.
    absorber_mass : array_like
        ma, kg (must be positive; a zero absorber is the two-mass system).
    ka, ca : array_like
        Absorber spring stiffness and damping to the wheel.
    name : str, optional

    Returns
    -------
    LinearModel
        States (x1, x2, x3, x1', x2', x3').
    """
    ks, cs, ma, ka, ca = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (ks, cs, absorber_mass, ka, ca)))
    mw, mb, kt, ct = vehicle.wheel_mass, vehicle.body_mass, vehicle.tyre_stiffness, vehicle.tyre_damping
    shape = ks.shape
    zeros = np.zeros(shape)

    def element_matrix(k_susp, k_abs, k_tyre):
        # dofs (wheel, body, absorber)
        return np.stack([
            np.stack([k_susp + k_abs + k_tyre, -k_susp, -k_abs], axis=-1),
            np.stack([-k_susp, k_susp, zeros], axis=-1),
            np.stack([-k_abs, zeros, k_abs], axis=-1),
        ], axis=-2)

    K = element_matrix(ks, ka, kt + zeros)
    Cd = element_matrix(cs, ca, ct + zeros)
    M = np.zeros(shape + (3, 3))
    M[..., 0, 0], M[..., 1, 1], M[..., 2, 2] = mw, mb, ma
    Fk = np.array([kt, 0.0, 0.0])
    Fc = np.array([ct, 0.0, 0.0])
    return from_second_order(M, Cd, K, Fk, Fc, body=1, wheel=0, tyre_stiffness=kt, tyre_damping=ct,
                             name=name, dofs=("x1", "x2", "x3"))
