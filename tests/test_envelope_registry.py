"""The registered types beyond the thesis in the envelope: the evaluator's feed-forward through stacks and the modal
response, speed-dependent preview laws (a sensor a fixed distance ahead), and the systems built from the registry."""

import numpy as np
import pandas as pd
import pytest

from qsusp import Band, QuarterCar, Road
from qsusp import envelope as env
from qsusp.linear import evaluate, frequency_response, reshape_batch, stack_models
from qsusp.preview import preview_law, preview_model
from qsusp.systems import build_model

CAR = QuarterCar(250.0, 50.0, 160000.0, 0.0, name="test car")
LINES = np.geomspace(0.1, 40.0, 120)


def _preview(q1, q2, taus):
    return preview_model(CAR, [preview_law(CAR, q1, q2, t) for t in taus])


def test_stack_keeps_each_models_feedforward_and_leaves_the_others_unchanged():
    passive = build_model("passive", CAR, ks=12000.0, cs=1100.0)
    strut = build_model("inerter_damper_series_k2b", CAR, ks=8000.0, cs=1200.0, b_kg=40.0, k2=3e5)
    preview = _preview(5e8, 4e7, [0.05, 0.2])
    stacked = stack_models([passive, preview, strut])
    h = frequency_response(stacked, LINES)
    # the models without a feed-forward respond bit for bit as in a stack without the preview (zero force added)
    without = frequency_response(stack_models([passive, strut]), LINES)
    assert np.array_equal(h[0], without[0]) and np.array_equal(h[3], without[1])
    assert np.allclose(h[0], frequency_response(passive, LINES), rtol=1e-12, atol=0.0)
    assert np.allclose(h[1:3], frequency_response(preview, LINES), rtol=1e-12, atol=0.0)
    # the preview's feed-forward matters: without it the response is the feedback law's alone
    assert not np.allclose(h[1], frequency_response(stack_models([passive, _preview(5e8, 4e7, [0.0])]), LINES)[1])


def test_modal_response_carries_the_feedforward():
    preview = reshape_batch(_preview(1e9, 2e8, [0.0, 0.1, 0.3, 0.5]), (2, 2))
    solve = frequency_response(preview, LINES)
    modal = frequency_response(preview, LINES, method="modal")
    assert solve.shape == (2, 2, LINES.size, 3)
    assert np.max(np.abs(modal - solve)) <= 1e-9 * np.max(np.abs(solve))


def test_registry_preview_model_keeps_the_broadcast_shape():
    model = build_model("preview", CAR, q1=np.array([[1e9], [5e8]]), q2=np.array([[2e8], [4e7]]),
                        preview_s=np.array([[0.05, 0.1, 0.2]]))
    assert model.batch_shape == (2, 3)
    h = frequency_response(model, LINES)
    assert np.allclose(h[1, 2], frequency_response(_preview(5e8, 4e7, [0.2]), LINES)[0], rtol=1e-12, atol=0.0)


def _tables():
    inerter = pd.DataFrame([
        {"layout": "damper_series_k2b", "group": "c", "no": 2, "ks": 5000.0, "cs": 1187.7, "b_kg": 0.5, "k2": 3.1e5,
         "targets_met": True},
        {"layout": "damper_series_k2b", "group": "c", "no": 1, "ks": 5000.0, "cs": 1197.0, "b_kg": 0.04, "k2": 1.7e5,
         "targets_met": True},
        {"layout": "parallel", "group": "c", "no": 2, "ks": 6465.0, "cs": 1158.6, "b_kg": 20.0, "k2": np.nan,
         "targets_met": True},
        {"layout": "series", "group": "c", "no": 2, "ks": 16000.0, "cs": 1700.0, "b_kg": 300.0, "k2": np.nan,
         "targets_met": False},
    ])
    preview = pd.DataFrame([{"preview_s": tau, "group": "c", "no": 2, "q1": q1, "q2": q2, "targets_met": True}
                            for tau, q1, q2 in ((0.05, 1.0e9, 2.4e8), (0.1, 5.3e8, 4.0e7))])
    return {"inerter_best": inerter, "preview_best": preview}


