"""Benchmark of the batch semi-active simulator: ``python -m qsusp.bench --json``.

Measures, in one run and on the same model (eq 6.1 with a full-state semi-active law of
eq 6.2, the configured lag, the thesis's five 6 s road profiles at 512 Hz):

* the batch simulator (``qsusp.semiactive.simulate``: many systems x 5 ensembles in one
  compiled fixed-step call, spectral analysis included), in six-second simulations per second;
* the same simulations one at a time with ``scipy.integrate.solve_ivp`` (RK45, dense output at
  the samples, the same spectral analysis), at the loosest tolerance whose r.m.s. error against a
  fine-step reference is no larger than the batch simulator's;
* the numpy lane-vectorised path of the same simulator code (what numba buys);
* the distance to the machine's limit: the floating-point operations of one simulation, counted by running
  the simulator's own step code on counting arrays, times the batch rate, beside the peak of a vectorised
  fused multiply-add loop measured in the same run on every numba thread.

Timings are wall-clock, and CPU time beside them (every thread's; the steadier ratio on a shared machine);
each batch figure is the best of ``repeats`` runs after a warm-up.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import argparse
import os
import sys
import time
from collections.abc import Sequence

import numba
import numpy as np
from scipy.integrate import solve_ivp

from . import semiactive as sa
from .bench_pipeline import print_result
from .linear import Band
from .optimal import quarter_car_full_state
from .road import Road, random_phases, sine_sum_profiles
from .vehicle import QuarterCar

if TYPE_CHECKING:
    from .linear import Metrics
    from .semiactive import SemiActiveLaw

__all__ = ["benchmark", "solve_ivp_simulation", "flops_per_step", "measured_peak_flops", "main"]

# The benchmark's fixed case: the thesis's car, road (B1 = 3.14e-6, n1 = 2.5, U = 20 m/s), band and profiles.
SAMPLE_RATE = 512.0
DURATION = 6.0
N_PROFILES = 5
TRANSIENT = 2.0  # s dropped before the analysed window, as the thesis config
VEHICLE = QuarterCar(250.0, 50.0, 120000.0)
ROAD = Road(3.14e-6, 2.5, 20.0)
BAND = Band(0.25, 15.0, 0.25)


def _laws(vehicle, n_systems, seed):
    """Full-state optimal laws for log-uniform weights spanning Table 6.1's designs."""
    rng = np.random.default_rng(seed)
    n_unique = min(n_systems, 32)
    q1 = np.exp(rng.uniform(np.log(1e8), np.log(6e9), n_unique))
    q2 = np.exp(rng.uniform(np.log(4e6), np.log(2e9), n_unique))
    gains = np.array([quarter_car_full_state(vehicle, a, b, 1.0).gains for a, b in zip(q1, q2)])  # gains: any V
    return sa.semiactive_law(gains[np.arange(n_systems) % n_unique], "full_state", name="benchmark law")


def _subset(law, rows):
    return sa.SemiActiveLaw(law.spring[rows], law.damper[rows], law.saf[rows], law.name)


def solve_ivp_simulation(vehicle: QuarterCar, law: SemiActiveLaw, index: int, lines: tuple, sample_rate: float,
                         n_samples: int, rtol: float, lag: str = "gate", time_constant: float = sa.LAG_TIME_CONSTANT,
                         transient: float = 2.0, band: Band = BAND) -> Metrics:
    """One semi-active simulation by scipy's RK45 (the one-at-a-time baseline).

    Parameters
    ----------
    vehicle : QuarterCar
    law : SemiActiveLaw
    index : int
        Which law of the batch.
    lines : tuple (f, amplitude, phase)
        The road's sine lines (eq 3.3), so the integrator sees the road at any time.
    sample_rate : float
    n_samples : int
        Samples of the whole record from t = 0.
    rtol : float
        Relative tolerance (absolute tolerances scale with it).
    lag, time_constant, transient, band
        As in :func:`qsusp.semiactive.simulate`.

    Returns
    -------
    Metrics
        Of the analysed window.
    """
    f, amplitude, phase = lines
    omega = 2.0 * np.pi * f
    par = np.concatenate([[np.ravel(law.spring)[index], np.ravel(law.damper)[index]],
                          np.reshape(law.saf, (-1, 5))[index]])
    p = tuple(par) + (1.0 / vehicle.wheel_mass, 1.0 / vehicle.body_mass, vehicle.tyre_stiffness,
                      vehicle.tyre_damping, 1.0 / time_constant)
    code = sa.LAGS.index(lag)

    def road(t):
        angle = np.multiply.outer(t, omega) + phase
        return np.sin(angle) @ amplitude, np.cos(angle) @ (amplitude * omega)

    def rhs(t, z):
        x0, x0d = road(t)
        return sa._rhs(z[0], z[1], z[2], z[3], z[4], x0, x0d, p, code, True)[:5]

    t = np.arange(n_samples) / sample_rate
    scale = np.array([0.01, 0.01, 0.1, 0.1, 1.0 if lag == "gate" else 1000.0])
    sol = solve_ivp(rhs, (0.0, t[-1]), np.zeros(5), method="RK45", t_eval=t, rtol=rtol, atol=rtol * scale)
    if not sol.success:
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    first = int(round(transient * sample_rate))
    x1, x2, v1, v2, w = sol.y[:, first:]
    x0, x0d = road(t[first:])
    d = sa._rhs(x1, x2, v1, v2, w, x0, x0d, p, code, True)
    records = np.stack([d[3], vehicle.tyre_stiffness * (x0 - x1) + vehicle.tyre_damping * (x0d - v1), x1 - x2])
    return sa.spectral_metrics(records, sample_rate, band)[0]


