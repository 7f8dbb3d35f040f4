"""Slow-active suspension: a band-limited actuator in series with the suspension spring (thesis ch. 7).

The model of Fig 7.1 (eq 7.1-7.3): the wheel x1 and the body x2 are joined by a
damper Cs and by a spring Ks whose upper end is driven by an actuator. The
actuator displacement is the demand

    u = Ks1 x1 + Ks2 x2 + Ks3 x1' + Ks4 x2'          (a displacement, m)

passed through a second-order low-pass filter (eq 7.2),

    x5'' + 2 zeta wf x5' + wf^2 x5 = u,      u' = wf^2 x5,

so the feedback gains are dimensionless (Ks1, Ks2) and in seconds (Ks3, Ks4); the
thesis's "N/m" and "Ns/m" units in Table 7.1 are labels carried over from chapter 5.

Sign convention (checked against Table 7.1, see ``tests/test_slowactive.py``): the
actuator end sits at x2 + u', so the spring force on the wheel is
-Ks (x1 - x2 - u') and on the body +Ks (x1 - x2 - u'). With that, Table 7.1
reproduces from its printed gains; with the sign printed in eq 7.1, 7.3 and 7.6
(-Ks (x1 - x2 + u') on the wheel) most of its rows are unstable. Equivalently, the
printed equations hold with the demand of the opposite sign.

Two descriptions are built from the same matrices:

* :func:`slow_active` - a :class:`qsusp.linear.LinearModel` batch (designs, cut-off
  frequencies) driven by the road [x0, x0'], for the frequency-domain evaluation of
  chapter 3;
* :func:`slow_active_problem` - the stochastic-regulator problem of eq 7.4-7.6 for
  the limited-state optimiser: the plant augmented by the road state of eq 7.4
  (Hac's band-limited road), the controlled variables (tyre deflection x1 - x0,
  working space x2 - x1, body force mb x2'') weighted by diag(q1, q2, q3), and the
  measurement of (x1, x2, x1', x2').
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass, field

import numpy as np

from .errors import UnstableSystemError
from .models import from_second_order
from .optimal import LimitedStateProblem, optimise_limited_state

if TYPE_CHECKING:
    from collections.abc import Mapping, Sequence
    from typing import Any
    from .linear import LinearModel
    from .vehicle import QuarterCar
    import numpy.typing as npt

__all__ = [
    "FILTER_DAMPING",
    "PLANT_STATES",
    "PROBLEM_STATES",
    "MEASURED",
    "LAW_FORMS",
    "filter_response",
    "slow_active",
    "SlowActiveProblem",
    "slow_active_problem",
    "hac_road_rate",
    "hac_noise_intensity",
    "law_settings",
    "SlowActiveLaw",
    "optimal_law",
    "optimal_laws_over_cutoff",
]

FILTER_DAMPING = 0.707
"""Damping ratio of the actuator's low-pass filter (section 7.2)."""

PLANT_STATES = ("x1", "x2", "x5", "x1_dot", "x2_dot", "x5_dot")
"""States of :func:`slow_active`: wheel, body, filter state, then their rates."""

PROBLEM_STATES = PLANT_STATES + ("x0",)
"""States of :func:`slow_active_problem`: the plant states, then the road displacement."""

MEASURED = (0, 1, 3, 4)
"""Indices of the measured states (x1, x2, x1', x2') in ``PLANT_STATES``."""

LAW_FORMS = {
    # Ks1 = Ks2: the demand measures x1 + x2 and the two velocities; the series spring keeps its
    # static stiffness (the form of every printed law of Table 7.1, to within its rounding).
    "equal_displacement": np.array([[[1.0, 1.0, 0.0, 0.0]], [[0.0, 0.0, 1.0, 0.0]], [[0.0, 0.0, 0.0, 1.0]]]),
    # four independent gains; the index then tends to its infimum at Ks1 = -Ks2 = 1, where the actuator
    # cancels the spring statically and the closed loop has a pole at the origin.
    "free": np.eye(4).reshape(4, 1, 4),
}
"""Parametrisations of the gains searched by :func:`optimal_law` (bases of u = Ks . (M x))."""


