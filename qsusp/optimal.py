"""Stochastic linear optimal control: full-state Riccati laws and limited-state gradient optimisation.

The generic part works on plain matrices (thesis section 2.2, Kwakernaak and Sivan 1972):

    x' = A x + B u + v,        E[v(t) v(tau)^T] = V delta(t - tau),
    J  = lim E[x^T Q x + 2 x^T N u + u^T R u],

with ``Q`` the *state* weight (for controlled variables z = C x weighted by Qz pass
``Q = C^T Qz C``), ``N`` an optional cross weight (n x p) and ``R`` the control weight.

* Full state (eq 2.5-2.7): u = -F x with F from the algebraic Riccati equation;
  :func:`full_state_law` checks stabilisability of (A, B) and detectability of the
  weighted output first and refuses a problem without a stabilising solution.
* Limited state (eq 2.15-2.22): u = -K g with g = M x. For a gain K the closed loop
  is A_cl = A - B K M, and

      A_cl Wc + Wc A_cl^T + V = 0,          A_cl^T Wo + Wo A_cl + Q_cl = 0,
      Q_cl = Q - N K M - M^T K^T N^T + M^T K^T R K M,
      J = trace(Wo V) = trace(Wc Q_cl),
      dJ/dK = 2 (R K M - N^T - B^T Wo) Wc M^T

  (eq 2.22 plus the cross term). :func:`optimise_limited_state` minimises J over a
  chosen subset of the entries of K (or over any affine parametrisation) with scipy's
  BFGS on the analytic gradient, testing closed-loop stability at every trial point
  (an unstable trial has J = +inf, so the line search backtracks into the stable set).

The quarter-car part (section 2.3) builds the matrices of eq 2.24-2.29, Thompson's
transformation x_s = S x (section 2.3.1) and the three measurement forms of
section 2.4.2, and converts every law to the printed convention

    u = k1 s1 + k2 s2 + k3 x1' + k4 x2',

which is the ``gains`` argument of :func:`qsusp.models.two_mass`: (s1, s2) = (x1 - x0, x2 - x0)
(``road_relative=True``) for full-state laws and (x1, x2) for limited-state laws.
States of the quarter car are x = (x0, x1, x2, x1', x2') with x0 the road, x1 the
wheel and x2 the body; the body equation is mb x2'' = u and the wheel equation
mw x1'' = -u + Kt (x0 - x1) (eq 2.23).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy import linalg

from .errors import InfeasibleDesignError, QsuspError, UnstableSystemError
from .linear import evaluate
from .memo import RecentResults
from .models import two_mass

if TYPE_CHECKING:
    import numpy.typing as npt
    from .linear import Band, LinearModel
    from .road import Road
    from .vehicle import QuarterCar

__all__ = [
    "active_sweep",
    "controllability_rank",
    "observability_rank",
    "is_stabilizable",
    "is_detectable",
    "FullStateLaw",
    "full_state_law",
    "limited_state_cost",
    "LimitedStateProblem",
    "LimitedStateResult",
    "optimise_limited_state",
    "QuarterCarSystem",
    "quarter_car_system",
    "thompson_transform",
    "thompson_subsystem",
    "road_noise_intensity",
    "MEASUREMENT_FORMS",
    "QuarterCarLaw",
    "quarter_car_full_state",
    "quarter_car_limited_state_problem",
    "quarter_car_limited_state",
    "printed_gains",
    "limited_state_start",
    "law_model",
    "stationary_weights",
    "quarter_car_law",
]


# ---------------------------------------------------------------------------------------------
# Structural tests (eq 2.9, 2.10 and the PBH form used for stabilisability/detectability)
# ---------------------------------------------------------------------------------------------

def _rank(matrix, rtol=1e-9):
    s = linalg.svdvals(np.atleast_2d(matrix))
    return int(np.sum(s > rtol * (s[0] if s.size and s[0] > 0 else 1.0)))


def _balanced(A):
    """Diagonal similarity scaling so that rank decisions do not depend on units."""
    _, (scale, _) = linalg.matrix_balance(A, permute=False, separate=True)
    return scale


def controllability_rank(A: np.ndarray, B: np.ndarray, rtol: float = 1e-9) -> int:
    """Rank of [B, AB, ..., A^(n-1) B] (eq 2.9), computed on a balanced realisation.

    Parameters
    ----------
    A : ndarray, shape (n, n)
    B : ndarray, shape (n, p)
    rtol : float, optional
        Singular values below ``rtol`` times the largest count as zero.

    Returns
    -------
    int
    """
    A, B = np.atleast_2d(np.asarray(A, float)), np.asarray(B, float).reshape(len(A), -1)
    d = _balanced(A)
    Ab, Bb = A * (1 / d)[:, None] * d[None, :], B / d[:, None]
    blocks, X = [], Bb
    for _ in range(len(A)):
        # each block is normalised: rank is insensitive to column scaling
        blocks.append(X / max(np.linalg.norm(X), np.finfo(float).tiny))
        X = Ab @ X
    return _rank(np.hstack(blocks), rtol)


def observability_rank(A: np.ndarray, C: np.ndarray, rtol: float = 1e-9) -> int:
    """Rank of [C^T, A^T C^T, ..., (A^T)^(n-1) C^T] (eq 2.10).

    Parameters
    ----------
    A : ndarray, shape (n, n)
    C : ndarray, shape (q, n)
    rtol : float, optional

    Returns
    -------
    int
    """
    A = np.atleast_2d(np.asarray(A, float))
    return controllability_rank(A.T, np.asarray(C, float).reshape(-1, len(A)).T, rtol)


#: PBH results by (A, B, rtol): a weight search designs one law per trial weight on the same (A, B), whose
#: stabilisability test (an eigendecomposition and an SVD per unstable mode) is then the same computation each time.
_PBH_CACHE_SIZE = 64
_pbh_cache = RecentResults(_PBH_CACHE_SIZE)


def _pbh_deficient_modes(A, B, rtol):
    """Eigenvalues lambda of A with Re >= 0 at which [A - lambda I, B] loses rank (remembered per A, B, rtol)."""
    A, B = np.asarray(A, dtype=float), np.asarray(B, dtype=float)
    key = (A.shape, B.shape, A.tobytes(), B.tobytes(), float(rtol))
    return list(_pbh_cache.get_or_compute(key, lambda: tuple(_pbh_modes(A, B, rtol))))


def _pbh_modes(A, B, rtol):
    """:func:`_pbh_deficient_modes` computed."""
    n = len(A)
    scale = max(np.linalg.norm(A, 2), 1.0)
    bad = []
    for lam in np.linalg.eigvals(A):
        if lam.real < -rtol * scale:
            continue
        pencil = np.hstack([A - lam * np.eye(n), B * (scale / max(np.linalg.norm(B, 2), np.finfo(float).tiny))])
        s = linalg.svdvals(pencil)
        if s[n - 1] <= 1e-7 * s[0]:
            bad.append(complex(lam))
    return bad


def is_stabilizable(A: np.ndarray, B: np.ndarray, rtol: float = 1e-10) -> bool:
    """True when every mode of A with Re >= 0 is controllable from B (PBH test).

    Parameters
    ----------
    A : ndarray, shape (n, n)
    B : ndarray, shape (n, p)
    rtol : float, optional
        Eigenvalues with real part below -rtol * ||A|| count as stable.

    Returns
    -------
    bool
    """
    A = np.atleast_2d(np.asarray(A, float))
    return not _pbh_deficient_modes(A, np.asarray(B, float).reshape(len(A), -1), rtol)


def is_detectable(A: np.ndarray, C: np.ndarray, rtol: float = 1e-10) -> bool:
    """True when every mode of A with Re >= 0 is observable from C (PBH test on (A^T, C^T)).

    Parameters
    ----------
    A : ndarray, shape (n, n)
    C : ndarray, shape (q, n)
    rtol : float, optional

    Returns
    -------
    bool
    """
    A = np.atleast_2d(np.asarray(A, float))
    return not _pbh_deficient_modes(A.T, np.asarray(C, float).reshape(-1, len(A)).T, rtol)


def _weight_factor(Q):
    """C with C^T C = Q for a symmetric non-negative definite Q."""
    w, U = np.linalg.eigh(0.5 * (Q + Q.T))
    keep = w > 1e-12 * max(w.max(initial=0.0), np.finfo(float).tiny)
    return (U[:, keep] * np.sqrt(w[keep])).T


# ---------------------------------------------------------------------------------------------
# Full-state law (eq 2.5-2.8)
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class FullStateLaw:
    """The steady-state stochastic linear regulator u = -F x.

    Attributes
    ----------
    F : ndarray, shape (p, n)
        Feedback gain, u = -F x (eq 2.5, 2.6).
    P : ndarray, shape (n, n)
        Stabilising solution of the algebraic Riccati equation (eq 2.7).
    eigenvalues : ndarray, shape (n,)
        Closed-loop eigenvalues of A - B F.
    J : float or None
        Performance index trace(P V) (eq 2.8), when a noise intensity V was given.
    """

    F: np.ndarray
    P: np.ndarray
    eigenvalues: np.ndarray
    J: float | None = None


def full_state_law(A: np.ndarray, B: np.ndarray, Q: np.ndarray, R: np.ndarray, N: np.ndarray | None = None,
                   V: np.ndarray | None = None, name: str = "system") -> FullStateLaw:
    """Optimal full-state feedback of the stochastic linear regulator.

    Solves A^T P + P A - (P B + N) R^-1 (B^T P + N^T) + Q = 0 as python-control's
    ``lqr(A, B, Q, R, N, method='scipy')`` does (:func:`_lqr`; ``tests/test_optimal_lqr.py`` holds the two
    equal) after checking the conditions of section 2.2.1.

    Parameters
    ----------
    A : ndarray, shape (n, n)
    B : ndarray, shape (n, p)
    Q : ndarray, shape (n, n)
        State weight (C^T Qz C for controlled variables z = C x).
    R : ndarray, shape (p, p) or float
        Control weight, positive definite.
    N : ndarray, shape (n, p), optional
        Cross weight of 2 x^T N u.
    V : ndarray, shape (n, n), optional
        White-noise intensity; if given, J = trace(P V) is returned.
    name : str, optional
        System name used in errors.

    Returns
    -------
    FullStateLaw

    Raises
    ------
    UnstableSystemError
        If (A, B) is not stabilisable or the weighted output is not detectable, so that
        no stabilising steady-state solution exists (conditions (a), (b) of section 2.2.1).
    InfeasibleDesignError
        If R is not positive definite or the Riccati solver fails.
    """
    A = np.atleast_2d(np.asarray(A, float))
    n = len(A)
    B = np.asarray(B, float).reshape(n, -1)
    p = B.shape[1]
    Q = np.asarray(Q, float).reshape(n, n)
    R = np.asarray(R, float).reshape(p, p)
    N = np.zeros((n, p)) if N is None else np.asarray(N, float).reshape(n, p)
    if np.any(np.linalg.eigvalsh(0.5 * (R + R.T)) <= 0):
        raise InfeasibleDesignError(name, "control weight R must be positive definite for a full-state law")
    bad = _pbh_deficient_modes(A, B, 1e-10)
    if bad:
        raise UnstableSystemError(name, f"(A, B) is not stabilisable: mode(s) {_fmt(bad)} cannot be moved by u")
    Rinv = np.linalg.inv(R)
    A_eff, Q_eff = A - B @ Rinv @ N.T, Q - N @ Rinv @ N.T
    bad = _pbh_deficient_modes(A_eff.T, _weight_factor(Q_eff).T, 1e-10)
    if bad:
        raise UnstableSystemError(
            name, f"weighted output not detectable: mode(s) {_fmt(bad)} unstable and absent from the index")
    try:
        F, P, eig = _lqr(A, B, Q, R, N)
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise InfeasibleDesignError(name, f"Riccati equation has no stabilising solution ({exc})") from exc
    F, P, eig = np.asarray(F), np.asarray(P), np.asarray(eig)
    if np.any(eig.real >= 0):
        raise UnstableSystemError(name, f"Riccati solution does not stabilise: eigenvalues {_fmt(eig)}")
    J = None if V is None else float(np.trace(P @ np.asarray(V, float).reshape(n, n)))
    return FullStateLaw(F=F, P=P, eigenvalues=eig, J=J)


def _lqr(A, B, Q, R, N):
    """(F, P, closed-loop eigenvalues) of the regulator: the computation of python-control's
    ``lqr(A, B, Q, R, N, method="scipy")`` (its ``care`` with the cross weight and E = I: scipy's generalised
    Riccati solver, F = R^-1 (B^T P E + N^T), the eigenvalues of the pencil (A - B F, E)), step for step, so
    the law is the same to the bit, without importing python-control (about 2 s of CPU per job that designs
    a law). Its shape checks are the callers'; its symmetry test of Q and R is kept.
    """
    eps = np.finfo(float).eps
    for label, weight in (("Q", Q), ("R", R)):
        if not ((weight - weight.T) < eps).all():
            raise ValueError(f"{label} must be a symmetric matrix")
    E = np.eye(A.shape[0])
    P = linalg.solve_continuous_are(A, B, Q, R, s=N, e=E)
    F = np.linalg.solve(R, B.T @ P @ E + N.T)
    eig, _ = linalg.eig(A - B @ F, E)
    return F, P, eig


def _fmt(values):
    return ", ".join(f"{complex(v).real:.4g}{complex(v).imag:+.4g}j" for v in values)


# ---------------------------------------------------------------------------------------------
# Limited-state law (eq 2.15-2.22)
# ---------------------------------------------------------------------------------------------

def limited_state_cost(A: np.ndarray, B: np.ndarray, M: np.ndarray, K: np.ndarray, Q: np.ndarray, R: np.ndarray,
                       V: np.ndarray, N: np.ndarray | None = None, name: str = "system") -> tuple:
    """Performance index and its gradient for the output feedback u = -K M x.

    Parameters
    ----------
    A : ndarray, shape (n, n)
    B : ndarray, shape (n, p)
    M : ndarray, shape (m, n)
        Measurement matrix, g = M x (eq 2.15).
    K : ndarray, shape (p, m)
        Gain, u = -K g (eq 2.16).
    Q : ndarray, shape (n, n)
        State weight.
    R : ndarray, shape (p, p)
        Control weight (may be zero when the index does not weight u).
    V : ndarray, shape (n, n)
        White-noise intensity.
    N : ndarray, shape (n, p), optional
        Cross weight of 2 x^T N u.
    name : str, optional

    Returns
    -------
    J : float
        trace(Wo V) (eq 2.19).
    grad : ndarray, shape (p, m)
        dJ/dK = 2 (R K M - N^T - B^T Wo) Wc M^T (eq 2.22 with the cross term).

    Raises
    ------
    UnstableSystemError
        If A - B K M has an eigenvalue with non-negative real part (J is then unbounded).
    """
    A, B, M, K, Q, R, V, N = _as_problem_arrays(A, B, M, K, Q, R, V, N)
    return _cost_and_gradient(A, B, M, K, Q, R, V, N, name)


def _as_problem_arrays(A, B, M, K, Q, R, V, N):
    A = np.atleast_2d(np.asarray(A, float))
    n = len(A)
    B = np.asarray(B, float).reshape(n, -1)
    p = B.shape[1]
    M = np.asarray(M, float).reshape(-1, n)
    K = np.asarray(K, float).reshape(p, M.shape[0])
    Q = np.asarray(Q, float).reshape(n, n)
    R = np.asarray(R, float).reshape(p, p)
    V = np.asarray(V, float).reshape(n, n)
    N = np.zeros((n, p)) if N is None else np.asarray(N, float).reshape(n, p)
    return A, B, M, K, Q, R, V, N


_GEES, _TRSYL = linalg.get_lapack_funcs(("gees", "trsyl"), dtype=np.float64)
_GEES_LWORK = {}  # state count -> the optimal workspace of dgees (a workspace query per size, not per call)


def _real_schur(a):
    """Real Schur form a = u r u^T by dgees, as ``scipy.linalg.schur(a, output="real")`` computes it (the same
    LAPACK call and workspace, so the same bits), without its per-call validation; also the eigenvalues.

    Returns
    -------
    r, u : ndarray
        Quasi-upper-triangular factor and orthogonal factor.
    eigenvalues : ndarray of complex
        From dgees's (wr, wi).
    """
    n = a.shape[0]
    lwork = _GEES_LWORK.get(n)
    if lwork is None:
        lwork = _GEES_LWORK[n] = _GEES(lambda x: None, a, lwork=-1)[-2][0].real.astype(np.int_)
    r, _, wr, wi, u, _, info = _GEES(lambda x, y=None: None, a, lwork=lwork, overwrite_a=False, sort_t=0)
    if info != 0:
        raise np.linalg.LinAlgError(f"Schur form not found (dgees info {info})")
    return r, u, wr + 1j * wi


def _lyapunov(a, q, schur=None):
    """X with a X + X a^T = q, for real finite float64 matrices: ``scipy.linalg.solve_continuous_lyapunov``'s
    algorithm (real Schur form of a by dgees, then dtrsyl) with the same LAPACK calls in the same order, so its
    result is the same to the bit, without its per-call validation and dispatch, which cost several times the
    arithmetic on the quarter car's 5 x 5 systems (the limited-state searches solve two per cost evaluation,
    tens of thousands per design table).

    Parameters
    ----------
    a, q : ndarray, shape (n, n)
    schur : tuple, optional
        ``_real_schur(a)``, when the caller has it already.
    """
    r, u, _ = _real_schur(a) if schur is None else schur
    y, scale, info = _TRSYL(r, r, u.T.dot(q.dot(u)), tranb="T")
    if info < 0:
        raise ValueError(f"dtrsyl: illegal value in argument {-info}")
    if info == 1:  # as scipy warns: the solution is that of slightly perturbed coefficients
        warnings.warn("Lyapunov equation: a has an eigenvalue pair whose sum is very close to or exactly zero; "
                      "the solution is obtained via perturbing the coefficients", RuntimeWarning, stacklevel=2)
    y *= scale
    return u.dot(y).dot(u.T)


def _cost_and_gradient(A, B, M, K, Q, R, V, N, name):
    KM = K @ M
    Acl = A - B @ KM
    # the array methods, not np.all / np.any: the searches call this tens of thousands of times per table, and the
    # functions' dispatch cost a fifth of its time on the quarter car's 5 x 5 systems
    if not (np.isfinite(Acl).all() and np.isfinite(Q).all() and np.isfinite(R).all()):
        raise InfeasibleDesignError(name, "closed loop or weights not finite (weights or gains diverged)")
    schur = _real_schur(Acl)  # its eigenvalues decide stability, its factors solve for Wc
    eig = schur[2]
    if (eig.real >= 0).any():
        worst = eig[np.argmax(eig.real)]
        raise UnstableSystemError(name, f"closed loop A - BKM has eigenvalue {_fmt([worst])}")
    Qcl = Q - N @ KM - KM.T @ N.T + KM.T @ R @ KM
    Wc = _lyapunov(Acl, -V, schur)
    Wo = _lyapunov(Acl.T, -0.5 * (Qcl + Qcl.T))
    J = float((Wo @ V).trace())
    grad = 2.0 * (R @ KM - N.T - B.T @ Wo) @ Wc @ M.T
    return J, grad


@dataclass(frozen=True)
class LimitedStateProblem:
    """An output-feedback design problem: minimise J over the free entries of K in u = -K M x.

    Attributes
    ----------
    A, B, M, Q, R, V : ndarray
        As in :func:`limited_state_cost`.
    N : ndarray or None
        Cross weight (n x p) of 2 x^T N u.
    free : ndarray of bool, shape (p, m), or None
        Entries of K that are optimised; the others keep their starting values.
        None frees every entry.
    basis : ndarray, shape (n_par, p, m), or None
        Alternatively, an affine parametrisation K = K0 + sum_i theta_i basis[i]
        (for example equal-and-opposite gains); overrides ``free``.
    name : str
        Used in error messages.
    """

    A: np.ndarray
    B: np.ndarray
    M: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    V: np.ndarray
    N: np.ndarray | None = None
    free: np.ndarray | None = None
    basis: np.ndarray | None = None
    name: str = "limited-state problem"

    def arrays(self, K):
        """(A, B, M, K, Q, R, V, N) as checked float arrays."""
        return _as_problem_arrays(self.A, self.B, self.M, K, self.Q, self.R, self.V, self.N)

    def parameter_basis(self, shape):
        """Basis matrices E_i of shape ``shape`` = (p, m) spanning the free directions of K."""
        if self.basis is not None:
            basis = np.asarray(self.basis, float)
            if basis.shape[1:] != tuple(shape):
                raise ValueError(f"{self.name}: basis has shape {basis.shape}, gains {shape}")
            return basis
        free = np.ones(shape, bool) if self.free is None else np.asarray(self.free, bool).reshape(shape)
        idx = np.flatnonzero(free)
        basis = np.zeros((idx.size,) + tuple(shape))
        basis.reshape(idx.size, -1)[np.arange(idx.size), idx] = 1.0
        return basis

    def cost(self, K):
        """(J, dJ/dK) at gain K; raises UnstableSystemError outside the stable set."""
        return _cost_and_gradient(*self.arrays(K), self.name)


@dataclass(frozen=True)
class LimitedStateResult:
    """Outcome of :func:`optimise_limited_state`.

    Attributes
    ----------
    gains : ndarray, shape (p, m)
        The optimised K (u = -K M x).
    J : float
        Performance index at ``gains``.
    grad : ndarray, shape (p, m)
        dJ/dK at ``gains`` (entries off the parametrisation need not vanish).
    grad_norm : float
        Euclidean norm of the gradient along the free parameters, dJ/dtheta.
    relative_grad : float
        Largest |dJ/dtheta_i| * scale_i / J, the scale-free optimality measure tested
        against ``gtol``.
    iterations, evaluations : int
        Quasi-Newton iterations and cost evaluations.
    converged : bool
        True when ``relative_grad <= gtol``.
    eigenvalues : ndarray
        Closed-loop eigenvalues of A - B K M.
    message : str
        The optimiser's message.
    """

    gains: np.ndarray
    J: float
    grad: np.ndarray
    grad_norm: float
    relative_grad: float
    iterations: int
    evaluations: int
    converged: bool
    eigenvalues: np.ndarray
    message: str = field(default="")


def optimise_limited_state(problem: LimitedStateProblem, K0: npt.ArrayLike, scale: npt.ArrayLike | None = None, *,
                           gtol: float, maxiter: int = 1000, method: str = "BFGS",
                           restarts: int = 1) -> LimitedStateResult:
    """Minimise the limited-state performance index by quasi-Newton search (section 2.2.2).

    The free parameters theta (see :class:`LimitedStateProblem`) are scaled,
    theta = scale * t, and the index is divided by its value at the start of each
    (re)start, so that the convergence test is scale-free. Every trial gain is tested for closed-loop
    stability; an unstable trial returns J = +inf and the line search backtracks.

    Parameters
    ----------
    problem : LimitedStateProblem
    K0 : array_like, shape (p, m)
        Starting gain; must give a stable closed loop. Fixed entries keep these values.
    scale : array_like, shape (n_par,), optional
        Typical magnitude of each free parameter. Default: |theta0| of the start,
        with zeros replaced by the mean non-zero magnitude.
    gtol : float
        Convergence tolerance on max_i |scale_i dJ/dtheta_i| / J (config ``active.gtol``, ``slowactive.gtol``). When BFGS stalls above it
        (loss of precision in its line search, typical below 1e-7 on the quarter car), Newton
        steps on a finite-difference Hessian of the analytic gradient finish the search.
    maxiter : int, optional
        Iterations per (re)start.
    method : str, optional
        A scipy gradient method ("BFGS" or "L-BFGS-B").
    restarts : int, optional
        Fresh quasi-Newton starts from the current point when the tolerance is not yet met,
        before the Newton steps.

    Returns
    -------
    LimitedStateResult

    Raises
    ------
    UnstableSystemError
        If the starting gain does not stabilise the closed loop.
    """
    from scipy import optimize  # here: the rules that only evaluate laws (stationarity, responses) skip its import

    A, B, M, K0, Q, R, V, N = problem.arrays(K0)
    basis = problem.parameter_basis(K0.shape)
    flat = basis.reshape(len(basis), -1)
    theta0 = np.linalg.lstsq(flat.T, K0.ravel(), rcond=None)[0] if len(basis) else np.zeros(0)
    offset = K0 - np.tensordot(theta0, basis, axes=1)
    _cost_and_gradient(A, B, M, K0, Q, R, V, N, f"{problem.name} (starting gain)")  # stable start or raise
    if scale is None:
        scale = np.abs(theta0)
        nonzero = scale[scale > 0]
        scale = np.where(scale > 0, scale, nonzero.mean() if nonzero.size else 1.0)
    scale = np.asarray(scale, float).reshape(len(basis))

    def gains(t):  # np.tensordot(t * scale, basis, axes=1), its one dot call without its reshaping in Python
        return offset + np.dot((t * scale).reshape(1, -1), flat).reshape(K0.shape)

    def objective(t, J_ref):
        try:
            J, grad = _cost_and_gradient(A, B, M, gains(t), Q, R, V, N, problem.name)
        except UnstableSystemError:
            return np.inf, np.zeros_like(t)
        return J / J_ref, (flat @ grad.ravel()) * scale / J_ref

    options = {"gtol": gtol, "maxiter": maxiter}
    if method.upper() == "L-BFGS-B":
        options["ftol"] = 1e-15
    t, nit, nfev, message = theta0 / scale, 0, 0, "no free parameters"
    J, grad = _cost_and_gradient(A, B, M, gains(t), Q, R, V, N, problem.name)
    rel = _relative_gradient(flat, grad, scale, J)
    for _ in range(restarts + 1 if len(basis) else 0):
        # each (re)start renormalises J to 1 and rebuilds the quasi-Newton Hessian estimate
        res = optimize.minimize(objective, t, args=(J,), jac=True, method=method, options=options)
        nit, nfev, message = nit + int(res.nit), nfev + int(res.nfev), str(res.message)
        if np.all(np.isfinite(res.x)) and res.fun <= 1.0:
            t = res.x
        J, grad = _cost_and_gradient(A, B, M, gains(t), Q, R, V, N, problem.name)
        rel = _relative_gradient(flat, grad, scale, J)
        if rel <= gtol:
            break
    # Newton finishes a stalled search, unless the gains are running away (no finite minimiser)
    if len(basis) and rel > gtol and np.max(np.abs(t)) < 100.0 * max(np.max(np.abs(theta0 / scale)), 1.0):
        t, n_newton = _newton_polish(objective, t, gtol)
        nit, nfev = nit + n_newton, nfev + n_newton * (2 * len(t) + 1)
        J, grad = _cost_and_gradient(A, B, M, gains(t), Q, R, V, N, problem.name)
        rel = _relative_gradient(flat, grad, scale, J)
        message += f"; {n_newton} Newton steps"
    K = gains(t)
    return LimitedStateResult(
        gains=K, J=J, grad=grad, grad_norm=float(np.linalg.norm(flat @ grad.ravel())), relative_grad=rel,
        iterations=nit, evaluations=nfev, converged=bool(rel <= gtol),
        eigenvalues=np.linalg.eigvals(A - B @ K @ M), message=message)


def _newton_polish(objective, t, gtol, max_steps=20, h=1e-5):
    """Newton steps on a central-difference Hessian of the analytic gradient, with backtracking.

    Used when the quasi-Newton search stalls: its line search loses precision once the
    decrease of J falls to the rounding noise of J (about 1e-13 relative), while the
    analytic gradient is still accurate. Every trial stays in the stable set because an
    unstable trial has J = +inf and is rejected.
    """
    steps = 0
    for steps in range(1, max_steps + 1):
        J_ref, _ = objective(t, 1.0)
        f0, g = objective(t, J_ref)
        if np.max(np.abs(g)) <= gtol:
            return t, steps - 1
        H = np.empty((t.size, t.size))
        for i in range(t.size):
            e = np.zeros_like(t)
            e[i] = h
            H[i] = (objective(t + e, J_ref)[1] - objective(t - e, J_ref)[1]) / (2 * h)
        H = 0.5 * (H + H.T)
        w, U = np.linalg.eigh(H)
        step = -U @ ((U.T @ g) / np.maximum(np.abs(w), 1e-12))
        for _ in range(30):
            f1, g1 = objective(t + step, J_ref)
            # J carries rounding noise of ~1e-13 of itself: near the optimum accept a step that
            # does not raise J beyond that noise and reduces the gradient
            if f1 <= f0 or (f1 <= f0 + 1e-11 and np.max(np.abs(g1)) < np.max(np.abs(g))):
                break
            step = 0.5 * step
        else:
            return t, steps
        t = t + step
    return t, steps


def _relative_gradient(flat, grad, scale, J):
    g = (flat @ grad.ravel()) * scale
    return float(np.max(np.abs(g)) / J) if g.size else 0.0


# ---------------------------------------------------------------------------------------------
# The quarter car (section 2.3)
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class QuarterCarSystem:
    """State-space matrices of the active quarter car, eq 2.24-2.29.

    States x = (x0, x1, x2, x1', x2'): road, wheel, body displacements and the
    wheel and body velocities.

    Attributes
    ----------
    A : ndarray, shape (5, 5)
        Eq 2.27; A[0, 0] = -2 pi U alpha for Hac's road (zero for the integrated white noise).
    B : ndarray, shape (5, 1)
        Eq 2.28, the actuator force u.
    G : ndarray, shape (5, 1)
        Noise input: x0' = A[0, 0] x0 + xi.
    C : ndarray, shape (2, 5)
        Controlled variables z = (x1 - x0, x2 - x1) (eq 2.29).
    """

    A: np.ndarray
    B: np.ndarray
    G: np.ndarray
    C: np.ndarray


def quarter_car_system(vehicle: QuarterCar, alpha: float = 0.0, speed: float | None = None) -> QuarterCarSystem:
    """The matrices of eq 2.24-2.29 for a :class:`qsusp.vehicle.QuarterCar`.

    Parameters
    ----------
    vehicle : QuarterCar
        Uses mb, mw and Kt (tyre damping is not part of the chapter-2 model).
    alpha : float, optional
        Hac's road constant (cycles/m): D_r(nu) = B / (alpha^2 + nu^2) is produced by
        x0' = -2 pi U alpha x0 + xi. Zero gives D_r = B / nu^2.
    speed : float, optional
        U, m/s; required with a non-zero alpha (the road state's rate is 2 pi U alpha).

    Returns
    -------
    QuarterCarSystem
    """
    _require_hac_road("quarter_car_system", alpha, speed, needed=alpha != 0.0)
    mw, mb, kt = vehicle.wheel_mass, vehicle.body_mass, vehicle.tyre_stiffness
    a = kt / mw
    A = np.zeros((5, 5))
    A[0, 0] = -2.0 * np.pi * speed * alpha if alpha != 0.0 else 0.0
    A[1, 3] = A[2, 4] = 1.0
    A[3, 0], A[3, 1] = a, -a
    B = np.array([[0.0], [0.0], [0.0], [-1.0 / mw], [1.0 / mb]])
    G = np.array([[1.0], [0.0], [0.0], [0.0], [0.0]])
    C = np.array([[-1.0, 1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 1.0, 0.0, 0.0]])
    return QuarterCarSystem(A=A, B=B, G=G, C=C)


def _require_hac_road(where, alpha, speed, needed=True):
    """Hac's road needs both its constant and the speed: no default stands in for the configured road."""
    if needed and (alpha is None or speed is None):
        raise ValueError(f"{where}: Hac's road needs alpha (cycles/m) and the configured speed (m/s), "
                         f"got alpha={alpha!r}, speed={speed!r}")


def thompson_transform() -> np.ndarray:
    """Thompson's transformation x_s = S x (section 2.3.1).

    x_s = (x0, x1 - x0, x2 - x0, x1', x2').

    Returns
    -------
    ndarray, shape (5, 5)
    """
    S = np.eye(5)
    S[1, 0] = S[2, 0] = -1.0
    return S


def thompson_subsystem(system: QuarterCarSystem) -> tuple:
    """The lower-right 4-state partition of the transformed system (section 2.3.1, 2.4.1).

    In x_s coordinates the road state x_s0 = x0 (uncontrollable, neutrally stable)
    neither drives the other states nor appears in z, so the problem reduces to
    x_s' = As x_s + Bs u + Gs xi with x_s = (x1 - x0, x2 - x0, x1', x2').

    Parameters
    ----------
    system : QuarterCarSystem
        Must have the integrated-white-noise road (A[0, 0] = 0).

    Returns
    -------
    As : ndarray, shape (4, 4)
    Bs : ndarray, shape (4, 1)
    Gs : ndarray, shape (4, 1)
        Noise input, (-1, -1, 0, 0): x_s1' = x1' - xi and x_s2' = x2' - xi.
    Cs : ndarray, shape (2, 4)
        z = (x_s1, x_s2 - x_s1).
    """
    if system.A[0, 0] != 0.0:
        raise ValueError("thompson_subsystem: the road state must be an integrator (alpha = 0)")
    S = thompson_transform()
    Sinv = np.linalg.inv(S)
    As = (S @ system.A @ Sinv)
    if np.any(As[1:, 0] != 0.0):
        raise ValueError("thompson_subsystem: the road state couples into the other states")
    Cs = system.C @ Sinv
    return As[1:, 1:], (S @ system.B)[1:], (S @ system.G)[1:], Cs[:, 1:]


def road_noise_intensity(roughness: float, speed: float, pi: float = np.pi) -> float:
    """White-noise intensity V of the road velocity for D_r(nu) = B / nu^2, as the thesis uses it.

    V = 2 pi B U. With pi rounded to 3.14 this reproduces the printed J = 27588 of
    section 2.4.2 (B = 1e-6, U = 20). (For a one-sided spectrum in cycles/m the
    two-sided intensity of the velocity would be 2 pi^2 B U; the scale changes J
    only, never the optimal gains, since V has rank one.)

    Parameters
    ----------
    roughness : float
        B, m^2 (cycle/m).
    speed : float
        U, m/s.
    pi : float, optional
        The value of pi to use (3.14 reproduces the thesis's printed J).

    Returns
    -------
    float
    """
    return 2.0 * pi * roughness * speed


#: Measurement forms of section 2.4.2. Each maps a name to (coordinates, M) where
#: ``coordinates`` is "thompson" (the 4 states x_s1..x_s4 of :func:`thompson_subsystem`)
#: or "original" (the 5 states x0..x2', needing Hac's road, alpha > 0).
MEASUREMENT_FORMS = {
    # eq 2.30: x1 - x2, x1', x2' (the zero first row and column of the printed M dropped)
    "relative_displacement": ("thompson", np.array([[1.0, -1.0, 0.0, 0.0],
                                                    [0.0, 0.0, 1.0, 0.0],
                                                    [0.0, 0.0, 0.0, 1.0]])),
    # x1 - x2 and x1' - x2' only
    "relative": ("thompson", np.array([[1.0, -1.0, 0.0, 0.0],
                                       [0.0, 0.0, 1.0, -1.0]])),
    # x1, x2, x1', x2' separately (Hac's road)
    "separate": ("original", np.array([[0.0, 1.0, 0.0, 0.0, 0.0],
                                       [0.0, 0.0, 1.0, 0.0, 0.0],
                                       [0.0, 0.0, 0.0, 1.0, 0.0],
                                       [0.0, 0.0, 0.0, 0.0, 1.0]])),
}


def printed_gains(coefficients: npt.ArrayLike, coordinates: str) -> np.ndarray:
    """Convert a law u = c . x (row of -K M) to the printed four gains of :func:`qsusp.models.two_mass`.

    Parameters
    ----------
    coefficients : array_like, shape (4,) or (5,)
        Coefficients of u on the states of ``coordinates``.
    coordinates : {"thompson", "original"}
        "thompson": c acts on (x1 - x0, x2 - x0, x1', x2') and the gains are returned as
        they are (road-relative form, exact for any c). "original": c acts on
        (x0, x1, x2, x1', x2') and must have c0 = 0 (no road measurement).

    Returns
    -------
    ndarray, shape (4,)
        (k1, k2, k3, k4) of u = k1 s1 + k2 s2 + k3 x1' + k4 x2'.
    """
    c = np.asarray(coefficients, float).ravel()
    if coordinates == "thompson":
        return c[:4].copy()
    if coordinates == "original":
        if abs(c[0]) > 1e-9 * max(np.abs(c).max(), 1.0):
            raise ValueError("printed_gains: the law measures the road displacement x0")
        return c[1:5].copy()
    raise ValueError(f"printed_gains: unknown coordinates {coordinates!r}")


@dataclass(frozen=True)
class QuarterCarLaw:
    """An optimal quarter-car law in the printed convention.

    Attributes
    ----------
    gains : ndarray, shape (4,)
        (k1, k2, k3, k4) of u = k1 s1 + k2 s2 + k3 x1' + k4 x2' (``two_mass`` gains).
    road_relative : bool
        Whether (s1, s2) = (x1 - x0, x2 - x0) (True, full state) or (x1, x2).
    J : float
        Performance index (eq 2.8) under the noise intensity used.
    eigenvalues : ndarray
        Closed-loop eigenvalues of the optimisation model.
    K : ndarray
        The optimiser's gain (u = -K g), as printed in section 2.4.2 for limited state.
    result : LimitedStateResult or None
        Optimiser details for limited-state laws.
    """

    gains: np.ndarray
    road_relative: bool
    J: float
    eigenvalues: np.ndarray
    K: np.ndarray
    result: LimitedStateResult | None = None


def quarter_car_full_state(vehicle: QuarterCar, q1: float, q2: float, noise_intensity: float,
                           name: str | None = None) -> QuarterCarLaw:
    """Full-state optimal law of section 2.3.1 on Thompson's transformed 4-state system.

    Parameters
    ----------
    vehicle : QuarterCar
    q1, q2 : float
        Weights of the tyre deflection (x1 - x0) and working space (x2 - x1); R = 1.
    noise_intensity : float
        V of the road velocity white noise, for J (see :func:`road_noise_intensity`); the gains do not depend
        on it (config ``active.noise_intensity``).
    name : str, optional

    Returns
    -------
    QuarterCarLaw
        ``gains`` for ``two_mass(..., road_relative=True)``; q1 = 40.5e8, q2 = 3.35e8 give
        (30118, -18303, 1204, -3170) (section 2.4.1).
    """
    As, Bs, Gs, Cs = thompson_subsystem(quarter_car_system(vehicle))
    name = name or f"{vehicle.name} full-state law q1={q1:.4g}, q2={q2:.4g}"
    law = full_state_law(As, Bs, Cs.T @ np.diag([q1, q2]) @ Cs, 1.0, V=noise_intensity * Gs @ Gs.T, name=name)
    return QuarterCarLaw(gains=printed_gains(-law.F[0], "thompson"), road_relative=True, J=law.J,
                         eigenvalues=law.eigenvalues, K=law.F)


def quarter_car_limited_state_problem(vehicle: QuarterCar, q1: float, q2: float, form: str, noise_intensity: float,
                                      alpha: float | None = None, speed: float | None = None,
                                      name: str | None = None) -> tuple:
    """The limited-state problem of section 2.3.2 for one of the measurement forms of 2.4.2.

    Parameters
    ----------
    vehicle : QuarterCar
    q1, q2 : float
        Weights of (x1 - x0) and (x2 - x1); R = 1.
    form : str
        A key of :data:`MEASUREMENT_FORMS`.
    noise_intensity : float
        V of the white noise xi (scales J only).
    alpha, speed : float, optional
        Hac's road constant (cycles/m) and U (m/s), required by (and used by) the "separate" form only.
    name : str, optional

    Returns
    -------
    problem : LimitedStateProblem
    coordinates : str
        "thompson" or "original" (see :func:`printed_gains`).
    """
    coordinates, M = MEASUREMENT_FORMS[form]
    system = _form_system(vehicle, coordinates, alpha, speed)
    if coordinates == "thompson":
        A, B, G, C = thompson_subsystem(system)
    else:
        A, B, G, C = system.A, system.B, system.G, system.C
    name = name or f"{vehicle.name} limited-state law ({form}) q1={q1:.4g}, q2={q2:.4g}"
    problem = LimitedStateProblem(A=A, B=B, M=M, Q=C.T @ np.diag([q1, q2]) @ C, R=np.eye(1),
                                  V=noise_intensity * G @ G.T, name=name)
    return problem, coordinates


def quarter_car_limited_state(vehicle: QuarterCar, q1: float, q2: float, form: str, K0: npt.ArrayLike,
                              noise_intensity: float, alpha: float | None = None, speed: float | None = None, *,
                              gtol: float, name: str | None = None) -> QuarterCarLaw:
    """Optimal limited-state law for a measurement form of section 2.4.2.

    Parameters
    ----------
    vehicle : QuarterCar
    q1, q2 : float
    form : str
        A key of :data:`MEASUREMENT_FORMS`.
    K0 : array_like, shape (m,), or None
        Starting gain in the optimiser's convention u = -K g (g = M x), e.g.
        (-30000, -1000, 3000) for "relative_displacement". None starts from the
        full-state law of the same weights (:func:`limited_state_start`).
    noise_intensity : float
        As in :func:`quarter_car_limited_state_problem`.
    alpha, speed : float, optional
        As in :func:`quarter_car_limited_state_problem`.
    gtol : float
        Convergence tolerance, see :func:`optimise_limited_state`.
    name : str, optional

    Returns
    -------
    QuarterCarLaw
        ``gains`` for ``two_mass(..., road_relative=False)``.
    """
    problem, coordinates = quarter_car_limited_state_problem(vehicle, q1, q2, form, noise_intensity, alpha,
                                                             speed, name)
    if K0 is None:
        K0 = limited_state_start(quarter_car_full_state(vehicle, q1, q2, noise_intensity), form)
    result = optimise_limited_state(problem, np.reshape(K0, (1, -1)), gtol=gtol)
    if not result.converged:
        growth = np.abs(result.gains).max() / max(np.abs(np.asarray(K0, float)).max(), 1e-300)
        why = (f"no finite minimiser: the gains grew {growth:.3g}-fold while J kept falling (section 2.2.2)"
               if growth > 100 else "gradient search did not converge")
        raise InfeasibleDesignError(problem.name, f"{why} ({result.message}, relative gradient "
                                    f"{result.relative_grad:.3g})")
    coefficients = -(result.gains @ problem.M)[0]
    gains = printed_gains(coefficients, coordinates)
    if coordinates == "thompson" and abs(gains[0] + gains[1]) > 1e-9 * np.abs(gains).max():
        raise ValueError(f"{problem.name}: law measures the road (x_s1, x_s2 gains not opposite)")
    return QuarterCarLaw(gains=gains, road_relative=False, J=result.J, eigenvalues=result.eigenvalues,
                         K=result.gains[0], result=result)


def limited_state_start(full_law: QuarterCarLaw, form: str) -> np.ndarray:
    """A starting gain for a limited-state search, read off the full-state law of the same weights.

    The full-state coefficients of (x1 - x0, x2 - x0, x1', x2') are projected onto the
    measurements of ``form``: for "separate" the road terms are dropped; for the relative
    forms the displacement (and velocity) coefficients are replaced by their
    equal-and-opposite average.

    Parameters
    ----------
    full_law : QuarterCarLaw
        From :func:`quarter_car_full_state`.
    form : str
        A key of :data:`MEASUREMENT_FORMS`.

    Returns
    -------
    ndarray, shape (m,)
        K0 in the optimiser's convention u = -K g.
    """
    c = np.asarray(full_law.gains, float)
    if form == "separate":
        return -c
    d = 0.5 * (c[0] - c[1])
    if form == "relative_displacement":
        return -np.array([d, c[2], c[3]])
    if form == "relative":
        return -np.array([d, 0.5 * (c[2] - c[3])])
    raise KeyError(f"limited_state_start: unknown measurement form {form!r}")


def _form_system(vehicle, coordinates, alpha, speed):
    """The chapter-2 system a measurement form is posed on: Hac's road in original coordinates, else alpha = 0."""
    if coordinates == "original":
        _require_hac_road("limited-state law (separate form)", alpha, speed)
        return quarter_car_system(vehicle, alpha=alpha, speed=speed)
    return quarter_car_system(vehicle)


def law_model(vehicle: QuarterCar, law: QuarterCarLaw, name: str = "active quarter car") -> LinearModel:
    """The two-mass quarter car closed by a :class:`QuarterCarLaw`, for :func:`qsusp.linear.evaluate`.

    Parameters
    ----------
    vehicle : QuarterCar
    law : QuarterCarLaw
    name : str, optional

    Returns
    -------
    LinearModel
        ``two_mass(vehicle, gains=law.gains, road_relative=law.road_relative)``.
    """
    return two_mass(vehicle, gains=law.gains, road_relative=law.road_relative, name=name)


def stationary_weights(vehicle: QuarterCar, gains: npt.ArrayLike, form: str, alpha: float | None = None,
                       speed: float | None = None) -> tuple:
    """The weights (q1, q2) for which a printed limited-state law comes closest to being optimal.

    With R = 1 fixed, J and dJ/dK are linear in (q1, q2) at a given gain, so the weights
    that make the gradient smallest solve a linear least-squares problem. A law that is
    the optimum of the index for some weights has a zero residual; the residual of a law
    found by a search stopped early measures how far from stationary it is.

    Parameters
    ----------
    vehicle : QuarterCar
    gains : array_like, shape (4,)
        Printed gains (k1..k4) of u = k1 x1 + k2 x2 + k3 x1' + k4 x2'.
    form : str
        A key of :data:`MEASUREMENT_FORMS`; the gains must be expressible in it.
    alpha, speed : float, optional
        Hac's road constant and U, required by the "separate" form.

    Returns
    -------
    q : ndarray, shape (2,)
        Least-squares (q1, q2).
    relative_grad : ndarray, shape (m,)
        k_i dJ/dk_i / J at those weights (zero for an exact optimum).
    J : float
        The index at those weights (unit noise intensity).
    """
    problem, coordinates = quarter_car_limited_state_problem(vehicle, 1.0, 1.0, form, 1.0, alpha, speed)
    g = np.asarray(gains, float)
    c = np.concatenate([[0.0], g]) if coordinates == "original" else g
    K = np.linalg.lstsq(problem.M.T, -c, rcond=None)[0][None, :]
    if not np.allclose(-(K @ problem.M)[0], c, rtol=1e-9, atol=1e-9 * np.abs(c).max()):
        raise ValueError(f"stationary_weights: gains {g} are not of the {form!r} form")
    system = _form_system(vehicle, coordinates, alpha, speed)
    C = system.C if coordinates == "original" else thompson_subsystem(system)[3]
    parts = []
    for q, r in (((1.0, 0.0), 0.0), ((0.0, 1.0), 0.0), ((0.0, 0.0), 1.0)):
        part = LimitedStateProblem(problem.A, problem.B, problem.M, C.T @ np.diag(q) @ C, r * np.eye(1), problem.V)
        parts.append(part.cost(K))
    Js = np.array([J for J, _ in parts])
    G = np.array([grad[0] * np.abs(K[0]) for _, grad in parts]).T
    q = np.linalg.lstsq(G[:, :2], -G[:, 2], rcond=None)[0]
    J = float(Js[:2] @ q + Js[2])
    return q, (G[:, :2] @ q + G[:, 2]) / J, J


def quarter_car_law(vehicle: QuarterCar, q1: float, q2: float, kind: str, form: str, K0: npt.ArrayLike | None = None,
                    alpha: float | None = None, speed: float | None = None, name: str | None = None, *,
                    noise_intensity: float, gtol: float) -> QuarterCarLaw:
    """The optimal full- or limited-state quarter-car law of weights (q1, q2), one entry point for both.

    Parameters
    ----------
    vehicle : QuarterCar
    q1, q2 : float
    kind : {"full", "limited"}
        :func:`quarter_car_full_state` or :func:`quarter_car_limited_state`.
    form : str, optional
        Measurement form of a limited-state law.
    K0 : array_like, optional
        Starting gain of a limited-state search (None: from the full-state law).
    alpha, speed : float, optional
        Hac's road constant and U of the "separate" form (required by it; the full-state law
        and the Thompson-coordinate forms do not depend on them).
    name : str, optional
    noise_intensity : float
        V of the road noise; scales J only (config ``active.noise_intensity``).
    gtol : float
        Convergence tolerance of a limited-state search (config ``active.gtol``).

    Returns
    -------
    QuarterCarLaw
    """
    if kind == "full":
        return quarter_car_full_state(vehicle, q1, q2, noise_intensity, name=name)
    if kind == "limited":
        return quarter_car_limited_state(vehicle, q1, q2, form, K0, noise_intensity, alpha=alpha, speed=speed,
                                         gtol=gtol, name=name)
    raise ValueError(f"quarter_car_law: kind must be 'full' or 'limited', got {kind!r}")


def active_sweep(vehicle: QuarterCar, road: Road, band: Band, q1_values: npt.ArrayLike, q2_values: npt.ArrayLike,
                 kind: str, form: str, alpha: float | None = None, *, noise_intensity: float, gtol: float) -> dict:
    """Optimal active laws over a grid of weights and their performance (Figs 5.1, 5.2).

    Limited-state searches along each row of constant q1 warm-start from the previous
    converged law of the row (the first from the full-state law of the same weights).
    Weights where the limited-state search has no finite minimiser are marked, not fatal.

    Parameters
    ----------
    vehicle : QuarterCar
    road : Road
        Evaluation road; its speed is also the optimisation's ("separate" form).
    band : Band
    q1_values, q2_values : array_like
        Grid of the weights; q2 is swept fastest, in the order given.
    kind : {"full", "limited"}
    form : str, optional
        Measurement form of limited-state laws.
    alpha : float, optional
        Hac's road constant of the "separate" form (required by it).
    noise_intensity, gtol : float
        As for :func:`quarter_car_law` (the ``J`` returned is at this noise intensity).

    Returns
    -------
    dict of ndarray
        ``q1``, ``q2`` (n1, n2); ``gains`` (n1, n2, 4) printed gains; ``J``; ``ok`` (bool:
        a converged, stable law exists); ``rcp``, ``dtl``, ``sws`` (NaN where not ok);
        ``road_relative`` (bool scalar).
    """
    q1_values, q2_values = np.asarray(q1_values, dtype=float), np.asarray(q2_values, dtype=float)
    shape = (q1_values.size, q2_values.size)
    gains = np.full(shape + (4,), np.nan)
    J = np.full(shape, np.nan)
    for i, q1 in enumerate(q1_values):
        K = None
        for j, q2 in enumerate(q2_values):
            try:
                law = quarter_car_law(vehicle, q1, q2, kind, form, K, alpha=alpha, speed=road.speed,
                                      noise_intensity=noise_intensity, gtol=gtol)
                K = law.K if kind == "limited" else None
            except QsuspError:
                K = None
                continue
            gains[i, j], J[i, j] = law.gains, law.J
    ok = np.all(np.isfinite(gains), axis=-1)
    road_relative = kind == "full"
    m = evaluate(two_mass(vehicle, gains=np.where(ok[..., None], gains, 0.0), road_relative=road_relative,
                           name=f"{kind}-state sweep"), road, band, require_stable=False)
    ok &= np.isfinite(m.sws)
    q1, q2 = np.meshgrid(q1_values, q2_values, indexing="ij")
    nan = lambda x: np.where(ok, x, np.nan)
    return {"q1": q1, "q2": q2, "gains": gains, "J": J, "ok": ok, "rcp": nan(m.rcp), "dtl": nan(m.dtl),
            "sws": nan(m.sws), "road_relative": road_relative}
