"""One vectorised frequency-response and r.m.s. evaluator for every linear model.

Every linear quarter-car variant (passive two- and three-mass, active, slow-active,
adjustable) is a :class:`LinearModel`: a batch of state spaces driven by the road
displacement x0 and its derivative,

    x' = A x + B [x0, x0'],     y = C x + D [x0, x0'],

whose outputs are, in this order, the body acceleration (m/s^2), the dynamic tyre
load (N) and the suspension working space x1 - x2 (m). Leading array dimensions are
design batches; :func:`frequency_response` evaluates them all in one call.
"""

from dataclasses import dataclass, field

import numpy as np

from .errors import UnstableSystemError
from .weighting import comfort_weighting

__all__ = [
    "OUTPUTS",
    "Band",
    "LinearModel",
    "Metrics",
    "frequency_response",
    "output_psd",
    "evaluate",
    "output_weights",
    "metrics_from_psd",
    "is_stable",
    "check_stable",
]

OUTPUTS = ("body_acceleration", "tyre_load", "sws")


@dataclass(frozen=True)
class Band:
    """Analysis band: lines f_min, f_min + df, ..., f_max (Hz).

    The thesis integrates its spectra by the trapezoidal rule over 0.25..15 Hz in
    0.25 Hz steps, the same 60 lines as its road profiles.
    """

    f_min: float
    f_max: float
    df: float

    def __post_init__(self):
        if not (self.f_min > 0 and self.df > 0 and self.f_max > self.f_min):
            raise ValueError(f"Band: need 0 < f_min < f_max and df > 0, got {self}")

    @property
    def frequencies(self):
        """The band's lines, Hz."""
        n = int(round((self.f_max - self.f_min) / self.df))
        return self.f_min + self.df * np.arange(n + 1)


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
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    name: str = "linear model"
    states: tuple = field(default=())

    @property
    def batch_shape(self):
        """Broadcast shape of the design batch."""
        return np.broadcast_shapes(self.A.shape[:-2], self.B.shape[:-2], self.C.shape[:-2], self.D.shape[:-2])

    @property
    def n_states(self):
        return self.A.shape[-1]

    def eigenvalues(self):
        """Eigenvalues of A, shape (..., n)."""
        return np.linalg.eigvals(self.A)

    def design(self, index):
        """The single system at batch ``index`` as a (non-batched) LinearModel."""
        shape = self.batch_shape
        pick = lambda m: np.broadcast_to(m, shape + m.shape[-2:])[index]
        return LinearModel(pick(self.A), pick(self.B), pick(self.C), pick(self.D), f"{self.name}[{index}]", self.states)

    def to_statespace(self):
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
    """

    rcp: np.ndarray
    dtl: np.ndarray
    sws: np.ndarray

    @property
    def sws_cm(self):
        return 100.0 * self.sws


def frequency_response(model, f):
    """Complex response of the three outputs to unit road displacement.

    Parameters
    ----------
    model : LinearModel
    f : array_like, shape (nf,)
        Frequencies, Hz.

    Returns
    -------
    ndarray, shape (..., nf, 3)
        H[..., k, i] is output i per metre of road displacement at f[k].
    """
    f = np.asarray(f, dtype=float)
    jw = 2j * np.pi * f
    n = model.n_states
    shape = model.batch_shape
    A = np.broadcast_to(model.A, shape + (n, n))[..., None, :, :]
    road = np.stack([np.ones_like(jw), jw], axis=-1)  # (nf, 2): [x0, x0'] per unit x0
    rhs = np.einsum("...ij,kj->...ki", model.B, road)  # (..., nf, n)
    rhs = np.broadcast_to(rhs, shape + (f.size, n))
    resolvent = jw[:, None, None] * np.eye(n) - A
    x = np.linalg.solve(resolvent, rhs[..., None])[..., 0]
    return np.einsum("...ij,...kj->...ki", model.C, x) + np.einsum("...ij,kj->...ki", model.D, road)


def output_psd(model, road, f):
    """One-sided PSDs of the outputs, with the comfort weighting applied to the acceleration.

    Parameters
    ----------
    model : LinearModel
    road : Road
        Provides ``psd(f)``.
    f : array_like
        Frequencies, Hz.

    Returns
    -------
    ndarray, shape (..., nf, 3)
        Weighted body acceleration ((m/s^2)^2/Hz), tyre load (N^2/Hz) and SWS (m^2/Hz).
    """
    f = np.asarray(f, dtype=float)
    return np.abs(frequency_response(model, f)) ** 2 * (road.psd(f)[:, None] * output_weights(f))


def output_weights(f):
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


def metrics_from_psd(psd, f):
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


def is_stable(model):
    """True where every eigenvalue of A has a negative real part (batch shape)."""
    return np.all(np.linalg.eigvals(model.A).real < 0, axis=-1)


def check_stable(model):
    """Raise :class:`UnstableSystemError` naming the first unstable design of a batch."""
    stable = is_stable(model)
    if not np.all(stable):
        bad = tuple(int(i) for i in np.argwhere(~np.asarray(stable))[0])
        eig = np.linalg.eigvals(model.design(bad).A if bad else model.A)
        worst = eig[np.argmax(eig.real)]
        raise UnstableSystemError(
            f"{model.name}{list(bad) if bad else ''}",
            f"eigenvalue {worst.real:.4g}{worst.imag:+.4g}j has non-negative real part",
        )


def evaluate(model, road, band, require_stable=True):
    """R.m.s. RCP, DTL and SWS by trapezoidal integration of the output PSDs over a band.

    Parameters
    ----------
    model : LinearModel
    road : Road
    band : Band or array_like
        A Band, or explicit frequencies (Hz) to integrate over.
    require_stable : bool, optional
        If True (default) an unstable design raises UnstableSystemError; otherwise
        its metrics are NaN.

    Returns
    -------
    Metrics
    """
    f = band.frequencies if isinstance(band, Band) else np.asarray(band, dtype=float)
    if require_stable:
        check_stable(model)
    metrics = metrics_from_psd(output_psd(model, road, f), f)
    if not require_stable:
        stable = is_stable(model)
        metrics = Metrics(*(np.where(stable, m, np.nan) for m in (metrics.rcp, metrics.dtl, metrics.sws)))
    return metrics
