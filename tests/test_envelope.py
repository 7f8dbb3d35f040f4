import numpy as np
import pandas as pd
import pytest

from qsusp import Band, QuarterCar, Road, evaluate, three_mass, two_mass
from qsusp import envelope as env
from qsusp.linear import stack_models
from qsusp.road import iso_road, road_profiles
from qsusp.semiactive import semiactive_law, simulate
from qsusp.slowactive import slow_active
from qsusp.weighting import wk

CAR = QuarterCar(250.0, 50.0, 120000.0)


def test_travel_probability_is_the_gaussian_tail():
    assert env.travel_probability(0.025, 0.075) == pytest.approx(0.0026998, rel=1e-4)  # 3 sigma
    assert env.travel_probability(np.array([1.0, 2.0]), 1.0)[0] == pytest.approx(0.3173105, rel=1e-6)


def test_choose_adaptive_takes_least_rcp_within_the_limits_then_falls_back():
    # candidates x conditions
    rcp = np.array([[1.0, 1.0, 1.0], [0.8, 0.7, 0.9], [0.6, 0.5, 2.0]])
    sws = np.array([[0.02, 0.03, 0.05], [0.025, 0.02, 0.04], [0.03, 0.024, 0.045]])
    dtl = np.array([[100.0, 100.0, 100.0], [90.0, 120.0, 100.0], [95.0, 90.0, 100.0]])
    index, tier = env.choose_adaptive(rcp, sws, 0.025, dtl, dtl[0])
    # condition 0: candidate 2 is outside the working space -> 1; condition 1: candidate 1 spends DTL -> 2;
    # condition 2: nothing within 2.5 cm -> least SWS (candidate 1)
    assert index.tolist() == [1, 2, 1] and tier.tolist() == [0, 0, 2]
    index, tier = env.choose_adaptive(rcp, sws, 0.025)  # comfort only
    assert index.tolist() == [1, 2, 1]
    dtl_strict = np.array([[100.0, 100.0, 100.0], [190.0, 120.0, 100.0], [195.0, 190.0, 100.0]])
    index, tier = env.choose_adaptive(rcp, sws, 0.021, dtl_strict, dtl_strict[0] * 0.5)
    assert tier.tolist() == [1, 1, 2] and index.tolist() == [0, 1, 1]


def test_stack_models_pads_without_changing_any_output():
    band, road = Band(0.25, 15.0, 0.25), Road(3.14e-6, 2.5, 20.0)
    models = [two_mass(CAR, np.array([12000.0, 16000.0]), np.array([1000.0, 1200.0])),
              three_mass(CAR, 12000.0, 1000.0, 10.0, 5000.0, 60.0),
              slow_active(CAR, 6000.0, 980.0, np.array([-0.003, -0.010, 0.025, 0.036]), 4.0, 0.707)]
    stacked = stack_models(models)
    assert stacked.batch_shape == (4,) and stacked.n_states == max(m.n_states for m in models)
    m = evaluate(stacked, road, band)
    expected = np.concatenate([np.atleast_1d(evaluate(x, road, band).rcp) for x in models])
    assert m.rcp == pytest.approx(expected, rel=1e-12)


def test_linear_fixed_is_one_call_over_every_road_and_speed():
    roads, names = env.envelope_roads(["A", "C"], [10.0, 20.0, 30.0], Road(3.14e-6, 2.5, 20.0))
    assert names == ["A", "C", "thesis"] and roads.batch_shape == (3, 3)
    systems = [env.passive_system("p", CAR, 16000.0, 1200.0, [0.2, 0.4]),
               env.active_system("a", CAR, [22164, -4000, 1212, -1517], np.zeros((0, 4)), road_relative=True)]
    m = env.linear_fixed(systems, roads, Band(0.25, 15.0, 0.25))
    assert m.rcp.shape == (2, 3, 3)
    one = evaluate(two_mass(CAR, 16000.0, 1200.0), Road(3.14e-6, 2.5, 30.0), Band(0.25, 15.0, 0.25), aw_weighting=wk)
    assert m.rcp[0, 2, 2] == pytest.approx(one.rcp, rel=1e-12) and m.aw[0, 2, 2] == pytest.approx(one.aw, rel=1e-12)


