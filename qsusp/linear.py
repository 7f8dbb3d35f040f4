"""One vectorised frequency-response and r.m.s. evaluator for every linear model.

Every linear quarter-car variant (passive two- and three-mass, active, slow-active,
adjustable) is a :class:`LinearModel`: a batch of state spaces driven by the road
displacement x0 and its derivative,

    x' = A x + B [x0, x0'],     y = C x + D [x0, x0'],

whose outputs are, in this order, the body acceleration (m/s^2), the dynamic tyre
load (N) and the suspension working space x1 - x2 (m). Leading array dimensions are
design batches; :func:`frequency_response` evaluates them all in one call.
"""

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, is_dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .errors import UnstableSystemError
from .memo import RecentResults
from .weighting import comfort_weighting

if TYPE_CHECKING:
    import control

    from .road import Road

__all__ = [
    "OUTPUTS",
    "Band",
    "line_count",
    "LinearModel",
    "RoadFeedForward",
    "reshape_batch",
    "Metrics",
    "frequency_response",
    "output_psd",
    "evaluate",
    "output_weights",
    "metrics_from_psd",
    "is_stable",
    "check_stable",
    "stack_models",
]

OUTPUTS = ("body_acceleration", "tyre_load", "sws")


def line_count(f_min: float, f_max: float, df: float) -> int:
    """Number of lines f_min, f_min + df, ..., f_max of a band (computed without building them).

    Parameters
    ----------
    f_min, f_max : float
        First and last line, Hz.
    df : float
        Line spacing, Hz.

    Returns
    -------
    int
    """
    return int(round((f_max - f_min) / df)) + 1


@dataclass(frozen=True)
class Band:
    """Analysis band: lines f_min, f_min + df, ..., f_max (Hz).

    The thesis integrates its spectra by the trapezoidal rule over 0.25..15 Hz in
    0.25 Hz steps, the same 60 lines as its road profiles.

    Parameters
    ----------
    f_min, f_max : float
        First and last line, Hz (0 < f_min < f_max).
    df : float
        Line spacing, Hz.
    """

    f_min: float
    f_max: float
    df: float

    def __post_init__(self):
        if not (self.f_min > 0 and self.df > 0 and self.f_max > self.f_min):
            raise ValueError(f"Band: need 0 < f_min < f_max and df > 0, got {self}")

    @property
    def frequencies(self) -> NDArray[np.float64]:
        """The band's lines, Hz."""
        return self.f_min + self.df * np.arange(line_count(self.f_min, self.f_max, self.df))


@dataclass(frozen=True)
class RoadFeedForward:
    """A force computed from the road (ahead of the wheel), added to a LinearModel's inputs.

    In the frequency domain the force is u(jw) = T(jw) x0(jw), x0 the road displacement at the
    wheel; T may hold a preview's advance exp(+j w tau) (a road seen tau seconds before the wheel
    meets it), which no finite state space can, so the evaluator adds it to the state equations
    line by line: x' = A x + B [x0, x0'] + b_u u, y = C x + D [x0, x0'] + d_u u.

    Attributes
    ----------
    input : ndarray, shape (..., n)
        b_u, where u enters the state equations.
    output : ndarray, shape (..., 3)
        d_u, its direct part of the outputs.
    transfer : callable
        f (nf,) Hz -> T, complex, shape (..., nf) (the design batch's leading dimensions).
    """

    input: np.ndarray
    output: np.ndarray
    transfer: object