class _CountingArray(np.ndarray):
    """An array that adds to ``flops`` one per element of every arithmetic ufunc it takes part in."""

    flops = 0
    _ARITHMETIC = {np.add, np.subtract, np.multiply, np.divide, np.negative}

    def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):
        plain = [x.view(np.ndarray) if isinstance(x, _CountingArray) else x for x in inputs]
        if "out" in kwargs:
            kwargs["out"] = tuple(x.view(np.ndarray) if isinstance(x, _CountingArray) else x for x in kwargs["out"])
        result = getattr(ufunc, method)(*plain, **kwargs)
        if ufunc in self._ARITHMETIC and method == "__call__":
            _CountingArray.flops += int(np.size(result))
        return result.view(_CountingArray) if isinstance(result, np.ndarray) else result


def flops_per_step(vehicle: QuarterCar, law: sa.SemiActiveLaw, lag: str, switching: bool = True,
                   n_steps: int = 16) -> float:
    """Floating-point operations of one Runge-Kutta step of one lane, sample recording included.

    The simulator's numpy engine runs the same step code as the compiled kernel (``_rhs``, ``_rk4_from``,
    ``_channels``); run on one lane of arrays that count their arithmetic, it counts the kernel's operations
    per lane and step (lane-invariant scalars such as h / 2 are computed once, as the compiled loop hoists
    them; comparisons and selects are not counted).

    Parameters
    ----------
    vehicle : QuarterCar
        The car the step integrates.
    law : SemiActiveLaw
        The semi-active law whose force the step evaluates.
    lag : str
        The damper's lag model, one of :data:`qsusp.semiactive.LAGS`.
    switching : bool
        Whether the damper switches (the semi-active law) or always acts (the always-on law).
    n_steps : int
        Steps of the shorter of the two counted runs (their difference cancels the set-up's operations).

    Returns
    -------
    float
        Floating-point operations per step and lane.
    """
    code, _, par, veh, _ = sa._prepare(vehicle, law, np.zeros((1, 4)), SAMPLE_RATE, lag, sa.LAG_TIME_CONSTANT, 1)

    def count(steps):
        road = np.zeros((2 * steps + 1, 1)).view(_CountingArray)
        _CountingArray.flops = 0
        sa._lane(par[:1].T.view(_CountingArray), veh, road, road, 1.0 / SAMPLE_RATE, 1, 0, code, switching,
                 np.empty((3, steps + 1, 1)), np.zeros(1).view(_CountingArray))
        return _CountingArray.flops

    return (count(2 * n_steps) - count(n_steps)) / n_steps  # the difference leaves out the set-up


@numba.njit(fastmath=True, parallel=True, cache=True)  # compiled once per machine, not per benchmark run (2.3 s)
def _fma_loop(n_repeats, a, b, n_threads):
    """x <- a x + b on 64 doubles in L1 per thread, n_repeats times: vectorised fused multiply-adds.

    (``n_threads`` is an argument: a call of ``numba.get_num_threads`` inside would make the function uncachable.)
    """
    total = np.zeros(n_threads)
    for t in numba.prange(n_threads):
        x = np.empty(64)
        for i in range(64):
            x[i] = 1.0 + 1e-3 * i + t
        for _ in range(n_repeats):
            for i in range(64):
                x[i] = x[i] * a + b
        total[t] = x.sum()
    return total