def filter_response(f: npt.ArrayLike, fc: npt.ArrayLike, damping: float) -> np.ndarray:
    """Frequency response of the actuator filter wf^2 / (s^2 + 2 zeta wf s + wf^2) (eq 7.2, Fig 7.2).

    Parameters
    ----------
    f : array_like, shape (nf,)
        Frequencies, Hz.
    fc : array_like
        Cut-off frequencies wf / 2 pi, Hz (positive); any shape.
    damping : float
        Filter damping ratio zeta (config ``slowactive.filter_damping``).

    Returns
    -------
    ndarray, shape fc.shape + (nf,), complex
    """
    f = np.asarray(f, dtype=float)
    wf = 2.0 * np.pi * np.asarray(fc, dtype=float)[..., None]
    if np.any(wf <= 0):
        raise ValueError("filter_response: cut-off frequencies must be positive")
    s = 2j * np.pi * f
    return wf**2 / (s**2 + 2.0 * damping * wf * s + wf**2)


def slow_active(vehicle: QuarterCar, ks: npt.ArrayLike, cs: npt.ArrayLike, gains: npt.ArrayLike, fc: npt.ArrayLike,
                filter_damping: float, name: str = "slow-active quarter car") -> LinearModel:
    """The slow-active quarter car (eq 7.1-7.3) as a batch of linear models.

    Degrees of freedom are the wheel x1, the body x2 and the filter state x5 (whose
    "mass" is 1), so the model is assembled by :func:`qsusp.models.from_second_order`:

        mw x1'' = -Ks (x1 - x2 - wf^2 x5) - Cs (x1' - x2') + Kt (x0 - x1) + Ct (x0' - x1')
        mb x2'' = +Ks (x1 - x2 - wf^2 x5) + Cs (x1' - x2')
        x5'' + 2 zeta wf x5' + wf^2 x5 = Ks1 x1 + Ks2 x2 + Ks3 x1' + Ks4 x2'

    Parameters
    ----------
    vehicle : QuarterCar
    ks, cs : array_like
        Series spring stiffness (N/m) and damper coefficient (N s/m).
    gains : array_like, shape (..., 4)
        (Ks1, Ks2, Ks3, Ks4): dimensionless, dimensionless, s, s.
    fc : array_like
        Filter cut-off frequency, Hz (positive; fc -> 0 tends to the passive system
        with the same Ks and Cs, but fc = 0 itself leaves two poles at the origin).
    filter_damping : float, optional
    name : str, optional

    Returns
    -------
    LinearModel
        States ``PLANT_STATES``; batch shape is the broadcast of ks, cs, fc and
        gains[..., 0].
    """
    g = np.asarray(gains, dtype=float)
    if g.shape[-1:] != (4,):
        raise ValueError(f"{name}: gains must have a last dimension of 4, got shape {g.shape}")
    ks, cs, fc = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (ks, cs, fc)), g[..., 0])[:3]
    if np.any(fc <= 0):
        raise ValueError(f"{name}: the filter cut-off must be positive (fc = 0 is the passive system)")
    g = np.broadcast_to(g, ks.shape + (4,))
    mw, mb, kt, ct = vehicle.wheel_mass, vehicle.body_mass, vehicle.tyre_stiffness, vehicle.tyre_damping
    wf2 = (2.0 * np.pi * fc) ** 2
    zeros = np.zeros(ks.shape)

    def matrix(rows):
        return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)

    K = matrix([[ks + kt, -ks, -ks * wf2],
                [-ks, ks, ks * wf2],
                [-g[..., 0], -g[..., 1], wf2]])
    Cd = matrix([[cs + ct, -cs, zeros],
                 [-cs, cs, zeros],
                 [-g[..., 2], -g[..., 3], 2.0 * filter_damping * np.sqrt(wf2)]])
    M = np.diag([mw, mb, 1.0])
    Fk = np.array([kt, 0.0, 0.0])
    Fc = np.array([ct, 0.0, 0.0])
    return from_second_order(M, Cd, K, Fk, Fc, body=1, wheel=0, tyre_stiffness=kt, tyre_damping=ct,
                             name=name, dofs=("x1", "x2", "x5"))


def hac_road_rate(alpha: npt.ArrayLike, speed: npt.ArrayLike) -> np.ndarray:
    """Break rate 1/tau = 2 pi U alpha (1/s) of Hac's road B / (alpha^2 + nu^2) in time (eq 7.4).

    Parameters
    ----------
    alpha : array_like
        Hac's road constant, cycles/m (the wavenumber below which the spectrum flattens).
    speed : array_like
        Road speed U, m/s.

    Returns
    -------
    ndarray
        1/tau, 1/s.
    """
    return 2.0 * np.pi * speed * alpha


