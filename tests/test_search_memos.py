"""What a design search repeats is computed once: the simulator's refined road for the same profiles; the results
are the bytes of a fresh computation (the full-state law's stabilisability memo: tests/test_optimal_pbh_memo.py)."""

import numpy as np
import pytest
from test_simulator_kernel import BAND, FS, SETTINGS, _profiles

from qsusp import bench
from qsusp import semiactive as sa


def test_a_search_refines_its_road_once(monkeypatch):
    """Simulations on the same profiles (a design search's calls) refine the road once and give the bytes of a
    fresh refinement; other profiles or another refinement are refined anew."""
    profiles = _profiles()
    law = bench._laws(bench.VEHICLE, 2, 8)
    sa._REFINED.clear()
    fresh = sa.simulate(bench.VEHICLE, law, profiles, FS, band=BAND, **SETTINGS)
    calls = []
    refine = sa.refine_road
    monkeypatch.setattr(sa, "refine_road", lambda *args, **kwargs: calls.append(args) or refine(*args, **kwargs))
    again = sa.simulate(bench.VEHICLE, law, profiles.copy(), FS, band=BAND, **SETTINGS)
    assert calls == []
    for a, b in zip((fresh.ensemble.rcp, fresh.ensemble.dtl, fresh.psd),
                    (again.ensemble.rcp, again.ensemble.dtl, again.psd)):
        assert a.tobytes() == b.tobytes()
    sa.simulate(bench.VEHICLE, law, profiles[:2], FS, band=BAND, **SETTINGS)
    sa.simulate(bench.VEHICLE, law, profiles, FS, band=BAND, **{**SETTINGS, "substeps": 2})
    assert len(calls) == 2


def test_a_large_road_is_not_kept(monkeypatch):
    """A road whose refinement exceeds _REFINED_MAX_BYTES (the envelope's long profiles) is refined for its
    simulation and not kept, so the memo never raises a job's peak memory by more than a small road."""
    monkeypatch.setattr(sa, "_REFINED_MAX_BYTES", 1000)
    sa._REFINED.clear()
    sa.simulate(bench.VEHICLE, bench._laws(bench.VEHICLE, 1, 8), _profiles(), FS, band=BAND, **SETTINGS)
    assert sa._REFINED == {}