def measured_peak_flops(n_repeats: int = 2_000_000, repeats: int = 3) -> float:
    """Floating-point operations per second of a vectorised FMA loop on all numba threads (best of ``repeats``).

    A measured figure for this machine in this run (shared cores lower it as much as the simulator's rate),
    not a datasheet peak.

    Parameters
    ----------
    n_repeats : int
        Passes of the loop over its 64 doubles per thread (two operations per element and pass).
    repeats : int
        Timed runs; the fastest counts.

    Returns
    -------
    float
        Operations per second (FLOP/s), all threads together.
    """
    n_threads = numba.get_num_threads()
    _fma_loop(10, 0.999, 1e-3, n_threads)
    seconds = _best_time(lambda: _fma_loop(n_repeats, 0.999999, 1e-6, n_threads), repeats)
    return 2.0 * 64 * n_repeats * n_threads / seconds


def _max_error(metrics, reference):
    return max(float(np.max(np.abs(np.asarray(a) / np.asarray(b) - 1.0)))
               for a, b in zip((metrics.rcp, metrics.dtl, metrics.sws), (reference.rcp, reference.dtl, reference.sws)))


def _best_time(run, repeats, clock=time.perf_counter):
    best = np.inf
    for _ in range(repeats):
        start = clock()
        run()
        best = min(best, clock() - start)
    return best


def benchmark(n_systems: int = 1000, n_baseline: int = 3, repeats: int = 3,
              rtols: Sequence[float] = (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8), n_numpy: int = 100, lag: str = "gate",
              substeps: int = 1, seed: int = 1) -> dict:
    """Run the benchmark and return its figures as a dict.

    Parameters
    ----------
    n_systems : int
        Laws in the batch (each simulated on the 5 profiles).
    n_baseline : int
        Simulations run one at a time by solve_ivp per tolerance tried.
    repeats : int
        Best-of repeats of the batch timing.
    rtols : sequence of float
        Tolerances tried for solve_ivp, loosest first; the first as accurate as the batch wins.
    n_numpy : int
        Laws of the numpy-lane timing (0 to skip).
    lag : str
    substeps : int
        Runge-Kutta steps per sample of the batch simulator.
    seed : int

    Returns
    -------
    dict
    """
    vehicle, road, band = VEHICLE, ROAD, BAND
    f = band.frequencies
    n_samples = int(round(DURATION * SAMPLE_RATE))
    t = np.arange(n_samples) / SAMPLE_RATE
    phases = random_phases(N_PROFILES, f.size, seed)
    profiles = sine_sum_profiles(t, f, road.psd(f), band.df, phases)
    law = _laws(vehicle, n_systems, seed)
    options = dict(lag=lag, time_constant=sa.LAG_TIME_CONSTANT, substeps=substeps, transient=TRANSIENT, band=band)

    sa.simulate(vehicle, _subset(law, [0]), profiles, SAMPLE_RATE, **options)  # compile/load outside the timing
    batch_seconds = _best_time(lambda: sa.simulate(vehicle, law, profiles, SAMPLE_RATE, **options), repeats)
    # CPU seconds (every thread's) as well: on a shared machine the ratio of CPU times is the steadier figure
    batch_cpu_seconds = _best_time(lambda: sa.simulate(vehicle, law, profiles, SAMPLE_RATE, **options), repeats,
                                   time.process_time)
    batch_sims = n_systems * N_PROFILES

    # accuracy of the batch scheme and of solve_ivp, against a fine-step reference, on the same sims
    pick = np.arange(n_baseline) % n_systems
    sub_law = _subset(law, pick)
    profile_of = np.arange(n_baseline) % N_PROFILES
    reference = sa.simulate(vehicle, sub_law, profiles, SAMPLE_RATE, **{**options, "substeps": 32}).ensemble
    batch = sa.simulate(vehicle, sub_law, profiles, SAMPLE_RATE, **options).ensemble
    rows = np.arange(n_baseline)

    def picked(m):
        return type(m)(m.rcp[rows, profile_of], m.dtl[rows, profile_of], m.sws[rows, profile_of])

    reference, batch_error = picked(reference), _max_error(picked(batch), picked(reference))
    amplitude = np.sqrt(2.0 * road.psd(f) * band.df)
    baseline = None
    for rtol in rtols:
        start, cpu_start = time.perf_counter(), time.process_time()
        results = [solve_ivp_simulation(vehicle, sub_law, k, (f, amplitude, phases[profile_of[k]]), SAMPLE_RATE,
                                        n_samples, rtol, lag=lag) for k in range(n_baseline)]
        seconds, cpu_seconds = time.perf_counter() - start, time.process_time() - cpu_start
        metrics = type(reference)(*(np.array([getattr(r, c) for r in results]) for c in ("rcp", "dtl", "sws")))
        baseline = {"rtol": rtol, "seconds": seconds, "cpu_seconds": cpu_seconds,
                    "error": _max_error(metrics, reference)}
        if baseline["error"] <= batch_error:
            break

    numpy_rate = None
    if n_numpy:
        small = _subset(law, np.arange(min(n_numpy, n_systems)))
        numpy_seconds = _best_time(lambda: sa.simulate(vehicle, small, profiles, SAMPLE_RATE, engine="numpy",
                                                       **options), 1)
        numpy_rate = small.saf.shape[0] * N_PROFILES / numpy_seconds

    semiactive_rate = batch_sims / batch_seconds
    baseline_rate = n_baseline / baseline["seconds"]
    # the kernel takes (n_samples - 1) * substeps steps and one more from the last sample (discarded)
    flops_per_simulation = flops_per_step(vehicle, _subset(law, [0]), lag) * ((n_samples - 1) * substeps + 1)
    peak = measured_peak_flops()
    return {
        "semiactive_sims_per_s": semiactive_rate,
        "baseline_sims_per_s": baseline_rate,
        "semiactive_speedup_vs_solve_ivp": semiactive_rate / baseline_rate,
        "batch_sims": batch_sims,
        "batch_seconds": batch_seconds,
        "batch_cpu_seconds": batch_cpu_seconds,
        "semiactive_speedup_vs_solve_ivp_cpu": (batch_sims / batch_cpu_seconds)
        / (n_baseline / baseline["cpu_seconds"]),
        "batch_max_rel_error": batch_error,
        "baseline_method": "scipy.integrate.solve_ivp RK45, one simulation at a time",
        "baseline_rtol": baseline["rtol"],
        "baseline_max_rel_error": baseline["error"],
        "baseline_equal_accuracy": bool(baseline["error"] <= batch_error),
        "baseline_sims": n_baseline,
        "numpy_sims_per_s": numpy_rate,
        "numba_threads": numba.get_num_threads(),
        "cpu_count": os.cpu_count(),
        "lag": lag,
        "substeps": substeps,
        "step_s": 1.0 / (SAMPLE_RATE * substeps),
        "simulated_seconds": DURATION,
        "flops_per_simulation": flops_per_simulation,
        "semiactive_flops_per_s": flops_per_simulation * semiactive_rate,
        "peak_flops_per_s": peak,
        "fraction_of_peak": flops_per_simulation * semiactive_rate / peak,
    }


