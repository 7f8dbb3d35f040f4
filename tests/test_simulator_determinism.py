"""The semi-active simulator's bytes depend on its inputs only: not on numba's thread count, not on which
other systems share the batch (a lane's place in a vectorised block), not on the engine (numba or numpy)."""

import numba
import numpy as np
import pytest

from qsusp import Band, bench
from qsusp import semiactive as sa

# the simulator's time constant of config.yaml (section semiactive); a short record (1 s analysed after 0.5 s, on
# the 1 Hz lines of its own band) instead of the study's 4 s after 2 s: the claims are about bytes, step by step,
# so every sample of a record is a check, and its 768 samples of 512 Hz hold 30-50 switchings per lane
SETTINGS = dict(time_constant=9.764e-3, transient=0.5)
BAND = Band(1.0, 15.0, 1.0)
DURATION_S = 1.5
FS = bench.SAMPLE_RATE


@pytest.fixture(scope="module")
def case():
    f = bench.BAND.frequencies  # the road's lines of the benchmark (0.25-15 Hz), so the profiles are as rough
    t = np.arange(int(round(DURATION_S * FS))) / FS
    profiles = bench.sine_sum_profiles(t, f, bench.ROAD.psd(f), bench.BAND.df, bench.random_phases(5, f.size, 3))
    # 110 laws x 5 profiles: more lanes than _SERIAL_BELOW, so the parallel kernel runs, in several blocks
    return profiles, bench._laws(bench.VEHICLE, 110, 3)


def _arrays(result):
    return [result.ensemble.rcp, result.ensemble.dtl, result.ensemble.sws, result.off_fraction, result.psd]


def _assert_identical(a, b):
    for x, y in zip(_arrays(a), _arrays(b)):
        assert x.dtype == y.dtype and x.shape == y.shape
        assert x.tobytes() == y.tobytes()


@pytest.fixture
def threads():
    before = numba.get_num_threads()
    yield
    numba.set_num_threads(before)


@pytest.mark.skipif(numba.config.NUMBA_NUM_THREADS < 2, reason="numba has fewer than 2 threads here")
@pytest.mark.parametrize("lag", ["gate", "force"])
def test_simulate_bitwise_identical_for_one_and_two_threads(case, threads, lag):
    profiles, law = case
    assert law.saf.shape[0] * profiles.shape[0] >= sa._SERIAL_BELOW
    runs = []
    for n in (1, 2):
        numba.set_num_threads(n)
        runs.append(sa.simulate(bench.VEHICLE, law, profiles, FS, band=BAND, lag=lag, substeps=1, **SETTINGS))
    _assert_identical(*runs)


def test_a_lane_does_not_depend_on_its_batch(case):
    """Systems 3..9 alone (the serial kernel, a short block) give the bytes they give inside the full batch."""
    profiles, law = case
    rows = np.arange(3, 10)
    full = sa.simulate(bench.VEHICLE, law, profiles, FS, band=BAND, lag="gate", substeps=1, **SETTINGS)
    alone = sa.simulate(bench.VEHICLE, bench._subset(law, rows), profiles, FS, band=BAND, lag="gate", substeps=1,
                        **SETTINGS)
    for x, y in zip(_arrays(full), _arrays(alone)):
        assert x[rows].tobytes() == y.tobytes()


@pytest.mark.parametrize("lag", sa.LAGS)
@pytest.mark.parametrize("switching", [True, False])
def test_numba_lanes_are_the_numpy_lanes_bitwise(case, lag, switching):
    """No fastmath: the compiled, vectorised step rounds exactly as numpy's element-wise operations."""
    profiles, law = case
    small = bench._subset(law, np.arange(2))
    options = dict(band=BAND, lag=lag, switching=switching, substeps=2, **SETTINGS)
    _assert_identical(sa.simulate(bench.VEHICLE, small, profiles[:2], FS, engine="numba", **options),
                      sa.simulate(bench.VEHICLE, small, profiles[:2], FS, engine="numpy", **options))
    history = [sa.simulate_history(bench.VEHICLE, small, profiles[:1], FS, lag=lag, engine=engine, substeps=2,
                                   **SETTINGS)
               for engine in ("numba", "numpy")]
    for name in ("body_acceleration", "tyre_load", "sws", "demanded", "delivered", "on"):
        assert getattr(history[0], name).tobytes() == getattr(history[1], name).tobytes()