def hac_noise_intensity(roughness: npt.ArrayLike, speed: npt.ArrayLike) -> np.ndarray:
    """White-noise intensity V of eq 7.4 for Hac's road D(nu) = B / (alpha^2 + nu^2).

    With x0' = -x0/tau + xi, E[xi(t) xi(t')] = V delta(t - t') and the one-sided
    wavenumber spectrum of the road equal to B / (alpha^2 + nu^2), V = 2 pi^2 B U
    (independent of alpha). The optimal gains do not depend on V; it only scales J.

    Parameters
    ----------
    roughness : array_like
        B of D(nu) = B / (alpha^2 + nu^2), the road's roughness as configured (D in m^3/cycle, nu in cycles/m).
    speed : array_like
        Road speed U, m/s.

    Returns
    -------
    ndarray
        V, m^2/s (xi is a road velocity; cycles counted as dimensionless).
    """
    return 2.0 * np.pi**2 * roughness * speed


@dataclass(frozen=True)
class SlowActiveProblem:
    """The stochastic-regulator problem of eq 7.4-7.6 for one slow-active design.

    The augmented state x = ``PROBLEM_STATES`` obeys x' = A x + B u + G xi, with the
    control u the displacement demand (thesis sign: u = +Ks . (M x)) and xi white
    noise of intensity V. The performance index is J = E[z' Q z + u' R u] with
    z = Cz x = (x1 - x0, x2 - x1, mb x2'').

    Attributes
    ----------
    A : ndarray, shape (7, 7)
        Open-loop (zero-gain) plant and road.
    B : ndarray, shape (7, 1)
        Control input (into the filter).
    G : ndarray, shape (7, 1)
        Noise input.
    V : ndarray, shape (7, 7)
        Noise covariance G v G^T.
    Cz : ndarray, shape (3, 7)
        Controlled variables: tyre deflection (m), working space (m), body force (N).
    Q : ndarray, shape (3, 3)
        diag(q1, q2, q3) (eq 7.5).
    R : ndarray, shape (1, 1)
        Control weight.
    M : ndarray, shape (4, 7)
        Measurement of (x1, x2, x1', x2').
    name : str
    states : tuple of str
    """

    A: np.ndarray
    B: np.ndarray
    G: np.ndarray
    V: np.ndarray
    Cz: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    M: np.ndarray
    name: str = "slow-active problem"
    states: tuple = field(default=PROBLEM_STATES)

    def closed_loop(self, gains):
        """Closed-loop matrix A + B Ks M for the thesis-sign gains (Ks1..Ks4)."""
        return self.A + self.B @ np.asarray(gains, dtype=float).reshape(1, 4) @ self.M

    @property
    def cost_matrix(self):
        """Cz^T Q Cz, the state weighting of the performance index."""
        return self.Cz.T @ self.Q @ self.Cz