GRIDS = {"gamma": np.array([0.2, 0.4, 0.8]), "q1": np.array([1e8, 1e9]), "q2": np.array([1e7, 1e8])}
SPEEDS = (10.0, 20.0, 40.0)


def test_registry_systems_are_the_registered_types_designs_of_the_row():
    systems = env.registry_systems(_tables(), CAR, ("c", 2), GRIDS, SPEEDS, 2.0, 20.0)
    names = [s.name for s in systems]
    # the layouts whose row met its targets, and the preview law designed for 2 m / 20 m/s = 0.1 s
    assert len(names) == 3 and sum("preview" in n for n in names) == 1 and not any("(cs - b)" in n for n in names)
    strut = next(s for s in systems if "k2" in s.name)
    assert strut.speeds == () and strut.candidates.batch_shape == (4,) and strut.labels[0].startswith("ks=5000")
    # candidate 0 is the fixed design; the others retune the damper only
    assert np.array_equal(frequency_response(strut.candidates, LINES)[0], frequency_response(strut.fixed, LINES))
    preview = next(s for s in systems if "preview" in s.name)
    assert preview.speeds == SPEEDS and preview.fixed.batch_shape == (3,) and preview.candidates.batch_shape == (3, 3)
    # the law at each speed has the sensor's preview d / U, with the fixed weights
    for j, u in enumerate(SPEEDS):
        expected = frequency_response(_preview(5.3e8, 4.0e7, [2.0 / u]), LINES)[0]
        assert np.allclose(frequency_response(preview.fixed, LINES)[j], expected, rtol=1e-12, atol=0.0)


def test_speed_dependent_system_is_evaluated_with_each_speeds_design():
    systems = env.registry_systems(_tables(), CAR, ("c", 2), GRIDS, SPEEDS, 2.0, 20.0)
    roads, names = env.envelope_roads(["B", "D"], SPEEDS, None, 2.0)
    fixed = env.linear_fixed(systems, roads, LINES)
    k = next(i for i, s in enumerate(systems) if s.speeds)
    for j, u in enumerate(SPEEDS):
        alone = evaluate(_preview(5.3e8, 4.0e7, [2.0 / u]), Road(roads.roughness[:, j], 2.0, u), LINES)
        assert np.allclose(fixed.rcp[k][:, j], alone.rcp[0], rtol=1e-12, atol=0.0)
    # the speed-independent systems in the same stack are as evaluated alone
    i = next(i for i, s in enumerate(systems) if not s.speeds)
    assert np.allclose(fixed.rcp[i], env.linear_fixed([systems[i]], roads, LINES).rcp[0], rtol=1e-12, atol=0.0)
    candidates = env.candidate_metrics(systems[k], roads, LINES)
    assert candidates["rcp"].shape == (1 + GRIDS["q1"].size,) + roads.batch_shape
    assert np.allclose(candidates["rcp"][0], fixed.rcp[k], rtol=1e-9, atol=0.0)
    # a condition at a speed the system has no design for is refused, naming the speeds
    with pytest.raises(ValueError, match="no design for the speed"):
        env.linear_fixed([systems[k]], Road(5e-6, 2.0, 30.0), LINES)


def test_preview_distance_between_designs_takes_the_nearest_designs_weights_and_says_so():
    exact = env.registry_systems(_tables(), CAR, ("c", 2), GRIDS, SPEEDS, 2.0, 20.0)
    near = env.registry_systems(_tables(), CAR, ("c", 2), GRIDS, SPEEDS, 2.4, 20.0)  # 0.12 s: the 0.1 s design
    p_exact, p_near = (next(s for s in systems if s.speeds) for systems in (exact, near))
    assert "nearest" not in p_exact.adapts and "weights of the 0.1 s design" in p_near.adapts
    assert p_near.labels[0] == p_exact.labels[0]  # the same weights
    # with the sensor further ahead, each speed's law has the longer preview (and a different response)
    assert not np.allclose(frequency_response(p_near.fixed, LINES), frequency_response(p_exact.fixed, LINES))