def test_adaptive_passive_damping_never_worse_within_the_limit_and_stiffens_on_rough_roads():
    system = env.passive_system("p", CAR, 13000.0, 1000.0, np.geomspace(0.05, 2.0, 40))
    roads, _ = env.envelope_roads(["B", "E"], [20.0])
    cand = env.candidate_metrics(system, roads, Band(0.25, 15.0, 0.25))
    chosen, index, tier = env.adaptive_choice(cand, 0.025, hold_dtl=False)
    fixed = evaluate(system.fixed, roads, Band(0.25, 15.0, 0.25))
    smooth, rough = (0, 0), (1, 0)
    assert fixed.sws[smooth] < 0.025 and chosen["rcp"][smooth] <= fixed.rcp[smooth]
    assert fixed.sws[rough] > 0.025 and chosen["sws"][rough] <= 0.025
    assert system.candidates.batch_shape == (41,)


def test_best_rows_takes_the_c2_row_with_targets_met():
    met = pd.DataFrame({"group": ["c", "c", "b"], "no": [1, 2, 2], "k1": [1.0, 2.0, 3.0], "k2": [0.0] * 3,
                        "k3": [0.0] * 3, "k4": [0.0] * 3, "rcp": [1.0] * 3, "dtl_n": [800.0] * 3,
                        "sws_cm": [2.5] * 3, "targets_met": [True, True, True]})
    missed = met.assign(targets_met=[True, False, True])
    slow = met.assign(ks=[4000.0, 6000.0, 8000.0], cs=[1200.0, 980.0, 700.0])
    rows = env.best_rows({"5_1": met, "6_2": missed, "7_1": slow})
    assert [r["name"] for r in rows] == ["best 5.1 (c)2", "best 7.1 (c)2"]
    assert rows[0]["kind"] == "active_full" and rows[0]["gains"].tolist() == [2.0, 0.0, 0.0, 0.0]
    assert (rows[1]["ks"], rows[1]["cs"]) == (6000.0, 980.0)
    with pytest.raises(ValueError):
        env.best_rows({"9_9": met})


def test_semiactive_simulation_scales_with_the_road_like_a_linear_one():
    # the switching condition (x1' - x2') S.A.F. > 0 is unchanged when every state doubles: the model is
    # positively homogeneous, so twice the profile gives twice every r.m.s. value
    band, t = Band(0.25, 15.0, 0.25), np.arange(3072) / 512.0
    law = semiactive_law(np.array([[10555, -9111, 911, -2178]]), "limited_state")
    y = road_profiles(iso_road("C", 20.0), band, t, 2, seed=3)
    thesis = {"lag": "gate", "time_constant": 9.764e-3, "substeps": 1, "transient": 2.0}  # the config's semiactive
    one = simulate(CAR, law, y, 512.0, band=band, aw_weighting=wk, **thesis)
    two = simulate(CAR, law, 2.0 * y, 512.0, band=band, aw_weighting=wk, **thesis)
    for name in ("rcp", "dtl", "sws", "aw"):
        assert getattr(two.metrics, name) / getattr(one.metrics, name) == pytest.approx(2.0, rel=1e-9)
    # but it is not linear in the law: the always-on damper differs
    assert one.off_fraction[0] > 0.01


def test_semiactive_envelope_picks_per_speed_and_counts_travel():
    band = Band(0.25, 15.0, 0.25)
    sys_ = env.semiactive_system("s", CAR, [10555, -9111, 911, -2178], "limited_state",
                                 [[12000, -10000, 1189, -2000], [9333, -9333, 689, -2567]])
    roads, names = env.envelope_roads(["C", "E"], [10.0, 30.0])
    settings = {"n_profiles": 2, "duration": 6.0, "sample_rate": 512.0, "seed": 1}
    statistics = {"n_profiles": 2, "duration": 4.0, "seed": 2}
    simulation = {"lag": "gate", "time_constant": 9.764e-3, "substeps": 1, "transient": 2.0}
    out = env.semiactive_envelope([sys_], roads, band, settings, statistics, simulation, 0.025, 0.075)[0][0]
    assert out["fixed"]["rcp"].shape == (2, 2) and out["candidates"]["rcp"].shape == (3, 2, 2)
    # the fixed law is candidate 0; the choice is never worse in RCP where the fixed law is within both limits
    ok = out["tier"] == 0
    assert np.all(out["adaptive"]["rcp"][ok] <= out["fixed"]["rcp"][ok] * (1 + 1e-12))
    assert np.all((out["fixed"]["p_travel"] >= 0) & (out["fixed"]["p_travel"] <= 1))
    assert out["fixed"]["p_travel"][1, 1] > out["fixed"]["p_travel"][0, 0]
