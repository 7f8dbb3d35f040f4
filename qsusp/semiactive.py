"""Semi-active suspensions (thesis ch. 6): a batch time-domain simulator and its spectral analysis.

The quarter car of eq 6.1 (wheel x1, body x2; mw x1'' = Kt (x0 - x1) - u, mb x2'' = u)
carries a force u made of a passive part (a spring, and for eq 6.4 a damper) and a
semi-active force S.A.F. that is delivered only while (x1' - x2') S.A.F. > 0, the
switching passing through a first-order lag (time constant 9.764e-3 s, 16.3 Hz).

A law is split once into its passive part and the S.A.F. coefficients
(:func:`semiactive_law`), so the simulator knows no law family. Many systems and
road ensembles are integrated together by a fixed-step classical Runge-Kutta scheme
(compiled with numba, one lane per system and ensemble; a numpy lane-vectorised path
runs the same code). The road between its samples is reconstructed exactly by
trigonometric interpolation of the periodic eq 3.3 profile (its velocity by spectral
differentiation), falling back to a cubic spline for a non-periodic profile.

The analysed window (the last 2048 samples at 512 Hz) is transformed by FFT into
one-sided PSDs on the band's lines, weighted and integrated by
:func:`qsusp.linear.metrics_from_psd`, exactly as the linear analysis.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass

import numba
import numpy as np
from numba.extending import register_jitable

from .errors import SimulationDivergedError
from .families import FAMILIES, TABLE_FAMILIES
from .linear import LinearModel, Metrics, metrics_from_psd, output_weights
from .memo import RecentResults

if TYPE_CHECKING:
    from collections.abc import Callable, Mapping
    from typing import Any
    import pandas as pd
    from .linear import Band
    import numpy.typing as npt
    from .vehicle import QuarterCar

__all__ = [
    "FAMILIES",
    "TABLE_FAMILIES",
    "profile_arrays",
    "LAGS",
    "LAG_TIME_CONSTANT",
    "SIMULATION_KEYS",
    "simulation_settings",
    "DIVERGENCE_FACTOR",
    "SemiActiveLaw",
    "SimulationResult",
    "History",
    "semiactive_law",
    "refine_road",
    "one_sided_psd",
    "spectral_metrics",
    "simulate",
    "simulate_history",
    "always_on_model",
    "law_structure",
    "compile_kernel",
    "kernel_summary",
]

# FAMILIES (eq 6.2 full state, 6.3 limited state, 6.4 limited state with a passive damper) and TABLE_FAMILIES
# (the family of each of the thesis's tables 6.1-6.3) are defined in the leaf module qsusp.families

#: Where the switching lag sits: on the delivered force, on the on/off gate, on the force command
#: (before the damper's sign constraint), or nowhere (instantaneous switching).
LAGS = ("force", "gate", "command", "none")

#: Time constant of the switching lag, s (break frequency 16.3 Hz).
LAG_TIME_CONSTANT = 9.764e-3

# Columns of the S.A.F. coefficient vector.
_SAF_STATES = ("x1", "x2", "x1_dot", "x2_dot", "x0")


@dataclass(frozen=True)
class SemiActiveLaw:
    """A batch of semi-active laws split into passive part and semi-active force.

    Attributes
    ----------
    spring : ndarray, shape (...)
        Passive spring stiffness between wheel and body, N/m.
    damper : ndarray, shape (...)
        Passive damper coefficient in parallel, N s/m.
    saf : ndarray, shape (..., 5)
        S.A.F. = saf . (x1, x2, x1', x2', x0), the force (on the body, reacting on
        the wheel) asked of the semi-active damper.
    name : str
    """

    spring: np.ndarray
    damper: np.ndarray
    saf: np.ndarray
    name: str = "semi-active law"

    @property
    def batch_shape(self):
        return self.saf.shape[:-1]


def semiactive_law(gains: npt.ArrayLike, family: str, name: str | None = None) -> SemiActiveLaw:
    """Split active gains into the passive part and the S.A.F. of eq 6.2, 6.3 or 6.4.

    Parameters
    ----------
    gains : array_like, shape (..., 4)
        (k1, k2, k3, k4) as printed in Tables 6.1-6.3. For ``full_state`` the active
        law is u = k1 (x1 - x0) + k2 (x2 - x0) + k3 x1' + k4 x2' (eq 6.2); for the
        limited-state families u = k1 x1 + k2 x2 + k3 x1' + k4 x2' (eq 6.3, 6.4).
    family : {'full_state', 'limited_state', 'limited_state_damper'}
        How u is shared: eq 6.2 and 6.3 keep the spring k1 (x1 - x2) passive; eq 6.4
        also keeps the damper k3 (x1' - x2') passive.
    name : str, optional

    Returns
    -------
    SemiActiveLaw
    """
    if family not in FAMILIES:
        raise ValueError(f"semiactive_law: family must be one of {FAMILIES}, got {family!r}")
    g = np.asarray(gains, dtype=float)
    if g.shape[-1:] != (4,):
        raise ValueError(f"semiactive_law: gains need a last axis of 4, got shape {g.shape}")
    k1, k2, k3, k4 = np.moveaxis(g, -1, 0)
    zero = np.zeros_like(k1)
    stiffness = k1 + k2  # the absolute (skyhook) displacement gain left after the spring
    if family == "full_state":  # S.A.F. = k3 x1' + k4 x2' + (k1 + k2)(x2 - x0)
        saf, damper = np.stack([zero, stiffness, k3, k4, -stiffness], axis=-1), zero
    elif family == "limited_state":  # S.A.F. = k3 x1' + k4 x2' + (k1 + k2) x2
        saf, damper = np.stack([zero, stiffness, k3, k4, zero], axis=-1), zero
    else:  # S.A.F. = (k1 + k2) x2 + (k3 + k4) x2'
        saf, damper = np.stack([zero, stiffness, zero, k3 + k4, zero], axis=-1), k3
    return SemiActiveLaw(spring=k1, damper=damper, saf=saf, name=name or f"semi-active {family} law")


def always_on_model(vehicle: QuarterCar, law: SemiActiveLaw, lag: str, time_constant: float) -> LinearModel:
    """The linear system a law becomes if the damper never switches off.

    With the lag on the force or on the command, the delivered force is the S.A.F.
    through 1 / (1 + tau s) (a fifth state); with the lag on the gate (settled at 1)
    or no lag, it is the S.A.F. itself, i.e. the parent active system.

    Parameters
    ----------
    vehicle : QuarterCar
    law : SemiActiveLaw
    lag : str
        One of :data:`LAGS` (config ``semiactive.lag``).
    time_constant : float
        Lag time constant, s (config ``semiactive.time_constant``).

    Returns
    -------
    LinearModel
        States (x1, x2, x1', x2'[, F]); outputs as every LinearModel.
    """
    _lag_code(lag)
    mw, mb, kt, ct = vehicle.wheel_mass, vehicle.body_mass, vehicle.tyre_stiffness, vehicle.tyre_damping
    shape = law.batch_shape
    lagged = lag in ("force", "command")
    n = 5 if lagged else 4
    a = law.saf
    ks, cs = np.broadcast_to(law.spring, shape), np.broadcast_to(law.damper, shape)
    # body force u = U . states + Ur . [x0, x0']
    U = np.zeros(shape + (n,))
    U[..., :4] = np.stack([ks, -ks, cs, -cs], axis=-1)
    Ur = np.zeros(shape + (2,))
    if lagged:
        U[..., 4] = 1.0
    else:
        U[..., :4] += a[..., :4]
        Ur[..., 0] = a[..., 4]
    A = np.zeros(shape + (n, n))
    B = np.zeros(shape + (n, 2))
    A[..., 0, 2] = A[..., 1, 3] = 1.0
    A[..., 2, :] = -U / mw
    A[..., 2, 0] -= kt / mw
    A[..., 2, 2] -= ct / mw
    B[..., 2, :] = (np.array([kt, ct]) - Ur) / mw
    A[..., 3, :] = U / mb
    B[..., 3, :] = Ur / mb
    if lagged:
        A[..., 4, :4] = a[..., :4] / time_constant
        A[..., 4, 4] = -1.0 / time_constant
        B[..., 4, 0] = a[..., 4] / time_constant
    C = np.zeros(shape + (3, n))
    D = np.zeros(shape + (3, 2))
    C[..., 0, :], D[..., 0, :] = A[..., 3, :], B[..., 3, :]
    C[..., 1, 0], C[..., 1, 2], D[..., 1, :] = -kt, -ct, [kt, ct]
    C[..., 2, 0], C[..., 2, 1] = 1.0, -1.0
    states = ("x1", "x2", "x1_dot", "x2_dot") + (("F",) if lagged else ())
    return LinearModel(A, B, C, D, name=f"{law.name} (always on, lag {lag})", states=states)


def _lag_code(lag):
    if lag not in LAGS:
        raise ValueError(f"lag must be one of {LAGS}, got {lag!r}")
    return LAGS.index(lag)


# ---------------------------------------------------------------------------------------------
# Road between samples


def profile_arrays(frame: pd.DataFrame) -> tuple:
    """Road profiles and their sample rate from a table with a column ``t`` and one column per profile.

    Parameters
    ----------
    frame : DataFrame
        As the ``road/profiles.csv`` output (``t``, then the profiles, m).

    Returns
    -------
    profiles : ndarray, shape (n_profiles, nt)
    sample_rate : float
    """
    t = frame["t"].to_numpy(dtype=float)
    rate = 1.0 / (t[1] - t[0])
    if not np.allclose(np.diff(t), 1.0 / rate, rtol=1e-6) or abs(t[0]) > 1e-12:
        raise ValueError("profile_arrays: times must start at 0 and be evenly spaced")
    return frame.drop(columns="t").to_numpy(dtype=float).T, rate


def refine_road(profiles: npt.ArrayLike, sample_rate: float, factor: int, period: int | None = None) -> np.ndarray:
    """Road displacement and velocity on a grid ``factor`` times finer than the samples.

    A profile that repeats with ``period`` samples (eq 3.3 with lines on a 1/period
    grid does) is interpolated exactly by its Fourier series over one period, and
    its velocity is the spectral derivative; otherwise a cubic spline is used.

    Parameters
    ----------
    profiles : array_like, shape (n_profiles, nt)
        Displacements sampled at ``sample_rate``, starting at t = 0.
    sample_rate : float
        Hz.
    factor : int
        Refinement; the result has (nt - 1) * factor + 1 points.
    period : int, optional
        Period in samples to try; default: none (spline).

    Returns
    -------
    displacement, velocity : ndarray, shape (n_profiles, (nt - 1) * factor + 1)
    """
    y = np.atleast_2d(np.asarray(profiles, dtype=float))
    nt = y.shape[-1]
    factor = int(factor)
    m = np.arange((nt - 1) * factor + 1)
    scale = np.max(np.abs(y)) or 1.0
    if period and period % 2 == 0 and nt > period and np.max(np.abs(y[:, period:] - y[:, : nt - period])) <= 1e-6 * scale:
        spectrum = np.fft.rfft(y[:, :period], axis=-1)
        spectrum[:, -1] *= 0.5  # split the Nyquist line between +/- on the finer grid
        k = np.arange(spectrum.shape[-1])
        omega = 2.0 * np.pi * k * sample_rate / period
        n_fine = period * factor
        one_period = np.fft.irfft(spectrum, n=n_fine, axis=-1) * factor
        one_period_dot = np.fft.irfft(1j * omega * spectrum, n=n_fine, axis=-1) * factor
        index = m % n_fine
        return one_period[:, index], one_period_dot[:, index]
    from scipy.interpolate import CubicSpline  # scipy.interpolate takes ~0.7 s to import: only where used

    t = np.arange(nt) / sample_rate
    spline = CubicSpline(t, y, axis=-1)
    t_fine = m / (sample_rate * factor)
    return spline(t_fine), spline(t_fine, 1)


#: The last few small refined roads (:func:`_refined_road`), by the profiles' bytes and the refinement.
_REFINED_KEPT = 2
_REFINED = RecentResults(_REFINED_KEPT)
#: Refined roads (displacement and velocity) above this size are not kept: a design search's road is about 1 MB,
#: the envelope's long Gaussian profiles tens of MB, simulated once each (keeping them would only raise the job's
#: peak memory).
_REFINED_MAX_BYTES = 8_000_000


def _refined_road(profiles, sample_rate, factor, period):
    """:func:`refine_road` of a simulation's profiles, computed once for the same profiles and refinement.

    A design search simulates its candidates on the same road call after call (hundreds of calls of a few laws in a
    weight search), and the refinement's transforms cost as much as simulating a few laws; the arrays kept are the
    simulator's own (never handed to a caller), so they are the bytes :func:`refine_road` gives.
    """
    import hashlib

    y = np.ascontiguousarray(profiles, dtype=float)
    if 2 * 8 * y.shape[0] * ((y.shape[-1] - 1) * int(factor) + 1) > _REFINED_MAX_BYTES:
        return refine_road(y, sample_rate, factor, period=period)
    key = (hashlib.sha256(y.tobytes()).hexdigest(), y.shape, float(sample_rate), int(factor), int(period))
    return _REFINED.get_or_compute(key, lambda: refine_road(y, sample_rate, factor, period=period))


def one_sided_psd(x: np.ndarray, sample_rate: float, f: npt.ArrayLike) -> np.ndarray:
    """One-sided PSD of periodic records at the lines ``f``, by FFT.

    For a record of N samples the lines are k * sample_rate / N; a sine of amplitude
    a on line k gives a^2 / (2 df), so a linear system's output PSD equals
    |H|^2 D(f) on every input line.

    Parameters
    ----------
    x : ndarray, shape (..., N)
    sample_rate : float
    f : array_like, shape (nf,)
        Lines wanted, Hz; each must be a multiple of sample_rate / N.

    Returns
    -------
    ndarray, shape (..., nf)
    """
    n = x.shape[-1]
    df = sample_rate / n
    f = np.asarray(f, dtype=float)
    k = np.rint(f / df).astype(int)
    if not np.allclose(k * df, f, rtol=0, atol=1e-9 * df) or np.any(k < 1) or np.any(k >= n // 2):
        raise ValueError(f"one_sided_psd: lines must be multiples of {df:g} Hz inside (0, {sample_rate / 2:g}) Hz")
    spectrum = np.fft.rfft(x, axis=-1)[..., k] / n
    return 2.0 * np.abs(spectrum) ** 2 / df


def spectral_metrics(records: np.ndarray, sample_rate: float, band: Band,
                     aw_weighting: Callable | None = None) -> tuple:
    """R.m.s. metrics of analysed records, exactly as the linear analysis integrates its PSDs.

    Parameters
    ----------
    records : ndarray, shape (..., 3, N)
        Body acceleration (m/s^2), tyre load (N) and SWS (m) over a whole number of
        road periods.
    sample_rate : float
    band : Band
    aw_weighting : callable, optional
        f -> amplitude factor of a second acceleration weighting (``qsusp.weighting.wk``);
        its weighted r.m.s. is ``metrics.aw``, integrated as :func:`qsusp.linear.evaluate` does.

    Returns
    -------
    metrics : Metrics
        Shape (...).
    psd : ndarray, shape (..., nf, 3)
        Weighted one-sided PSDs on the band lines (:func:`qsusp.linear.output_weights`).
    """
    f = band.frequencies
    raw = np.swapaxes(one_sided_psd(records, sample_rate, f), -2, -1)
    psd = raw * output_weights(f)
    metrics = metrics_from_psd(psd, f)
    if aw_weighting is not None:
        aw = np.sqrt(np.trapezoid(raw[..., 0] * aw_weighting(f) ** 2, f, axis=-1))
        metrics = Metrics(metrics.rcp, metrics.dtl, metrics.sws, aw)
    return metrics, psd


# ---------------------------------------------------------------------------------------------
# Integration: one code path for scalars (numba lanes) and arrays (numpy lanes)


@register_jitable(inline="always")
def _derivatives(x1, x2, v1, v2, rel, x0, x0d, p, saf, force, dw, on):
    ks, cs, inv_mw, inv_mb, kt, ct = p[0], p[1], p[7], p[8], p[9], p[10]
    u = ks * (x1 - x2) + cs * rel + force
    return v1, v2, (kt * (x0 - x1) + ct * (x0d - v1) - u) * inv_mw, u * inv_mb, dw, saf, force, on


@register_jitable(inline="always")
def _rhs(x1, x2, v1, v2, w, x0, x0d, p, lag, switching):
    """State derivative (x1', x2', v1', v2', w'), S.A.F. demanded, force delivered and the on flag.

    Every variable is defined on every path (each lag sets the delivered force and the lag state's derivative)
    and the on/off condition is boolean arithmetic, so that numba inlines it cleanly and LLVM turns the lag
    placement into selects inside the vectorised lane loop. NaN states count as off, as always.
    """
    a1, a2, a3, a4, a5, inv_tau = p[2], p[3], p[4], p[5], p[6], p[11]
    rel = v1 - v2
    saf = a1 * x1 + a2 * x2 + a3 * v1 + a4 * v2 + a5 * x0
    finite = rel == rel
    gate = w if lag == 2 else saf  # the force whose sign the damper follows: the lagged command, or the S.A.F.
    on = finite & ((rel * gate > 0.0) | (not switching))
    # one call of _derivatives, not one per lag: numba types an inlined call at every call site and again as the
    # caller's types settle (98 typings of it in the kernel's compile with four sites, 26 with one; 2.6 s of CPU)
    if lag == 2:  # command lagged, the damper's sign constraint on the lagged command
        force, dw = w * on, (saf - w) * inv_tau
    elif lag == 0:  # delivered force lagged
        force, dw = w, (saf * on - w) * inv_tau
    elif lag == 1:  # on/off gate lagged
        force, dw = w * saf, (1.0 * on - w) * inv_tau
    else:  # instantaneous
        force, dw = saf * on, 0.0 * w
    return _derivatives(x1, x2, v1, v2, rel, x0, x0d, p, saf, force, dw, on)


@register_jitable(inline="always")
def _rk4_from(k1, x1, x2, v1, v2, w, rm, dm, r1, d1, h, p, lag, switching):
    """The rest of a classical Runge-Kutta step whose first stage ``k1`` (the derivative at its start) is
    known; road displacement and velocity at its midpoint (rm, dm) and end (r1, d1). The expressions are
    evaluated in the order written (no fastmath), so a lane gives the same bytes whether numba vectorises
    it, runs it scalar or numpy runs it as an array."""
    g = 0.5 * h
    k2 = _rhs(x1 + g * k1[0], x2 + g * k1[1], v1 + g * k1[2], v2 + g * k1[3], w + g * k1[4],
              rm, dm, p, lag, switching)
    k3 = _rhs(x1 + g * k2[0], x2 + g * k2[1], v1 + g * k2[2], v2 + g * k2[3], w + g * k2[4],
              rm, dm, p, lag, switching)
    k4 = _rhs(x1 + h * k3[0], x2 + h * k3[1], v1 + h * k3[2], v2 + h * k3[3], w + h * k3[4],
              r1, d1, p, lag, switching)
    s = h / 6.0
    return (x1 + s * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            x2 + s * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
            v1 + s * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2]),
            v2 + s * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3]),
            w + s * (k1[4] + 2.0 * k2[4] + 2.0 * k3[4] + k4[4]))


@register_jitable(inline="always")
def _params(par, vehicle):
    return (par[0], par[1], par[2], par[3], par[4], par[5], par[6],
            1.0 / vehicle[0], 1.0 / vehicle[1], vehicle[2], vehicle[3], 1.0 / vehicle[4])


@register_jitable(inline="always")
def _channels(d, x1, x2, v1, r0, d0, p):
    """The recorded channels at a sample from the derivative ``d`` there: body acceleration, tyre load,
    SWS, S.A.F. demanded, force delivered, on flag (1.0 / 0.0), road."""
    return d[3], p[9] * (r0 - x1) + p[10] * (d0 - v1), x1 - x2, d[5], d[6], 1.0 * d[7], r0


def _lane(par, vehicle, road, vel, h, sub, first, lag, switching, out, off):
    """numpy engine: integrate lanes from rest, the last axis of every array being the lane.

    Records the channels of :func:`_channels` (the first ``out.shape[0]``) every ``sub`` steps from
    sample ``first``; ``off`` accumulates the samples in which the damper is off.
    """
    p = _params(par, vehicle)
    n_steps = (road.shape[0] - 1) // 2
    x1 = 0.0 * par[0]
    x2, v1, v2, w = x1, x1, x1, x1
    for j in range(n_steps + 1):
        d = _rhs(x1, x2, v1, v2, w, road[2 * j], vel[2 * j], p, lag, switching)
        if j % sub == 0 and j // sub >= first:
            channels = _channels(d, x1, x2, v1, road[2 * j], vel[2 * j], p)
            for c in range(out.shape[0]):
                out[c, j // sub - first] = channels[c]
            off += 1.0 - channels[5]
        if j < n_steps:
            x1, x2, v1, v2, w = _rk4_from(d, x1, x2, v1, v2, w, road[2 * j + 1], vel[2 * j + 1], road[2 * j + 2],
                                          vel[2 * j + 2], h, p, lag, switching)
    return off


#: Systems on one road advanced together by one thread: the lane loop is innermost (structure of arrays),
#: so LLVM vectorises the Runge-Kutta step across it.
_BLOCK = 64
#: Samples a block collects (lane-contiguous, so the stores vectorise) before copying them to its records.
_SPAN = 8
_N_CHANNELS = 7  # of _channels
# Rows of a block's work array (one column per lane, rows _BLOCK apart): the 12 lane parameters of _params, the
# state z, the next stage's state zs, the Runge-Kutta sum acc (5 rows each), the off count and the count of
# samples out of bounds.
_Z, _ZS, _ACC, _COUNT, _UNBOUNDED, _WORK_ROWS = 12, 17, 22, 27, 28, 29


@register_jitable(inline="always")
def _lane_params(work, m):
    return (work[m], work[_BLOCK + m], work[2 * _BLOCK + m], work[3 * _BLOCK + m], work[4 * _BLOCK + m],
            work[5 * _BLOCK + m], work[6 * _BLOCK + m], work[7 * _BLOCK + m], work[8 * _BLOCK + m],
            work[9 * _BLOCK + m], work[10 * _BLOCK + m], work[11 * _BLOCK + m])


@register_jitable(inline="always")
def _get5(work, row, m):
    i = row * _BLOCK + m
    return work[i], work[i + _BLOCK], work[i + 2 * _BLOCK], work[i + 3 * _BLOCK], work[i + 4 * _BLOCK]


@register_jitable(inline="always")
def _set5(work, row, m, a, b, c, d, e):
    i = row * _BLOCK + m
    work[i], work[i + _BLOCK], work[i + 2 * _BLOCK], work[i + 3 * _BLOCK], work[i + 4 * _BLOCK] = a, b, c, d, e


# A Runge-Kutta step in four lane loops, one per stage, each a short body with one derivative: the four stages of
# one lane form a chain of dependent operations longer than the processor's reorder window, so a lane loop that
# carried the whole step ran at the chain's latency; a stage's loop keeps several vectors of lanes in flight.
# Each stage rounds as _rk4_from (the same expressions in the same order): stage 1 leaves its derivative in acc
# and the stage-2 state in zs, stages 2 and 3 add 2 k to acc and leave the next state in zs, stage 4 completes
# x + h / 6 (k1 + 2 k2 + 2 k3 + k4). The stages are functions of their own, called once per step (not per lane)
# and each compiled and vectorised alone, which keeps numba's inlining, and the compile, small. All of a block's
# lane data but its sample span sit in one flat array at fixed offsets, so LLVM proves the rows apart; the first
# stage writes the sample's channels into a row of the span passed as an array of its own (an offset known only at
# run time inside the work array would keep LLVM from proving the rows apart, and from vectorising).


@numba.njit(cache=True, error_model="numpy")
def _first_stage(work, sample_row, width, weight, r0, d0, g, bound, lag, switching):
    """k1 at the step's start: the sample's channels into ``sample_row`` (channel c at c _BLOCK), the off count
    (weight 1.0 at a sample, 0.0 otherwise) and the count of samples out of ``bound``, acc = k1 and zs = z + g k1."""
    for m in range(width):
        p = _lane_params(work, m)
        x1, x2, v1, v2, w = _get5(work, _Z, m)
        d = _rhs(x1, x2, v1, v2, w, r0, d0, p, lag, switching)
        c0, c1, c2, c3, c4, c5, c6 = _channels(d, x1, x2, v1, r0, d0, p)
        sample_row[m], sample_row[_BLOCK + m], sample_row[2 * _BLOCK + m], sample_row[3 * _BLOCK + m] = c0, c1, c2, c3
        sample_row[4 * _BLOCK + m], sample_row[5 * _BLOCK + m], sample_row[6 * _BLOCK + m] = c4, c5, c6
        work[_COUNT * _BLOCK + m] += weight * (1.0 - c5)
        # samples out of bounds (a non-finite record, c - c is NaN for inf and NaN, or |SWS| over the bound,
        # NaN compares False): counted here, so no pass over the records looks for them afterwards
        work[_UNBOUNDED * _BLOCK + m] += weight * (1.0 - ((c0 - c0 == 0.0) & (c1 - c1 == 0.0) & (abs(c2) <= bound)))
        _set5(work, _ACC, m, d[0], d[1], d[2], d[3], d[4])
        _set5(work, _ZS, m, x1 + g * d[0], x2 + g * d[1], v1 + g * d[2], v2 + g * d[3], w + g * d[4])


@numba.njit(cache=True, error_model="numpy")
def _middle_stage(work, width, r, rd, c, lag, switching):
    """k2 or k3 at zs: acc += 2 k and zs = z + c k (c = h / 2 after k2, h after k3)."""
    for m in range(width):
        p = _lane_params(work, m)
        y1, y2, y3, y4, y5 = _get5(work, _ZS, m)
        d = _rhs(y1, y2, y3, y4, y5, r, rd, p, lag, switching)
        a1, a2, a3, a4, a5 = _get5(work, _ACC, m)
        _set5(work, _ACC, m, a1 + 2.0 * d[0], a2 + 2.0 * d[1], a3 + 2.0 * d[2], a4 + 2.0 * d[3], a5 + 2.0 * d[4])
        x1, x2, v1, v2, w = _get5(work, _Z, m)
        _set5(work, _ZS, m, x1 + c * d[0], x2 + c * d[1], v1 + c * d[2], v2 + c * d[3], w + c * d[4])


@numba.njit(cache=True, error_model="numpy")
def _last_stage(work, width, r, rd, s, lag, switching):
    """k4 at zs, and the step: z += s (acc + k4), s = h / 6."""
    for m in range(width):
        p = _lane_params(work, m)
        y1, y2, y3, y4, y5 = _get5(work, _ZS, m)
        d = _rhs(y1, y2, y3, y4, y5, r, rd, p, lag, switching)
        a1, a2, a3, a4, a5 = _get5(work, _ACC, m)
        x1, x2, v1, v2, w = _get5(work, _Z, m)
        _set5(work, _Z, m, x1 + s * (a1 + d[0]), x2 + s * (a2 + d[1]), v1 + s * (a3 + d[2]), v2 + s * (a4 + d[3]),
              w + s * (a5 + d[4]))


def _kernel_body(par, vehicle, road, vel, h, sub, first, lag, switching, bound, out, off, unbounded):
    """numba engine: blocks of systems on one road profile in parallel; in a block, time outside, lanes inside.

    The work is split into blocks fixed by the batch alone (road, systems lo..lo + _BLOCK), never by the
    thread count, and each lane's arithmetic is exact IEEE in a fixed order: the records are the same bytes
    for any ``numba.get_num_threads()``. The lane loops have no branch LLVM cannot turn into a select (the
    lag placement and the on/off condition become compares and blends), so they vectorise.
    """
    n_sys, n_ens = par.shape[0], road.shape[0]
    n_steps = (road.shape[1] - 1) // 2
    n_channels, n_record = out.shape[1], out.shape[2]
    per_road = (n_sys + _BLOCK - 1) // _BLOCK
    g, s = 0.5 * h, h / 6.0
    for b in numba.prange(per_road * n_ens):
        e, lo = b // per_road, (b % per_road) * _BLOCK
        n = min(n_sys, lo + _BLOCK) - lo
        # a short (last) block runs its lanes rounded up to a multiple of 8, not all _BLOCK: the padding lanes
        # repeat its last system and are never copied out
        width = min(_BLOCK, (n + 7) // 8 * 8)
        # structure of arrays: a row per parameter and per state, a column per lane (allocated per block)
        work = np.zeros(_WORK_ROWS * _BLOCK)  # the state and the off count start at 0
        for m in range(_BLOCK):
            q = _params(par[lo + min(m, n - 1)], vehicle)
            for c in range(12):
                work[c * _BLOCK + m] = q[c]
        span = np.empty((_SPAN + 1, _N_CHANNELS * _BLOCK))  # a row per sample: its channels, lane-contiguous
        r, rd = road[e], vel[e]
        for j in range(n_steps + 1):
            k = j // sub - first
            sample = j % sub == 0 and k >= 0
            # every step writes its channels into the span, a step that is not a sample into its scratch row
            # _SPAN, and counts off samples times 1.0 or 0.0 (exact); the step after the last sample is taken on
            # the last road point and never used
            q = k % _SPAN if sample else _SPAN
            mid, end = min(2 * j + 1, 2 * n_steps), min(2 * j + 2, 2 * n_steps)
            _first_stage(work, span[q], width, 1.0 if sample else 0.0, r[2 * j], rd[2 * j], g, bound, lag,
                         switching)
            _middle_stage(work, width, r[mid], rd[mid], g, lag, switching)
            _middle_stage(work, width, r[mid], rd[mid], h, lag, switching)
            _last_stage(work, width, r[end], rd[end], s, lag, switching)
            if sample and (q == _SPAN - 1 or k == n_record - 1):  # copy the span to the lanes' records
                for m in range(n):
                    row = out[(lo + m) * n_ens + e]
                    for c in range(n_channels):
                        for i in range(q + 1):
                            row[c, k - q + i] = span[i, c * _BLOCK + m]
        for m in range(n):
            off[(lo + m) * n_ens + e] = work[_COUNT * _BLOCK + m]
            unbounded[(lo + m) * n_ens + e] = work[_UNBOUNDED * _BLOCK + m] > 0.0


# no fastmath: reassociation and fused multiply-adds would make a lane's bytes depend on the machine and on
# whether the lane fell in the vectorised body or a scalar remainder
# One dispatcher only: numba's cache keys a compiled function by its Python function and signature, not by
# `parallel`, so a serial and a parallel dispatcher of the same body shared one cache entry (whichever compiled
# first ran for both); small batches now run the parallel kernel on one thread instead.
_kernel = numba.njit(parallel=True, cache=True, error_model="numpy")(_kernel_body)
_SERIAL_BELOW = 8 * _BLOCK  # lanes; fewer run on one thread: waking a second on a shared core costs more


def _integrate(par, vehicle, road, vel, h, sub, first, lag, switching, n_channels, n_record, engine, bound):
    """Records (n_sys * n_ens, n_channels, n_record), off counts and unbounded flags of every lane.

    A lane is unbounded when a record of its first three channels is non-finite or its |SWS| exceeds ``bound``
    (the compiled kernel counts these samples as it records them; the numpy engine looks for them afterwards;
    ``np.inf`` where no bound applies).
    """
    n_lanes = par.shape[0] * road.shape[0]
    if engine == "numba":
        out = np.empty((n_lanes, n_channels, n_record))
        off = np.empty(n_lanes)
        unbounded = np.empty(n_lanes, dtype=np.bool_)
        # one signature, one compiled specialisation: numba keys its cache by the arguments' types, an array's
        # layout, dtype and writeability included, and callers hand road arrays in C, Fortran or strided ('A')
        # layout (a transposed or sliced profile), read-only views or numpy integers, each compiled anew (about
        # 13 s of CPU) in every cold job; a profile's row is what each lane reads, so writeable float64 C order
        # it is, and every scalar its Python type (compile_kernel compiles exactly this signature)
        par, vehicle, road, vel = (np.require(a, np.float64, ("C", "A", "W")) for a in (par, vehicle, road, vel))
        threads = numba.get_num_threads()  # the caller's (numba's thread count is per calling thread)
        if n_lanes < _SERIAL_BELOW:
            numba.set_num_threads(1)
        try:
            _kernel(par, vehicle, road, vel, float(h), int(sub), int(first), int(lag), bool(switching), float(bound),
                    out, off, unbounded)
        finally:
            numba.set_num_threads(threads)
        return out, off, unbounded
    if engine != "numpy":
        raise ValueError(f"engine must be 'numba' or 'numpy', got {engine!r}")
    # numpy lanes: the same _lane code on arrays whose last axis is the lane
    lanes = np.arange(n_lanes)
    s, e = lanes // road.shape[0], lanes % road.shape[0]
    out = np.empty((n_channels, n_record, n_lanes))
    off = _lane(par[s].T, vehicle, road[e].T, vel[e].T, h, sub, first, lag, switching, out, 0.0 * lanes)
    out = np.moveaxis(out, -1, 0)
    unbounded = (~np.isfinite(out[:, :3]).all(axis=1) | (np.abs(out[:, 2]) > bound)).any(axis=1)
    return out, off, unbounded


def compile_kernel() -> dict:
    """Compile the simulator's kernel for the one signature every simulation calls it with, or load it from
    numba's cache, and describe it.

    The warm-up runs one lane of two samples through the same argument conversion as :func:`simulate` and
    :func:`simulate_history`, so the signature compiled is theirs by construction. numba writes the compiled
    code to its cache (``__pycache__`` beside this module, or ``NUMBA_CACHE_DIR``), where every later process
    on this machine loads it in a fraction of a second instead of compiling it again.

    Returns
    -------
    dict
        ``function`` (the kernel's qualified name), ``numba`` (its version), ``signatures`` (as numba prints
        them, one) and ``cache_dir``: the same for every run of the same code on the same installation.
    """
    par, vehicle, road = np.zeros((1, 7)), np.ones(5), np.zeros((1, 3))
    _integrate(par, vehicle, road, road, 1.0, 1, 0, 0, True, 3, 2, "numba", np.inf)
    return {"function": f"{__name__}.{_kernel_body.__qualname__}", "numba": numba.__version__,
            "signatures": [str(signature) for signature in _kernel.signatures],
            "cache_dir": _kernel.stats.cache_path}


def kernel_summary() -> str:
    """How this process got the simulator's kernel, for a job's log: its signatures, and how many of them
    numba loaded from its cache or compiled here (a simulating job of a study loads; see :func:`compile_kernel`).

    Returns
    -------
    str
    """
    stats = _kernel.stats
    hits, misses = sum(stats.cache_hits.values()), sum(stats.cache_misses.values())
    return (f"simulator kernel: {len(_kernel.signatures)} signature(s), {hits} loaded from numba's cache, "
            f"{misses} compiled here (cache {stats.cache_path})")


def _spectral_in_threads(records, sample_rate, band, aw_weighting):
    """:func:`spectral_metrics` of records (lanes, 3, N), the lanes split between numba's threads.

    numpy's FFT and ufuncs release the GIL, so the analysis of a chunk runs on the job's threads as its
    integration does; each lane's figures are computed alone (row-wise transforms and integrals), so they are
    the same bytes for any split.

    Returns
    -------
    parts : list of ndarray, shape (lanes,)
        rcp, dtl, sws (and aw with ``aw_weighting``).
    psd : ndarray, shape (lanes, nf, 3)
    """
    def analyse(rows):
        with np.errstate(all="ignore"):  # (numpy's error state is per thread)
            metrics, psd = spectral_metrics(records[rows], sample_rate, band, aw_weighting)
        return [metrics.rcp, metrics.dtl, metrics.sws] + ([metrics.aw] if aw_weighting is not None else []), psd

    n_lanes = records.shape[0]
    n_threads = min(numba.get_num_threads(), max(1, n_lanes // 64))
    if n_threads == 1:
        return analyse(slice(None))
    from concurrent.futures import ThreadPoolExecutor

    bounds = np.linspace(0, n_lanes, n_threads + 1).astype(int)
    with ThreadPoolExecutor(n_threads) as pool:
        results = list(pool.map(analyse, [slice(a, b) for a, b in zip(bounds[:-1], bounds[1:])]))
    parts = [np.concatenate([r[0][i] for r in results]) for i in range(len(results[0][0]))]
    return parts, np.concatenate([r[1] for r in results])


def _prepare(vehicle, law, profiles, sample_rate, lag, time_constant, substeps):
    if int(substeps) < 1:
        raise ValueError(f"substeps must be a positive integer, got {substeps!r}")
    if not time_constant > 0:
        raise ValueError(f"time_constant must be positive, got {time_constant!r}")
    code = _lag_code(lag)
    y = np.atleast_2d(np.asarray(profiles, dtype=float))
    shape = law.batch_shape
    passive = [np.broadcast_to(v, shape).reshape(-1, 1) for v in (law.spring, law.damper)]
    par = np.concatenate(passive + [np.reshape(law.saf, (-1, 5))], axis=1)
    veh = np.array([vehicle.wheel_mass, vehicle.body_mass, vehicle.tyre_stiffness, vehicle.tyre_damping,
                    time_constant])
    return code, y, np.ascontiguousarray(par), veh, int(substeps)


#: A simulation has diverged when its working space exceeds this multiple of the largest road displacement.
DIVERGENCE_FACTOR = 1000.0
_RECORD_ELEMENTS = 8_000_000  # recorded samples per integration call (64 MB); 1024 lanes of the thesis's 4 s


def _first_unbounded(out, bound):
    """(lane, sample) of the first record that is non-finite or whose |SWS| exceeds ``bound``, or None.

    ``out`` holds records (lanes, channels, samples); NaN compares False, hence the explicit test.
    """
    bad = ~np.isfinite(out).all(axis=1) | (np.abs(out[:, 2]) > bound)
    if not bad.any():
        return None
    lanes = np.flatnonzero(bad.any(axis=1))
    lane = int(lanes[0])
    return lane, int(np.argmax(bad[lane]))


def _diverged(law, index, profile, out, sample, bound, sample_rate, sub):
    """The error for lane records ``out`` (channels, samples from t = 0) first unbounded at ``sample``."""
    x = out[:, sample]
    what = "non-finite states" if not np.isfinite(x).all() else \
        f"|SWS| = {abs(x[2]):.3g} m, over {bound:.3g} m ({DIVERGENCE_FACTOR:g} x the largest road displacement)"
    return SimulationDivergedError(
        f"{law.name}{list(index) if index else ''}",
        f"the simulation diverges on road profile {profile}: {what} at sample {sample} "
        f"(t = {sample / sample_rate:.4g} s, Runge-Kutta step {sample * sub})")


@dataclass(frozen=True)
class SimulationResult:
    """Semi-active performance of a batch of laws over road ensembles.

    Attributes
    ----------
    metrics : Metrics
        Ensemble means of the r.m.s. values, shape (...) (the law batch).
    spread : Metrics
        Ensemble standard deviation over mean of each r.m.s. value (0 for one ensemble).
    ensemble : Metrics
        Per-ensemble r.m.s. values, shape (..., n_ensembles).
    off_fraction : ndarray, shape (...)
        Fraction of the analysed samples in which the damper is switched off
        (the sign condition fails), averaged over the ensembles.
    psd : ndarray, shape (..., nf, 3)
        Ensemble-mean weighted output PSDs on the band lines.
    f : ndarray, shape (nf,)
    """

    metrics: Metrics
    spread: Metrics
    ensemble: Metrics
    off_fraction: np.ndarray
    psd: np.ndarray
    f: np.ndarray


def simulate(vehicle: QuarterCar, law: SemiActiveLaw, profiles: npt.ArrayLike, sample_rate: float, *, lag: str,
             time_constant: float, band: Band, substeps: int, transient: float, switching: bool = True,
             engine: str = "numba", chunk: int = 1024, aw_weighting: Callable | None = None,
             diverged: str = "raise") -> SimulationResult:
    """Simulate every law over every road profile and analyse the steady state spectrally.

    Parameters
    ----------
    vehicle : QuarterCar
    law : SemiActiveLaw
        A batch of laws (any batch shape).
    profiles : array_like, shape (n_ensembles, nt)
        Road displacements sampled at ``sample_rate`` from t = 0 (eq 3.3 profiles).
    sample_rate : float
        Hz.
    lag : str
        Placement of the switching lag, one of :data:`LAGS` (config ``semiactive.lag``).
    time_constant : float
        Lag time constant, s (config ``semiactive.time_constant``).
    switching : bool, optional
        False keeps the damper always on (the law is then linear; see
        :func:`always_on_model`).
    substeps : int
        Runge-Kutta steps per sample interval (step = 1 / (sample_rate * substeps); config
        ``semiactive.substeps``).
    transient : float
        Seconds discarded before the analysed window (which runs to the end; config ``semiactive.transient``).
    band : Band
        Lines and limits of the analysis (must be multiples of the window's line spacing).
    engine : {'numba', 'numpy'}, optional
    chunk : int, optional
        Lanes (system x ensemble) integrated together, bounding memory.
    aw_weighting : callable, optional
        A second acceleration weighting (``qsusp.weighting.wk``): its weighted r.m.s. is
        returned as ``metrics.aw`` and ``ensemble.aw`` (a_w).
    diverged : {'raise', 'nan'}, optional
        What a diverging law gives: the error below, or NaN metrics for that law (on every
        ensemble) while the rest of the batch is analysed, as a design search needs.

    Returns
    -------
    SimulationResult

    Raises
    ------
    SimulationDivergedError
        If a law's simulation diverges (non-finite states, or a working space over
        :data:`DIVERGENCE_FACTOR` times the largest road displacement, within the
        analysed window), naming the law, the profile and the sample where it was found.
    """
    code, y, par, veh, sub = _prepare(vehicle, law, profiles, sample_rate, lag, time_constant, substeps)
    n_ens, nt = y.shape
    first = int(round(transient * sample_rate))
    n_record = nt - first
    if n_record < 2:
        raise ValueError(f"simulate: the transient of {transient} s leaves no analysis window")
    road, vel = _refined_road(y, sample_rate, 2 * sub, n_record)
    f = band.frequencies
    h = 1.0 / (sample_rate * sub)
    n_sys = par.shape[0]
    # lanes per call: at most `chunk`, and few enough that the records stay within _RECORD_ELEMENTS
    per_chunk = max(1, min(chunk, _RECORD_ELEMENTS // (3 * n_record)) // n_ens)
    if per_chunk > _BLOCK:  # whole blocks of systems per call, so no call ends in a short block
        per_chunk -= per_chunk % _BLOCK
    bound = DIVERGENCE_FACTOR * max(float(np.max(np.abs(y))), 1e-12)
    psd = np.empty((n_sys, n_ens, f.size, 3))
    n_out = 3 if aw_weighting is None else 4
    rms = np.empty((n_out, n_sys, n_ens))
    off = np.empty((n_sys, n_ens))
    if diverged not in ("raise", "nan"):
        raise ValueError(f"simulate: diverged must be 'raise' or 'nan', got {diverged!r}")
    for start in range(0, n_sys, per_chunk):
        rows = slice(start, min(n_sys, start + per_chunk))
        out, off_count, unbounded = _integrate(par[rows], veh, road, vel, h, sub, first, code, bool(switching), 3,
                                               n_record, engine, bound)
        n = out.shape[0] // n_ens
        if diverged == "raise" and unbounded.any():
            # integrate the first such lane again from t = 0 to find where it first left the bound
            lane = int(np.flatnonzero(unbounded)[0])
            s, e = start + lane // n_ens, lane % n_ens
            whole, _, _ = _integrate(par[s:s + 1], veh, road[e:e + 1], vel[e:e + 1], h, sub, 0, code,
                                     bool(switching), 3, nt, engine, np.inf)
            sample = (_first_unbounded(whole, bound) or (0, first + _first_unbounded(out, bound)[1]))[1]
            index = tuple(int(i) for i in np.unravel_index(s, law.batch_shape)) if law.batch_shape else ()
            raise _diverged(law, index, e + 1, whole[0], sample, bound, sample_rate, sub)
        # diverged == "nan": a law diverging on any ensemble gets NaN metrics, the others are analysed as usual
        lost = np.repeat(unbounded.reshape(n, n_ens).any(axis=1), n_ens)
        records = np.where(unbounded[:, None, None], 0.0, out) if lost.any() else out
        parts, chunk_psd = _spectral_in_threads(records, sample_rate, band, aw_weighting)
        if lost.any():
            parts, chunk_psd = [np.where(lost, np.nan, a) for a in parts], np.where(lost[:, None, None], np.nan, chunk_psd)
        psd[rows] = chunk_psd.reshape(n, n_ens, f.size, 3)
        rms[:, rows] = np.reshape(parts, (n_out, n, n_ens))
        off[rows] = off_count.reshape(n, n_ens) / n_record
    shape = law.batch_shape

    def mean(a):
        return np.mean(a, axis=-1).reshape(shape)

    def spread(a):
        return (np.std(a, axis=-1, ddof=1) / np.mean(a, axis=-1)).reshape(shape) if n_ens > 1 else 0.0 * mean(a)

    parts = tuple(rms)
    return SimulationResult(
        metrics=Metrics(*(mean(a) for a in parts)),
        spread=Metrics(*(spread(a) for a in parts)),
        ensemble=Metrics(*(a.reshape(shape + (n_ens,)) for a in parts)),
        off_fraction=mean(off),
        psd=np.mean(psd, axis=1).reshape(shape + (f.size, 3)),
        f=f,
    )


@dataclass(frozen=True)
class History:
    """Time histories of one or more simulations (shape (..., n_ensembles, nt)).

    Attributes
    ----------
    t : ndarray, shape (nt,)
    road, body_acceleration, tyre_load, sws, demanded, delivered : ndarray
        Road x0 (m), body acceleration (m/s^2), dynamic tyre load (N), x1 - x2 (m),
        S.A.F. demanded by the law and force delivered by the damper (N).
    on : ndarray
        1 while the sign condition holds (damper on), else 0.
    """

    t: np.ndarray
    road: np.ndarray
    body_acceleration: np.ndarray
    tyre_load: np.ndarray
    sws: np.ndarray
    demanded: np.ndarray
    delivered: np.ndarray
    on: np.ndarray


def simulate_history(vehicle: QuarterCar, law: SemiActiveLaw, profiles: npt.ArrayLike, sample_rate: float, *,
                     lag: str, time_constant: float, substeps: int, transient: float, switching: bool = True,
                     engine: str = "numba") -> History:
    """Full time histories at the sample times (for figures such as 6.7-6.11).

    Parameters are as for :func:`simulate` (``transient`` only fixes the period tried
    by :func:`refine_road`, so the road is the one :func:`simulate` sees); the whole
    record from t = 0 is returned.

    Parameters
    ----------
    vehicle : QuarterCar
    law : SemiActiveLaw
        A batch of laws (any batch shape).
    profiles : array_like, shape (n_ensembles, nt)
        Road displacements (m) sampled at ``sample_rate`` from t = 0 (eq 3.3 profiles).
    sample_rate : float
        Hz.
    lag : str
        Placement of the switching lag, one of :data:`LAGS` (config ``semiactive.lag``).
    time_constant : float
        Lag time constant, s (config ``semiactive.time_constant``).
    substeps : int
        Runge-Kutta steps per sample interval (config ``semiactive.substeps``).
    transient : float
        Seconds :func:`simulate` would discard (config ``semiactive.transient``); here it only fixes the
        period of the refined road.
    switching : bool, optional
        False keeps the damper always on.
    engine : {'numba', 'numpy'}, optional
        The compiled kernel, or the same step code on numpy arrays.

    Returns
    -------
    History
    """
    code, y, par, veh, sub = _prepare(vehicle, law, profiles, sample_rate, lag, time_constant, substeps)
    n_ens, nt = y.shape
    road, vel = _refined_road(y, sample_rate, 2 * sub, nt - int(round(transient * sample_rate)))
    out, _, _ = _integrate(par, veh, road, vel, 1.0 / (sample_rate * sub), sub, 0, code, bool(switching), 7, nt,
                           engine, np.inf)
    out = out.reshape(law.batch_shape + (n_ens, 7, nt))
    acc, tyre, sws, demanded, delivered, on, x0 = (out[..., i, :] for i in range(7))
    return History(t=np.arange(nt) / sample_rate, road=x0, body_acceleration=acc, tyre_load=tyre, sws=sws,
                   demanded=demanded, delivered=delivered, on=on)


def law_structure(vehicle: QuarterCar, family: str, profiles: npt.ArrayLike, sample_rate: float,
                  **simulation: Any) -> Callable:
    """A batch evaluator of a law family's gains for the design searches of :mod:`qsusp.search`.

    Parameters
    ----------
    vehicle : QuarterCar
    family : str
        One of :data:`FAMILIES`.
    profiles : array_like, shape (n_ensembles, nt)
    sample_rate : float
    **simulation
        Passed to :func:`simulate` (lag, time_constant, substeps, transient, band).

    Returns
    -------
    callable
        Gains X (n, 4) -> ensemble-mean Metrics of shape (n,), NaN for laws whose simulation
        diverges (see :func:`simulate`). All n laws and every ensemble are simulated in one call.
    """
    def structure(X):
        return simulate(vehicle, semiactive_law(X, family), profiles, sample_rate, diverged="nan",
                        **simulation).metrics

    return structure


#: The config keys of the ``semiactive`` section that fix a simulation (:func:`simulation_settings`).
SIMULATION_KEYS = ("lag", "time_constant", "substeps", "transient")


def simulation_settings(section: Mapping, band: Band) -> dict:
    """The keywords of :func:`simulate` that fix a study's simulations, from the config, built once.

    Parameters
    ----------
    section : mapping
        The config's ``semiactive`` section (at least :data:`SIMULATION_KEYS`).
    band : Band
        The analysis band.

    Returns
    -------
    dict
        ``lag, time_constant, substeps, transient, band``.
    """
    return {**{key: section[key] for key in SIMULATION_KEYS}, "band": band}