def slow_active_problem(vehicle: QuarterCar, ks: float, cs: float, fc: float, weights: Sequence, road_rate: float,
                        noise_intensity: float, control_weight: float, filter_damping: float,
                        name: str | None = None) -> SlowActiveProblem:
    """Matrices of the optimisation problem of eq 7.3-7.6 for one design.

    Parameters
    ----------
    vehicle : QuarterCar
    ks, cs : float
        Series spring stiffness (N/m) and damper (N s/m).
    fc : float
        Filter cut-off frequency, Hz (positive).
    weights : sequence of 3 float
        (q1, q2, q3) on tyre deflection (m^2), working space (m^2) and body force (N^2).
    road_rate : float
        1/tau of eq 7.4 (1/s), e.g. :func:`hac_road_rate`; positive, so that the road
        state is bounded.
    noise_intensity : float, optional
        V of eq 7.4 (see :func:`hac_noise_intensity`); scales J only.
    control_weight : float, optional
        R on the squared displacement demand (m^2).
    filter_damping : float, optional
    name : str, optional

    Returns
    -------
    SlowActiveProblem
    """
    name = name or f"slow-active Ks={ks:g} Cs={cs:g} fc={fc:g} Hz"
    if not road_rate > 0:
        raise ValueError(f"{name}: road_rate (1/tau) must be positive, got {road_rate!r}")
    q = np.asarray(weights, dtype=float)
    if q.shape != (3,) or np.any(q < 0):
        raise ValueError(f"{name}: weights must be three non-negative numbers, got {weights!r}")
    plant = slow_active(vehicle, float(ks), float(cs), np.zeros(4), float(fc), filter_damping, name=name)
    n = plant.n_states
    b_road, b_rate = plant.B[:, 0], plant.B[:, 1]
    if plant.D[0, 1] != 0.0:
        raise ValueError(f"{name}: body acceleration has a direct road-velocity term; J would be infinite")
    A = np.zeros((n + 1, n + 1))
    A[:n, :n] = plant.A
    A[:n, n] = b_road - road_rate * b_rate  # x0' = -x0/tau + xi substituted into the road-velocity input
    A[n, n] = -road_rate
    G = np.append(b_rate, 1.0)[:, None]
    B = np.zeros((n + 1, 1))
    B[PLANT_STATES.index("x5_dot"), 0] = 1.0
    Cz = np.zeros((3, n + 1))
    Cz[0, 0], Cz[0, n] = 1.0, -1.0
    Cz[1, 0], Cz[1, 1] = -1.0, 1.0
    Cz[2, :n] = vehicle.body_mass * plant.C[0]
    Cz[2, n] = vehicle.body_mass * plant.D[0, 0]
    Mmeas = np.zeros((4, n + 1))
    Mmeas[np.arange(4), list(MEASURED)] = 1.0
    return SlowActiveProblem(A=A, B=B, G=G, V=noise_intensity * (G @ G.T), Cz=Cz, Q=np.diag(q),
                             R=np.array([[float(control_weight)]]), M=Mmeas, name=name)


def law_settings(section: Mapping, road: Mapping) -> dict:
    """Keyword arguments of :func:`optimal_law` (and the sweeps and searches built on it) from settings.

    Parameters
    ----------
    section : mapping
        ``road_alpha`` (Hac's road constant of eq 7.4, cycles/m), ``control_weight`` (R),
        ``law_form``, ``gtol``, ``gain_scale`` and ``filter_damping`` (the workflow's ``slowactive`` section).
    road : mapping
        ``roughness`` and ``speed`` of the road (B and U).

    Returns
    -------
    dict
        ``road_rate``, ``noise_intensity``, ``control_weight``, ``form``, ``gtol``, ``gain_scale``,
        ``filter_damping``.
    """
    return dict(road_rate=hac_road_rate(section["road_alpha"], road["speed"]),
                noise_intensity=hac_noise_intensity(road["roughness"], road["speed"]),
                control_weight=float(section["control_weight"]), form=section["law_form"],
                gtol=float(section["gtol"]), gain_scale=float(section["gain_scale"]),
                filter_damping=float(section["filter_damping"]))


@dataclass(frozen=True)
class SlowActiveLaw:
    """An optimal slow-active law (limited-state optimum of eq 7.4-7.6).

    Attributes
    ----------
    gains : ndarray, shape (4,)
        (Ks1, Ks2, Ks3, Ks4) in the thesis sign, u = +Ks . (x1, x2, x1', x2').
    fc : float
        Filter cut-off, Hz.
    weights : tuple of float
        (q1, q2, q3).
    J : float
        Performance index at the optimum (under the noise intensity used).
    relative_grad : float
        Scale-free optimality measure of :func:`qsusp.optimal.optimise_limited_state`.
    converged : bool
    iterations : int
    """

    gains: np.ndarray
    fc: float
    weights: tuple
    J: float
    relative_grad: float
    converged: bool
    iterations: int


