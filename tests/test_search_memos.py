"""What a design search repeats is computed once: the simulator's refined road for the same profiles, the full-state
law's stabilisability test for the same plant; the results are the bytes of a fresh computation."""

import numpy as np
import pytest
from test_simulator_kernel import BAND, FS, SETTINGS, _profiles

from qsusp import bench, optimal
from qsusp import semiactive as sa
from qsusp.errors import UnstableSystemError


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


def test_a_plant_is_tested_for_stabilisability_once(monkeypatch):
    """Laws of one plant with other weights test (A, B) once and give the laws of a fresh test; another plant is
    tested anew, and an unstabilisable one is refused every time."""
    A = np.array([[0.0, 1.0], [-4.0, -0.4]])
    B = np.array([[0.0], [1.0]])
    optimal._PLANT_MODES.clear()
    fresh = [optimal.full_state_law(A, B, np.diag([q, 1.0]), 1.0) for q in (1.0, 10.0)]
    calls = []
    test = optimal._pbh_deficient_modes
    monkeypatch.setattr(optimal, "_pbh_deficient_modes", lambda *args: calls.append(args) or test(*args))
    optimal._PLANT_MODES.clear()
    again = [optimal.full_state_law(A, B, np.diag([q, 1.0]), 1.0) for q in (1.0, 10.0)]
    stabilisability = [c for c in calls if c[0] is A or np.array_equal(c[0], A)]
    assert len(stabilisability) == 1
    for a, b in zip(fresh, again):
        assert a.F.tobytes() == b.F.tobytes() and a.P.tobytes() == b.P.tobytes()
    unstable = np.array([[1.0, 0.0], [0.0, -1.0]])  # the unstable mode x1 is not moved by u
    for _ in range(2):
        with pytest.raises(UnstableSystemError, match="not stabilisable"):
            optimal.full_state_law(unstable, B, np.eye(2), 1.0)


def test_a_large_road_is_not_kept(monkeypatch):
    """A road whose refinement exceeds _REFINED_MAX_BYTES (the envelope's long profiles) is refined for its
    simulation and not kept, so the memo never raises a job's peak memory by more than a small road."""
    monkeypatch.setattr(sa, "_REFINED_MAX_BYTES", 1000)
    sa._REFINED.clear()
    sa.simulate(bench.VEHICLE, bench._laws(bench.VEHICLE, 1, 8), _profiles(), FS, band=BAND, **SETTINGS)
    assert sa._REFINED == {}