@dataclass(frozen=True)
class LinearModel:
    """A batch of linear systems with road displacement and velocity as inputs.

    Parameters
    ----------
    A : ndarray, shape (..., n, n)
    B : ndarray, shape (..., n, 2)
        Input matrix for [x0, x0'].
    C : ndarray, shape (..., 3, n)
        Output matrix for (body acceleration, tyre load, SWS).
    D : ndarray, shape (..., 3, 2)
    name : str
        Used in error messages.
    states : tuple of str, optional
        State names, for display.
    feedforward : RoadFeedForward, optional
        A force from the road ahead (road preview), evaluated in the frequency domain.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    name: str = "linear model"
    states: tuple = field(default=())
    feedforward: RoadFeedForward = None

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """Broadcast shape of the design batch."""
        return np.broadcast_shapes(self.A.shape[:-2], self.B.shape[:-2], self.C.shape[:-2], self.D.shape[:-2])

    @property
    def n_states(self) -> int:
        return self.A.shape[-1]

    def eigenvalues(self) -> NDArray[np.complex128]:
        """Eigenvalues of A, shape (..., n)."""
        return np.linalg.eigvals(self.A)

    def design(self, index: "int | tuple[int, ...]") -> "LinearModel":
        """The single system at batch ``index`` as a (non-batched) LinearModel."""
        shape = self.batch_shape
        pick = lambda m: np.broadcast_to(m, shape + m.shape[-2:])[index]
        return LinearModel(pick(self.A), pick(self.B), pick(self.C), pick(self.D), f"{self.name}[{index}]", self.states)

    def to_statespace(self) -> "control.StateSpace":
        """The (single) system as a python-control StateSpace with inputs [x0, x0']."""
        import control

        if self.batch_shape:
            raise ValueError(f"{self.name}: to_statespace needs a single design, batch is {self.batch_shape}")
        return control.ss(self.A, self.B, self.C, self.D, inputs=["x0", "x0_dot"], outputs=list(OUTPUTS))


@dataclass(frozen=True)
class Metrics:
    """R.m.s. performance of a batch of designs.

    Attributes
    ----------
    rcp : ndarray
        Ride comfort parameter, sqrt of the integral of W2 times the body-acceleration PSD, m/s^2.
    dtl : ndarray
        R.m.s. dynamic tyre load, N.
    sws : ndarray
        R.m.s. suspension working space, m.
    aw : ndarray or None
        Body acceleration weighted by a second weighting (ISO 2631-1 Wk for a_w), m/s^2,
        when :func:`evaluate` was given one.
    sws_rate : ndarray or None
        R.m.s. rate of the working space d(x1 - x2)/dt, m/s, when :func:`evaluate` was asked
        for it (``sws_rate=True``; Rice's level-crossing rate needs it).
    """

    rcp: np.ndarray
    dtl: np.ndarray
    sws: np.ndarray
    aw: np.ndarray = None
    sws_rate: np.ndarray = None

    @property
    def sws_cm(self) -> NDArray[np.float64]:
        return 100.0 * self.sws


#: Largest condition number of a design's eigenvector matrix the modal response is used for (beyond it, a
#: nearly defective A, the design's response is solved directly).
MODAL_CONDITION_LIMIT = 1e8


def frequency_response(model: LinearModel, f: ArrayLike, method: str = "solve") -> NDArray[np.complex128]:
    """Complex response of the three outputs to unit road displacement.

    Parameters
    ----------
    model : LinearModel
    f : array_like, shape (nf,)
        Frequencies, Hz.
    method : {"solve", "modal"}, optional
        "solve": (j w I - A) x = B u at every line (the reference). "modal": A = V diag(lambda) V^-1
        once per design, then H = C V diag(1 / (j w - lambda)) V^-1 B + D at every line, a few times
        faster for large batches on many lines and equal to about 1e-10 (designs whose eigenvector
        matrix is ill-conditioned, above :data:`MODAL_CONDITION_LIMIT`, are solved directly).

    Returns
    -------
    ndarray, shape (..., nf, 3)
        H[..., k, i] is output i per metre of road displacement at f[k].
    """
    if method == "modal":
        return _modal_response(model, f)
    if method != "solve":
        raise ValueError(f"frequency_response: method must be 'solve' or 'modal', got {method!r}")
    f = np.asarray(f, dtype=float)
    jw = 2j * np.pi * f
    n = model.n_states
    shape = model.batch_shape
    A = np.broadcast_to(model.A, shape + (n, n))[..., None, :, :]
    rhs = _road_input(np.broadcast_to(model.B, shape + (n, 2)), jw.imag)  # (..., nf, n): B [1, j w] per unit x0
    resolvent = jw[:, None, None] * np.eye(n) - A
    direct = _road_input(np.asarray(model.D), jw.imag)  # (..., nf, 3)
    if model.feedforward is not None:  # the road-ahead force: u = T(jw) per unit road displacement
        ff = model.feedforward
        u = np.asarray(ff.transfer(f))[..., None]
        rhs = rhs + np.asarray(ff.input)[..., None, :] * u
        direct = direct + np.asarray(ff.output)[..., None, :] * u
    x = np.linalg.solve(resolvent, rhs[..., None])[..., 0]
    return np.einsum("...ij,...kj->...ki", model.C, x) + direct


def _road_input(matrix, w):
    """matrix [1, j w] at every line: (..., r, 2) real -> (..., nf, r) complex, M[..., 0] + j w M[..., 1].

    Equal to the bit to the complex contraction of the matrix with the lines' [1, j w], several times cheaper for
    the evaluator's small batches: the contraction's products with 1 and with j w are exact, and its sums add a
    zero to each part (the + 0.0, which turns a -0 into +0 as they do).
    """
    out = np.empty(matrix.shape[:-2] + (w.size, matrix.shape[-2]), dtype=complex)
    out.real = matrix[..., None, :, 0] + 0.0
    out.imag = matrix[..., None, :, 1] * w[:, None] + 0.0
    return out


def _modal_response(model, f):
    """:func:`frequency_response` by the eigendecomposition of each design's A (see its ``method``)."""
    f = np.asarray(f, dtype=float)
    jw = 2j * np.pi * f
    shape, n = model.batch_shape, model.n_states
    A = np.broadcast_to(model.A, shape + (n, n))
    lam, V = np.linalg.eig(A)
    ill = np.linalg.cond(V) > MODAL_CONDITION_LIMIT
    V = np.where(ill[..., None, None], np.eye(n), V)  # replaced below; keeps the inverse finite
    road = np.stack([np.ones_like(jw), jw], axis=0)  # (2, nf)
    forcing, direct_part = model.B @ road, model.D @ road  # (..., n, nf), (..., 3, nf)
    ff = model.feedforward
    if ff is not None:  # the road-ahead force u = T(jw) x0 enters as a further input, line by line
        u = np.asarray(ff.transfer(f))[..., None, :]
        forcing = forcing + np.asarray(ff.input)[..., :, None] * u
        direct_part = direct_part + np.asarray(ff.output)[..., :, None] * u
    modal_input = np.linalg.inv(V) @ forcing  # (..., n, nf)
    x = modal_input / (jw - lam[..., :, None])
    h = np.swapaxes((model.C @ V) @ x + direct_part, -1, -2)
    if np.any(ill):
        index = np.nonzero(ill)
        pick = lambda m: np.broadcast_to(m, shape + np.shape(m)[-2:])[index]
        feedforward = None if ff is None else RoadFeedForward(
            np.broadcast_to(ff.input, shape + np.shape(ff.input)[-1:])[index],
            np.broadcast_to(ff.output, shape + np.shape(ff.output)[-1:])[index],
            lambda g: np.broadcast_to(ff.transfer(g), shape + (np.size(g),))[index])
        direct = LinearModel(A[index], pick(model.B), pick(model.C), pick(model.D), name=model.name,
                             feedforward=feedforward)
        h[index] = frequency_response(direct, f)
    return h


def output_psd(model: LinearModel, road: "Road", f: ArrayLike) -> NDArray[np.float64]:
    """One-sided PSDs of the outputs, with the comfort weighting applied to the acceleration.

    Parameters
    ----------
    model : LinearModel
    road : Road
        Provides ``psd(f)``; a batch of roads (``psd(f)`` of shape road_batch + (nf,))
        broadcasts against the design batch.
    f : array_like
        Frequencies, Hz.

    Returns
    -------
    ndarray, shape (..., nf, 3)
        Weighted body acceleration ((m/s^2)^2/Hz), tyre load (N^2/Hz) and SWS (m^2/Hz).
    """
    f = np.asarray(f, dtype=float)
    h2 = np.abs(frequency_response(model, f)) ** 2
    road_psd = np.asarray(road.psd(f), dtype=float)
    batch = road_psd.shape[:-1]
    h2 = h2.reshape(h2.shape[:-2] + (1,) * len(batch) + h2.shape[-2:]) if batch else h2
    return h2 * (road_psd[..., None] * output_weights(f))


def output_weights(f: ArrayLike) -> NDArray[np.float64]:
    """Weights applied to the output PSDs: W2 on the body acceleration, 1 on tyre load and SWS.

    Parameters
    ----------
    f : array_like, shape (nf,)
        Hz.

    Returns
    -------
    ndarray, shape (nf, 3)
    """
    f = np.asarray(f, dtype=float)
    return np.stack([comfort_weighting(f), np.ones_like(f), np.ones_like(f)], axis=-1)


def metrics_from_psd(psd: ArrayLike, f: ArrayLike) -> Metrics:
    """R.m.s. metrics from (weighted) output PSDs by the trapezoidal rule over ``f``.

    The one integration convention shared by the frequency-domain analysis
    (:func:`evaluate`) and the spectral analysis of simulations (``qsusp.semiactive``).

    Parameters
    ----------
    psd : ndarray, shape (..., nf, 3)
        One-sided PSDs of (weighted body acceleration, tyre load, SWS) at ``f``, as
        returned by :func:`output_psd`.
    f : array_like, shape (nf,)
        Hz.

    Returns
    -------
    Metrics
    """
    rms = np.sqrt(np.trapezoid(psd, np.asarray(f, dtype=float), axis=-2))
    return Metrics(rcp=rms[..., 0], dtl=rms[..., 1], sws=rms[..., 2])


#: Least damping ratio -Re(lambda) / |lambda| of a stable system: an undamped (marginal) system's eigenvalues come
#: out of the eigensolver with real parts of either sign at rounding noise (6e-30 at |lambda| = 60 rad/s), so only a
#: real part above this share of the eigenvalue's magnitude counts as unstable.
STABILITY_TOLERANCE = 1.0e-9


def is_stable(model: LinearModel) -> NDArray[np.bool_]:
    """True where every eigenvalue of A has a real part below :data:`STABILITY_TOLERANCE` x its magnitude.

    Parameters
    ----------
    model : LinearModel
        A design or a batch.

    Returns
    -------
    ndarray of bool
        Shape ``model.batch_shape``.
    """
    eig = np.linalg.eigvals(model.A)
    return np.all(eig.real < STABILITY_TOLERANCE * np.abs(eig), axis=-1)


def check_stable(model: LinearModel) -> None:
    """Raise :class:`UnstableSystemError` naming the first unstable design of a batch.

    Parameters
    ----------
    model : LinearModel
        A design or a batch.

    Raises
    ------
    UnstableSystemError
        With the design's index and its least stable eigenvalue.
    """
    stable = is_stable(model)
    if not np.all(stable):
        bad = tuple(int(i) for i in np.argwhere(~np.asarray(stable))[0])
        eig = np.linalg.eigvals(model.design(bad).A if bad else model.A)
        worst = eig[np.argmax(eig.real)]
        raise UnstableSystemError(
            f"{model.name}{list(bad) if bad else ''}",
            f"eigenvalue {worst.real:.4g}{worst.imag:+.4g}j has non-negative real part",
        )


def evaluate(model: LinearModel, road: "Road", band: "Band | ArrayLike", require_stable: bool = True,
             aw_weighting: Callable[[NDArray[np.float64]], ArrayLike] | None = None, sws_rate: bool = False,
             method: str = "solve") -> Metrics:
    """R.m.s. RCP, DTL and SWS by trapezoidal integration of the output PSDs over a band.

    Parameters
    ----------
    model : LinearModel
    road : Road
        One road, or a batch of roads (array fields): the result then has shape
        design batch + road batch, the frequency response being computed once per design.
    band : Band or array_like
        A Band, or explicit frequencies (Hz) to integrate over.
    require_stable : bool, optional
        If True (default) an unstable design raises UnstableSystemError; otherwise
        its metrics are NaN.
    aw_weighting : callable, optional
        f -> amplitude factor of a second acceleration weighting (``qsusp.weighting.wk``
        for the ISO 2631-1 a_w); its weighted r.m.s. is returned as ``Metrics.aw``.
    sws_rate : bool, optional
        True: also the r.m.s. of d(x1 - x2)/dt (the SWS response times 2 pi f), as
        ``Metrics.sws_rate``.
    method : {"solve", "modal"}, optional
        How the frequency response is computed (:func:`frequency_response`).

    Returns
    -------
    Metrics
    """
    f = band.frequencies if isinstance(band, Band) else np.asarray(band, dtype=float)
    if require_stable:
        check_stable(model)
    h2 = np.abs(frequency_response(model, f, method)) ** 2
    weights = _band_weights(f)
    if aw_weighting is not None:  # a fourth output: the acceleration under the second weighting
        h2 = np.concatenate([h2, h2[..., :1]], axis=-1)
        weights = np.concatenate([weights, (aw_weighting(f) ** 2)[:, None]], axis=-1)
    if sws_rate:  # a further output: the SWS differentiated, |j 2 pi f|^2 on its PSD
        h2 = np.concatenate([h2, h2[..., 2:3]], axis=-1)
        weights = np.concatenate([weights, ((2.0 * np.pi * f) ** 2)[:, None]], axis=-1)
    road_psd = _road_psd(road, f)
    if road_psd.ndim == 1:
        mean_square = np.trapezoid(h2 * (road_psd[:, None] * weights), f, axis=-2)
    else:  # a road batch: the same trapezoidal sums, contracted without forming every PSD
        batch = road_psd.shape[:-1]
        spectra = road_psd.reshape(-1, f.size) * _trapezoid_weights(f)
        mean_square = np.einsum("...fc,rf->...rc", h2 * weights, spectra)
        mean_square = mean_square.reshape(mean_square.shape[:-2] + batch + mean_square.shape[-1:])
    values = list(np.moveaxis(np.sqrt(mean_square), -1, 0))
    if not require_stable:
        stable = is_stable(model)
        stable = stable.reshape(stable.shape + (1,) * (values[0].ndim - stable.ndim))
        values = [np.where(stable, m, np.nan) for m in values]
    aw = values[3] if aw_weighting is not None else None
    return Metrics(*values[:3], aw=aw, sws_rate=values[-1] if sws_rate else None)


#: Output weights and road spectra of the last few frequency grids :func:`evaluate` saw (the searches evaluate
#: thousands of batches on the same band; a few grids cover every caller), read-only
_GRID_CACHE_SIZE = 8
_grid_cache = RecentResults(_GRID_CACHE_SIZE)


def _cached(key, compute):
    """compute() as a read-only float array, computed once per key (:class:`qsusp.memo.RecentResults`)."""
    def read_only():
        value = np.asarray(compute(), dtype=float)
        value.flags.writeable = False
        return value

    return _grid_cache.get_or_compute(key, read_only)


def _band_weights(f):
    """:func:`output_weights` of a grid, computed once per grid."""
    return _cached(("weights", f.tobytes()), lambda: output_weights(f))


def _road_psd(road, f):
    """``road.psd(f)``, computed once per grid for a frozen (immutable) road of scalar fields; other roads afresh."""
    key = ("psd", road, f.tobytes())
    try:
        frozen = is_dataclass(road) and road.__dataclass_params__.frozen and hash(key) is not None
    except TypeError:  # array fields (a road batch): not hashable
        frozen = False
    return _cached(key, lambda: road.psd(f)) if frozen else np.asarray(road.psd(f), dtype=float)


def _trapezoid_weights(f):
    """w such that sum(w * y) is np.trapezoid(y, f)."""
    d = np.diff(f)
    w = np.zeros(f.size)
    w[:-1] += 0.5 * d
    w[1:] += 0.5 * d
    return w


def reshape_batch(model: LinearModel, shape: tuple[int, ...]) -> LinearModel:
    """The same designs with the batch reshaped (as ``numpy.reshape`` on the batch axes), feed-forward included.

    Parameters
    ----------
    model : LinearModel
    shape : tuple of int
        The new batch shape (same number of designs).
    """
    old = model.batch_shape
    re = lambda m, tail: np.reshape(np.broadcast_to(m, old + np.shape(m)[len(np.shape(m)) - tail:]),
                                    tuple(shape) + np.shape(m)[len(np.shape(m)) - tail:])
    ff = model.feedforward
    feedforward = None if ff is None else RoadFeedForward(
        re(ff.input, 1), re(ff.output, 1), lambda f: np.reshape(ff.transfer(f), tuple(shape) + (np.size(f),)))
    return LinearModel(re(model.A, 2), re(model.B, 2), re(model.C, 2), re(model.D, 2), name=model.name,
                       states=model.states, feedforward=feedforward)


def stack_models(models: Sequence[LinearModel], name: str = "stacked models") -> LinearModel:
    """One batch of linear models of different sizes, for one call of the evaluator.

    Each model's batch is flattened and its state space padded to the largest state
    count with decoupled, stable states (x' = -x, not driven, not observed), which
    change no output. Models with a road feed-forward (:class:`RoadFeedForward`, the
    preview laws) keep it: the stack's feed-forward is each model's own on its designs and
    zero on the designs of the models without one (their responses are unchanged).

    Parameters
    ----------
    models : sequence of LinearModel
    name : str, optional

    Returns
    -------
    LinearModel
        Batch shape (N,), N the total number of designs, in the order given.
    """
    n = max(m.n_states for m in models)
    parts = {key: [] for key in "ABCD"}
    counts, inputs, outputs = [], [], []
    for m in models:
        shape, k = m.batch_shape, m.n_states
        count = int(np.prod(shape)) if shape else 1
        A = np.broadcast_to(-np.eye(n), (count, n, n)).copy()
        A[:, :k, :k] = np.broadcast_to(m.A, shape + (k, k)).reshape(count, k, k)
        B = np.zeros((count, n, 2))
        B[:, :k] = np.broadcast_to(m.B, shape + (k, 2)).reshape(count, k, 2)
        C = np.zeros((count, 3, n))
        C[:, :, :k] = np.broadcast_to(m.C, shape + (3, k)).reshape(count, 3, k)
        D = np.broadcast_to(m.D, shape + (3, 2)).reshape(count, 3, 2)
        for key, value in zip("ABCD", (A, B, C, D)):
            parts[key].append(value)
        counts.append(count)
        if m.feedforward is not None:
            b_u = np.zeros((count, n))
            b_u[:, :k] = np.broadcast_to(m.feedforward.input, shape + (k,)).reshape(count, k)
            inputs.append(b_u)
            outputs.append(np.broadcast_to(m.feedforward.output, shape + (3,)).reshape(count, 3))
        else:
            inputs.append(np.zeros((count, n)))
            outputs.append(np.zeros((count, 3)))
    stacked = [np.concatenate(parts[key]) for key in "ABCD"]
    if all(m.feedforward is None for m in models):
        return LinearModel(*stacked, name=name)

    def transfer(f):
        nf = np.size(f)
        return np.concatenate([np.zeros((c, nf), dtype=complex) if m.feedforward is None
                               else np.reshape(m.feedforward.transfer(f), (c, nf)) for m, c in zip(models, counts)])

    return LinearModel(*stacked, name=name,
                       feedforward=RoadFeedForward(np.concatenate(inputs), np.concatenate(outputs), transfer))