def optimal_law(vehicle: QuarterCar, ks: float, cs: float, fc: float, weights: Sequence, road_rate: float,
                noise_intensity: float, control_weight: float, start: npt.ArrayLike | None = None,
                form: str = "equal_displacement", *, gtol: float, gain_scale: float,
                filter_damping: float) -> SlowActiveLaw:
    """The optimal 4-gain slow-active law for one design and cut-off (section 7.2).

    Builds :func:`slow_active_problem` and minimises its index with the shared
    limited-state optimiser :func:`qsusp.optimal.optimise_limited_state` (BFGS on the
    analytic gradient of eq 2.22, closed-loop stability tested at every trial), whose
    convention u = -K M x is converted here to the thesis's u = +Ks M x.

    Parameters
    ----------
    vehicle : QuarterCar
    ks, cs, fc : float
        Series spring (N/m), damper (N s/m), filter cut-off (Hz).
    weights : sequence of 3 float
        (q1, q2, q3) of eq 7.5.
    road_rate, noise_intensity, control_weight : float
        As in :func:`slow_active_problem`.
    start : array_like, shape (4,), optional
        Starting gains (thesis sign); must stabilise and lie in ``form``. Default zero
        (the passive system, stable whenever Cs > 0).
    form : str, optional
        A key of :data:`LAW_FORMS`: "equal_displacement" (Ks1 = Ks2, three parameters)
        or "free" (four).
    gtol : float
        Convergence tolerance on the relative gradient (config ``slowactive.gtol``).
    gain_scale : float
        Typical gain magnitude, scaling the search variables (config ``slowactive.gain_scale``).
    filter_damping : float
        Of the actuator filter (config ``slowactive.filter_damping``).

    Returns
    -------
    SlowActiveLaw

    Raises
    ------
    UnstableSystemError
        If the starting gains do not stabilise the closed loop.
    """
    problem = slow_active_problem(vehicle, ks, cs, fc, weights, road_rate, noise_intensity, control_weight,
                                  filter_damping)
    if form not in LAW_FORMS:
        raise ValueError(f"{problem.name}: unknown law form {form!r}; use one of {sorted(LAW_FORMS)}")
    basis = -LAW_FORMS[form]  # the optimiser's K = -Ks
    lsp = LimitedStateProblem(A=problem.A, B=problem.B, M=problem.M, Q=problem.cost_matrix, R=problem.R,
                              V=problem.V, basis=basis, name=problem.name)
    K0 = -np.reshape(np.zeros(4) if start is None else np.asarray(start, dtype=float), (1, 4))
    flat = basis.reshape(len(basis), -1)
    if np.linalg.norm(flat.T @ np.linalg.lstsq(flat.T, K0.ravel(), rcond=None)[0] - K0.ravel()) > 1e-12:
        raise ValueError(f"{problem.name}: starting gains {start} are not of the form {form!r}")
    result = optimise_limited_state(lsp, K0, scale=np.full(len(basis), gain_scale), gtol=gtol)
    return SlowActiveLaw(gains=-result.gains[0], fc=float(fc), weights=tuple(float(q) for q in weights), J=result.J,
                         relative_grad=result.relative_grad, converged=result.converged,
                         iterations=result.iterations)


def optimal_laws_over_cutoff(vehicle: QuarterCar, ks: float, cs: float, cutoffs: npt.ArrayLike,
                             weights: Sequence[float], road_rate: float, noise_intensity: float, control_weight: float,
                             start: npt.ArrayLike | None = None, **options: Any) -> list[SlowActiveLaw]:
    """Optimal laws along a sweep of filter cut-offs, each search started from the previous optimum.

    Parameters
    ----------
    vehicle : QuarterCar
    ks, cs : float
    cutoffs : array_like
        Positive cut-off frequencies, Hz, in increasing order (the optimum moves
        smoothly with fc, so each is a good start for the next).
    weights, road_rate, noise_intensity, control_weight :
        As in :func:`optimal_law`.
    start : array_like, shape (4,), optional
        Starting gains at the first cut-off (default zero, the passive system).
    **options
        Passed to :func:`optimal_law` (``gtol``, ``gain_scale``, ``filter_damping``).

    Returns
    -------
    list of SlowActiveLaw
        A law that did not converge from the previous optimum is searched again from the
        passive system; ``converged`` stays False where neither search converged (at
        small cut-offs the index can have its infimum on the stability boundary).
    """
    cutoffs = np.asarray(cutoffs, dtype=float)
    if np.any(np.diff(cutoffs) <= 0) or np.any(cutoffs <= 0):
        raise ValueError(f"optimal_laws_over_cutoff: cut-offs must be positive and increasing, got {cutoffs}")
    laws, previous = [], start
    for fc in cutoffs:
        try:
            law = optimal_law(vehicle, ks, cs, fc, weights, road_rate, noise_intensity, control_weight,
                              start=previous, **options)
        except UnstableSystemError:
            law = None  # the previous optimum does not stabilise this cut-off
        if law is None or not law.converged:
            # restart from the passive system; keep the better of the two searches
            cold = optimal_law(vehicle, ks, cs, fc, weights, road_rate, noise_intensity, control_weight, **options)
            if law is None or (cold.converged, -cold.J) > (law.converged, -law.J):
                law = cold
        laws.append(law)
        previous = law.gains
    return laws
