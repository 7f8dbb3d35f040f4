"""Tests of qsusp.compare: chapter 8 ratios, equal-DTL gaps, dominance, and the claims on the thesis's own tables."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from qsusp import QuarterCar
from qsusp.compare import (bandwidth_fraction, claims_frame, collect_systems, dominated_fraction, evaluate_claims,
                           improvement, on_target, rcp_gap_at_equal_dtl, reduction, static_stiffness, sws_ratio)
from qsusp.io import read_thesis_table

THESIS = Path(__file__).resolve().parents[1] / "workflow" / "resources" / "thesis"
THRESHOLDS = {"nearly": 0.10, "rarely": 0.25, "small": 0.10, "ratio_tol": 0.005, "about": 0.3,
              "bandwidth_hz": 4.0, "nearly_all": 0.8, "stiffer": 1.5, "sws_tol": 0.03}


def test_sws_ratio_matches_chapter_8():
    ratio = sws_ratio(np.array([0.025, 0.020, 0.015]), 3.14e-6, 20.0, 2.5)
    np.testing.assert_allclose(ratio, [1.49, 1.19, 0.895], atol=0.005)
    assert sws_ratio(0.05, 4 * 3.14e-6, 20.0) == pytest.approx(sws_ratio(0.025, 3.14e-6, 20.0))


def test_improvement_and_reduction_conventions():
    assert improvement(1.9549, 1.7854) == pytest.approx(0.0949, abs=1e-4)  # Table 4.3, row a1: 9.5 %
    assert reduction(1.0, 0.75) == pytest.approx(0.25)


def _frame(rcp, dtl, group="c"):
    return pd.DataFrame({"group": group, "no": np.arange(1, len(rcp) + 1), "rcp": rcp, "dtl_n": dtl})


def test_gap_at_equal_dtl_of_a_scaled_curve():
    ref = _frame([1.2, 1.0, 0.9], [700.0, 800.0, 900.0])
    # the reference interpolates to 1.1 at 750 N and 0.95 at 850 N; gaps are taken at 750, 800 and 850 N
    worse = _frame([1.1 * 1.15, 1.1 * 0.95], [750.0, 850.0])
    expected = np.mean([1.1 * 1.15 / 1.1, np.interp(800.0, [750, 850], [1.265, 1.045]) / 1.0,
                        1.1 * 0.95 / 0.95])
    assert rcp_gap_at_equal_dtl(worse, ref) == pytest.approx(expected - 1.0)
    assert rcp_gap_at_equal_dtl(_frame([1.1 * r for r in (1.2, 1.0, 0.9)], [700.0, 800.0, 900.0]), ref) \
        == pytest.approx(0.1)
    assert np.isnan(rcp_gap_at_equal_dtl(_frame([1.0, 0.9], [1000.0, 1100.0]), ref))
    assert np.isnan(rcp_gap_at_equal_dtl(ref.iloc[:0], ref))


def test_dominated_fraction_counts_systems_beaten_in_both():
    systems = _frame([1.0, 1.0, 0.5], [800.0, 600.0, 900.0])
    by = _frame([0.9], [700.0])
    assert dominated_fraction(systems, by) == pytest.approx(1 / 3)


def test_bandwidth_fraction():
    assert bandwidth_fraction([30, 0, 2, 4, 8], [0.8, 1.0, 0.9, 0.82, 0.81], 4.0) == pytest.approx(0.9)


def test_static_stiffness_of_a_spring_and_of_a_law():
    car = QuarterCar()
    assert static_stiffness(car, np.zeros(4), ks=20000.0) == pytest.approx(20000.0)
    # u = k2 x2 alone: body x2 = F / -k2, wheel x1 = F / Kt, so the stiffness is 1 / (1/-k2 - 1/Kt)
    k = static_stiffness(car, [0.0, -10000.0, 0.0, 0.0])
    assert k == pytest.approx(1.0 / (1.0 / 10000.0 - 1.0 / 120000.0))
    # the road-relative law is the same with the road still
    assert static_stiffness(car, [5000.0, -10000.0, 0.0, 0.0], road_relative=True) == \
        pytest.approx(static_stiffness(car, [5000.0, -10000.0, 0.0, 0.0]))


def test_off_target_systems_are_marked_and_left_out_of_the_claims():
    table = _frame([1.0, 0.9, 0.8], [800.0, 850.0, 900.0])
    table["sws_cm"] = [2.5, 2.45, 2.3]  # group c: 0 %, -2 %, -8 %
    np.testing.assert_array_equal(on_target(table, 0.03), [True, True, False])
    systems = collect_systems({"table_5_1": table}, 0.03)
    assert list(systems["type"].unique()) == ["active, full state"] and systems["on_target"].sum() == 2
    results = {"table_4_1": _frame([1.1, 1.05], [820.0, 840.0]).assign(sws_cm=2.5, fn_hz=1.0),
               "table_5_1": table.assign(k1=0.0, k2=0.0, k3=0.0, k4=0.0)}
    claim = [c for c in evaluate_claims(results, THRESHOLDS) if "advantage of active" in c.claim][0]
    assert "table_5_1: 1 rows" in claim.evidence  # the -8 % system did not count: best RCP is 0.9, not 0.8
    assert "+16.7 %" in claim.evidence or "+16.6 %" in claim.evidence


def test_slow_active_comparison_claim():
    table = pd.DataFrame({"system": ["passive", "slow-active 1"], "rcp_reduction_pct": [0.0, 14.0],
                          "rcp_reduction_pct_thesis": [np.nan, 13.0], "dtl_reduction_pct": [0.0, 12.0],
                          "dtl_reduction_pct_thesis": [np.nan, 8.0]})
    claim = evaluate_claims({"slowactive_comparison": table}, THRESHOLDS)[0]
    assert claim.value == pytest.approx(0.5) and not claim.holds  # DTL 12 % against the printed 8 %


def _thesis_results():
    names = ["table_4_1", "table_4_2", "table_4_3", "table_5_1", "table_5_2", "table_6_1", "table_6_2",
             "table_6_3", "table_7_1"]
    return {n: read_thesis_table(THESIS / f"{n}.csv") for n in names}


def test_claims_on_the_thesis_tables():
    claims = claims_frame(evaluate_claims(_thesis_results(), THRESHOLDS, QuarterCar())).set_index("claim")
    assert list(claims.columns) == ["chapter", "evidence", "value", "holds"]
    find = lambda words: claims[claims.index.str.contains(words)].iloc[0]
    # the thesis's own numbers support these statements ...
    assert find("nearly as well as the active").holds
    assert find("slow-active systems perform very close").holds
    assert find("passive damper in parallel").holds
    assert find("about a 10 %").value == pytest.approx((1.0678 - 0.954) / 0.954)
    assert find("unsprung mass").holds
    # ... but not the literal dominance of the 0.125 passive systems at 2.5 cm: the semi-active and
    # slow-active systems of highest DTL reach a lower RCP
    assert not find("perform better than all other types").holds
    assert find("best tyre-load control").holds
    assert find("much stiffer statically").holds
    assert find("self-levelling").value == pytest.approx((890 - 791) / 791)  # least: group b, DTL of rows 1 and 3


def test_claims_skip_missing_tables():
    results = {"table_4_3": read_thesis_table(THESIS / "table_4_3.csv")}
    claims = evaluate_claims(results, THRESHOLDS)
    assert {c.chapter for c in claims} <= {"8", "9"} and len(claims) == 2
    assert evaluate_claims({}, THRESHOLDS) == []