def main(argv: Sequence[str] | None = None) -> dict:
    """Command line: ``python -m qsusp.bench [--json] [--systems N] [--baseline N]``.

    ``--pipeline`` benchmarks the workflow instead (cold run, no-op rerun, restyled plot; see
    :mod:`qsusp.bench_pipeline`, whose options follow it).

    Parameters
    ----------
    argv : sequence of str, optional
        The command's arguments (``sys.argv[1:]`` when None).

    Returns
    -------
    dict
        The benchmark's figures (as :func:`benchmark` returns them, or the pipeline benchmark's).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    if "--pipeline" in argv:
        from .bench_pipeline import main as pipeline_main

        return pipeline_main([a for a in argv if a != "--pipeline"])
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON line")
    parser.add_argument("--systems", type=int, default=1000, help="laws in the batch (x 5 profiles)")
    parser.add_argument("--baseline", type=int, default=3, help="solve_ivp simulations per tolerance")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--lag", default="gate", choices=sa.LAGS)
    args = parser.parse_args(argv)
    result = benchmark(n_systems=args.systems, n_baseline=args.baseline, repeats=args.repeats, lag=args.lag)
    print_result(result, args.json)
    if not args.json:
        print(f"simulator: {result['semiactive_sims_per_s']:.0f} sims/s = {result['semiactive_speedup_vs_solve_ivp']:.0f}x "
              f"solve_ivp; {result['flops_per_simulation']:.3g} flops/sim -> "
              f"{result['semiactive_flops_per_s'] / 1e9:.2f} GFLOP/s of a measured {result['peak_flops_per_s'] / 1e9:.2f} "
              f"GFLOP/s FMA peak ({100 * result['fraction_of_peak']:.1f} %)")
    return result


if __name__ == "__main__":
    main()
