"""Inerter struts (qsusp.inerter): closed forms and the admittance contract of inerter_best.csv."""

import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road, evaluate, frequency_response, two_mass
from qsusp.inerter import INERTER_COLUMNS, LAYOUTS, evaluate_admittance, inerter_problems, strut_model

CAR = QuarterCar(250.0, 50.0, 120000.0, tyre_damping=30.0)
F = Band(0.25, 15.0, 0.25).frequencies
DESIGN = {"ks": 12000.0, "cs": 1100.0, "b_kg": 80.0, "k2": 40000.0}


def test_parallel_inerter_with_b_zero_is_the_conventional_strut():
    conventional = two_mass(CAR, DESIGN["ks"], DESIGN["cs"])
    for layout in ("parallel", "conventional"):
        model = strut_model(CAR, layout, DESIGN["ks"], DESIGN["cs"], b_kg=0.0)
        for a, b in zip((model.A, model.B, model.C, model.D), (conventional.A, conventional.B, conventional.C,
                                                               conventional.D)):
            assert a == pytest.approx(b, abs=1e-12)
    road = Road(roughness=3.14e-6, exponent=2.5, speed=20.0)
    m0, m1 = evaluate(conventional, road, F), evaluate(strut_model(CAR, "parallel", 12000.0, 1100.0, 0.0), road, F)
    assert (m1.rcp, m1.dtl, m1.sws) == pytest.approx((m0.rcp, m0.dtl, m0.sws), rel=1e-12)


def test_parallel_inerter_body_and_wheel_modes_by_hand():
    # Undamped 2 x 2 system (wheel x1, body x2) with b across the strut:
    #   M = [[mw + b, -b], [-b, mb + b]],  K = [[ks + kt, -ks], [-ks, ks]],
    #   det(K - w^2 M) = a w^4 - c w^2 + e = 0 with a = mw mb + b (mw + mb),
    #   c = (ks + kt)(mb + b) + ks (mw + b) - 2 ks b,  e = kt ks.
    car = QuarterCar(250.0, 50.0, 120000.0)
    mw, mb, kt, ks = 50.0, 250.0, 120000.0, 12000.0
    for b in (0.0, 20.0, 150.0):
        a = mw * mb + b * (mw + mb)
        c = (ks + kt) * (mb + b) + ks * (mw + b) - 2.0 * ks * b
        e = kt * ks
        w2 = np.sort(np.roots([a, -c, e]).real)
        eig = np.linalg.eigvals(strut_model(car, "parallel", ks, 0.0, b).A)
        assert np.abs(eig.real).max() < 1e-9 * np.abs(eig).max()
        assert np.sort(np.abs(eig.imag))[::2] == pytest.approx(np.sqrt(w2), rel=1e-10)
    # the inerter lowers the body mode: w_body^2 -> kt ks / (c a)-type root decreases with b
    body = [np.sort(np.abs(np.linalg.eigvals(strut_model(car, "parallel", ks, 0.0, b).A).imag))[0] for b in (0, 50)]
    assert body[1] < body[0]


@pytest.mark.parametrize("layout", list(LAYOUTS))
def test_admittance_expression_reproduces_the_model(layout):
    # the body equation mb x2'' = -Y(s) s d, d = x2 - x1: Y from the model's body acceleration and SWS (= -d)
    design = {p: DESIGN[p] for p in LAYOUTS[layout].parameters}
    h = frequency_response(strut_model(CAR, layout, **design), F)
    s = 2j * np.pi * F
    from_model = -CAR.body_mass * h[:, 0] / (s * -h[:, 2])
    assert from_model == pytest.approx(evaluate_admittance(LAYOUTS[layout].admittance, s, **design), rel=1e-9)


def test_series_layouts_need_an_inerter_and_tend_to_their_limits():
    with pytest.raises(ValueError, match="b_kg > 0"):
        strut_model(CAR, "series", 1.0e4, 1.0e3, b_kg=0.0)
    s = 2j * np.pi * F
    # a very stiff k2 in series with (cs || b) is the parallel strut; a very large b in series with cs is the damper
    stiff = evaluate_admittance(LAYOUTS["spring_series_cb"].admittance, s, ks=1e4, cs=1e3, b_kg=50.0, k2=1e12)
    assert stiff == pytest.approx(evaluate_admittance(LAYOUTS["parallel"].admittance, s, ks=1e4, cs=1e3, b_kg=50.0),
                                  rel=1e-6)
    h_series = frequency_response(strut_model(CAR, "series", 1e4, 1e3, b_kg=1e9), F)
    assert h_series == pytest.approx(frequency_response(two_mass(CAR, 1e4, 1e3), F), rel=1e-5)


def test_unconstrained_rows_lead_each_group(thesis_dir):
    from qsusp.io import read_thesis_table

    rows = inerter_problems(read_thesis_table(thesis_dir / "table_5_1.csv"), {("a", 3): {"dtl_n": 862.0}},
                            0.005, 0.005, 1.0e4)
    assert [(g, n) for g, n, *_ in rows][:4] == [("a", 0), ("a", 1), ("a", 2), ("a", 3)]
    assert np.isnan(rows[0][3]) and rows[0][4].dtl == 1.0e4
    assert rows[3][3] == 862.0 and len(rows) == 12
    assert INERTER_COLUMNS[:2] == ["layout", "group"] and INERTER_COLUMNS[-1] == "on_bound"


def _frame():
    import pandas as pd

    rows = []
    for layout, rcp0, rcp1, st1 in (("conventional", 1.06, 1.061, "dtl floor"), ("parallel", 1.05, 1.07, "dtl floor"),
                                    ("damper_series_k2b", 1.04, 1.072, "met")):
        rows.append({"layout": layout, "group": "c", "no": 0, "sws_target_cm": 2.5, "dtl_target_n": 824.0,
                     "ks": 5e3, "cs": 1.2e3, "b_kg": 1.0, "k2": 2e5, "rcp": rcp0, "dtl_n": 824.0, "sws_cm": 2.5,
                     "rcp_gain_pct": 100 * (1.06 - rcp0) / 1.06, "targets_met": True, "status": "met"})
        rows.append({"layout": layout, "group": "c", "no": 1, "sws_target_cm": 2.5, "dtl_target_n": 770.0,
                     "ks": 6e3, "cs": 1.1e3, "b_kg": 2.0, "k2": 1e5, "rcp": rcp1,
                     "dtl_n": {"conventional": 823.0, "parallel": 820.0, "damper_series_k2b": 770.0}[layout],
                     "sws_cm": 2.5, "rcp_gain_pct": np.nan, "targets_met": st1 == "met", "status": st1})
    return pd.DataFrame(rows)


def test_layout_summary_and_recovered_gap_from_a_table():
    import pandas as pd

    from qsusp.inerter import gap_recovered, layout_summary

    summary = layout_summary(_frame()).set_index("layout")
    assert summary.loc["damper_series_k2b", "largest_gain_pct"] == pytest.approx(100 * 0.02 / 1.06)
    assert summary.loc["damper_series_k2b", "rows_met_where_conventional_not"] == 1
    assert summary.loc["damper_series_k2b", "largest_floor_cut_n"] == pytest.approx(53.0)
    assert summary.loc["parallel", "largest_floor_cut_n"] == pytest.approx(3.0)
    active = pd.DataFrame({"group": ["c"], "rcp": [0.96], "targets_met": [True]})
    gap = gap_recovered(_frame(), active).iloc[0]
    assert gap["best_layout"] == "damper_series_k2b"
    assert gap["recovered_pct"] == pytest.approx(100 * (1.06 - 1.04) / (1.06 - 0.96))


def test_a_parallel_inerter_helps_a_stiff_spring():
    # Smith and Wang's pattern: at a held stiff spring and no working-space limit the parallel inerter lowers the
    # least RCP (it is seeded with the conventional optimum at the least inertance, so it cannot end worse)
    import yaml

    from qsusp.inerter import stiffness_study
    from qsusp.search import settings_from_config

    config = yaml.safe_load(open(__import__("pathlib").Path(__file__).parents[1] / "config.yaml"))
    method, settings = settings_from_config(config["best"]["linear"])
    rows = stiffness_study(QuarterCar(250.0, 50.0, 120000.0), Road(roughness=3.14e-6, exponent=2.5, speed=20.0),
                           Band(0.25, 15.0, 0.25), ["parallel"], [90000.0], [0.2, 0.4, 0.8],
                           config["inerter"]["bounds"], config["inerter"]["starts"], settings, method)
    assert [r["layout"] for r in rows] == ["conventional", "parallel"]
    assert rows[1]["rcp_gain_pct"] > 5.0 and rows[1]["b_kg"] > 10.0
