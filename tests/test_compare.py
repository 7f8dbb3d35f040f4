"""Tests of qsusp.compare: chapter 8 ratios, equal-DTL gaps, dominance, and the claims on the thesis's own tables."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from qsusp import QuarterCar
import yaml

from qsusp.compare import (CLAIMS, bandwidth_fraction, claims_frame, collect_systems, dominated_fraction,
                           evaluate_claims, improvement, on_target, rcp_gap_at_equal_dtl, reduction, static_stiffness,
                           sws_ratio)
from qsusp.io import read_thesis_table

ROOT = Path(__file__).resolve().parents[1]
THESIS = ROOT / "workflow" / "resources" / "thesis"
THRESHOLDS = yaml.safe_load((ROOT / "config.yaml").read_text())["compare"]["claims"]


def test_sws_ratio_matches_chapter_8():
    ratio = sws_ratio(np.array([0.025, 0.020, 0.015]), 3.14e-6, 20.0, 2.5)
    np.testing.assert_allclose(ratio, [1.49, 1.19, 0.895], atol=0.005)
    assert sws_ratio(0.05, 4 * 3.14e-6, 20.0, 2.5) == pytest.approx(sws_ratio(0.025, 3.14e-6, 20.0, 2.5))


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
    car = QuarterCar(250.0, 50.0, 120000.0)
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
    claims = claims_frame(evaluate_claims(_thesis_results(), THRESHOLDS, QuarterCar(250.0, 50.0, 120000.0))).set_index("claim")
    assert list(claims.columns) == ["id", "chapter", "evidence", "value", "holds"]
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


def _other_results():
    """Small versions of the non-system tables the claims read (chapter 8 ratios, scaling, absorber, ...)."""
    strategies = pd.DataFrame({
        "strategy": ["standard"] * 3 + ["adjustable damping"] * 3 + ["switched stiffness"] * 3
                    + ["switched stiffness (wide range)"] * 3,
        "condition": list("abc") * 4,
        "cs_over_standard": [1.0, 1.0, 1.0, 0.9, 1.5, 2.5, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
        "rcp_ratio": [1.0, 1.0, 1.0, 0.9, 0.85, 0.8, 0.72, 0.7, 0.5, 0.7, 0.68, 0.5],
        "rcp": [1.0, 2.0, 6.0, 0.9, 1.7, 4.8, 0.72, 1.4, 3.0, 0.7, 1.36, 3.0],
        "dtl_n": [800.0, 1500.0, 3000.0, 780.0, 1400.0, 2500.0, 790.0, 1450.0, 2600.0, 790.0, 1450.0, 2600.0],
        "sws_cm": [2.0, 3.0, 4.5, 2.0, 3.0, 4.0, 2.5, 3.5, 4.0, 2.6, 3.6, 4.0]})
    bandwidth = pd.DataFrame({"ks": 16000.0, "gamma": 0.2, "fc_hz": [0.0, 2.0, 4.0, 8.0, 30.0],
                              "rcp": [1.0, 0.9, 0.82, 0.81, 0.8], "dtl_n": [900.0, 880.0, 870.0, 869.0, 868.0]})
    return {
        "ch8_ratios": pd.DataFrame({"ratio": [1.492, 1.193, 0.895], "ratio_thesis": [1.49, 1.19, 0.895]}),
        "ch8_scaling": pd.DataFrame({"factor": [4.0], "rcp_ratio": [2.0], "dtl_n_ratio": [2.0], "sws_cm_ratio": [2.0]}),
        "absorber_gain": pd.DataFrame({"system": ["two-mass", "three-mass"], "absorber_ratio": [0.0, 0.2],
                                       "rcp_gain_pct": [0.0, 2.0], "dtl_gain_pct": [0.0, 8.0]}),
        "slowactive_bandwidth": bandwidth,
        "slowactive_comparison": pd.DataFrame({"system": ["passive", "slow-active"], "rcp_reduction_pct": [0.0, 13.5],
                                               "rcp_reduction_pct_thesis": [np.nan, 13.0],
                                               "dtl_reduction_pct": [0.0, 8.2],
                                               "dtl_reduction_pct_thesis": [np.nan, 8.0],
                                               "sws_reduction_pct": [0.0, 29.0],
                                               "sws_reduction_pct_thesis": [np.nan, 30.0]}),
        "adjustable_strategy": strategies,
    }


def test_claim_registry_ids_are_unique_identifiers_and_thresholds_are_configured():
    assert len(CLAIMS) == len(set(CLAIMS)) >= 27
    for check in CLAIMS.values():
        assert check.id.isidentifier()
        assert set(check.thresholds) <= set(THRESHOLDS), check.id


@pytest.fixture(scope="module")
def all_claims():
    """Every claim decided together on the thesis's and the small tables, by id."""
    results = {**_thesis_results(), **_other_results()}
    results["table_6_1"] = results["table_6_1"].assign(off_fraction=0.1)
    return {c.id: c for c in evaluate_claims(results, THRESHOLDS, QuarterCar(250.0, 50.0, 120000.0))}


@pytest.mark.parametrize("claim_id", list(CLAIMS))
def test_each_claim_is_decided_alone_and_skipped_without_its_tables(claim_id, all_claims):
    results = {**_thesis_results(), **_other_results()}
    results["table_6_1"] = results["table_6_1"].assign(off_fraction=0.1)  # simulated only, not printed
    claims = evaluate_claims(results, THRESHOLDS, QuarterCar(250.0, 50.0, 120000.0), ids=[claim_id])
    assert [c.id for c in claims] == [claim_id]  # reads only the thresholds it declares (else KeyError)
    claim = claims[0]
    assert claim.chapter in ("8", "9", "8, 9") and claim.evidence
    # decided alone, it is the same claim as among all of them (no claim reads another's state)
    assert claim == all_claims[claim_id]
    for name in CLAIMS[claim_id].tables:
        assert evaluate_claims({k: v for k, v in results.items() if k != name}, THRESHOLDS, QuarterCar(250.0, 50.0, 120000.0),
                               ids=[claim_id]) == []


def _other_results_against():
    """The tables of ``_other_results`` changed so that each of the claims below fails (see the answers)."""
    results = _other_results()
    results["ch8_ratios"] = results["ch8_ratios"].assign(ratio=[1.50, 1.19, 0.895])
    results["ch8_scaling"] = results["ch8_scaling"].assign(sws_cm_ratio=[2.1])
    results["absorber_gain"] = results["absorber_gain"].assign(rcp_gain_pct=[0.0, -1.0], dtl_gain_pct=[0.0, 12.0])
    results["slowactive_bandwidth"] = results["slowactive_bandwidth"].assign(
        rcp=[1.0, 0.95, 0.9, 0.85, 0.8], dtl_n=[1000.0, 950.0, 900.0, 850.0, 800.0])
    comparison = results["slowactive_comparison"].copy()
    comparison.loc[1, "rcp_reduction_pct"] = 20.0
    results["slowactive_comparison"] = comparison
    strategies = results["adjustable_strategy"].set_index(["strategy", "condition"]).copy()
    strategies.loc[("adjustable damping", "a"), "cs_over_standard"] = 1.0  # no longer "a little less"
    strategies.loc[("adjustable damping", "c"), "dtl_n"] = 3200.0  # above the standard's 3000 N
    strategies.loc[("switched stiffness", "a"), ["rcp_ratio", "rcp"]] = [0.9, 0.9]
    strategies.loc[("switched stiffness", "c"), ["rcp_ratio", "rcp"]] = [0.75, 4.5]
    strategies.loc[("switched stiffness (wide range)", "a"), "rcp"] = 0.6
    strategies.loc[("switched stiffness (wide range)", "c"), "rcp"] = 4.5
    results["adjustable_strategy"] = strategies.reset_index()
    return results


# (claim, its value and answer on _other_results, on _other_results_against), each worked by hand from the
# tables above and the thresholds of config.yaml (ratio_tol 0.005, scaling_tol 1e-6, small 0.1, about 0.3,
# bandwidth_hz 4, nearly_all 0.8, damping_low [0.8, 1), damping_high [2, 3], switched_points 0.07)
HAND_WORKED = [
    # largest |ratio - printed|: 0.003 (1.193 - 1.19); then 0.01 (1.50 - 1.49) > 0.005
    ("sws_ratio", (0.003, True), (0.01, False)),
    # 4 B1: every ratio 2 = sqrt(4); then the SWS ratio 2.1 deviates 5 % from 2
    ("roughness_scaling", (0.0, True), (0.05, False)),
    # the absorber row's smaller gain: RCP 2 % > 0; then RCP -1 %
    ("absorber_gains", (2.0, True), (-1.0, False)),
    # its larger gain: DTL 8 % < 10 %; then 12 %
    ("absorber_small", (8.0, True), (12.0, False)),
    # (1 - 0.82) / (1 - 0.8) = 0.9 >= 0.8; then (1 - 0.9) / (1 - 0.8) = 0.5
    ("bandwidth_nearly_all", (0.9, True), (0.5, False)),
    # beyond 4 Hz both RCP and DTL 5 % lower? 0.81 > 0.95 x 0.82: no; then 0.85 < 0.855 and 850 < 855 N: yes (1 family)
    ("bandwidth_no_further_gain", (0.0, True), (1.0, False)),
    # largest |reduction / printed - 1|: |13.5 / 13 - 1| = 0.0385; then |20 / 13 - 1| = 0.538 > 0.3
    ("slowactive_typical_improvements", (0.5 / 13, True), (7.0 / 13, False)),
    # adjustable damping from 0.9 (in [0.8, 1)) to 2.5 (in [2, 3]); then from 1.0, not "a little less"
    ("adjustable_damping_range", (2.5, True), (2.5, False)),
    # switched-stiffness RCP reductions (a) 28 %, (b) 30 %, within 25-30 % +- 7 points; then (a) 10 %
    ("switched_stiffness_normal_roads", (0.28, True), (0.1, False)),
    # reduction under (c) 50 % > (b) 30 %; then 25 % < 30 %
    ("switched_stiffness_rough_roads", (0.5, True), (0.25, False)),
    # (c) adjustable damping against the standard: RCP 4.8 / 6, DTL 2500 < 3000 N; then DTL 3200 N > 3000 N
    ("rough_road_damping", (0.8, True), (0.8, False)),
    # switched over wide-range RCP - 1, largest: (b) 1.4 / 1.36 - 1 = 2.9 % < 10 %; then (a) 0.9 / 0.6 - 1 = 50 %
    ("wide_stiffness_range_small", (1.4 / 1.36 - 1, True), (0.5, False)),
]


@pytest.mark.parametrize("claim_id, supported, against", HAND_WORKED, ids=[c[0] for c in HAND_WORKED])
def test_claims_on_small_tables_decide_as_worked_by_hand(claim_id, supported, against):
    for results, (value, holds) in ((_other_results(), supported), (_other_results_against(), against)):
        claim, = evaluate_claims(results, THRESHOLDS, ids=[claim_id])
        assert claim.holds is holds
        assert claim.value == pytest.approx(value, abs=1e-12)


def test_a_threshold_moved_to_the_config_changes_the_decision():
    strict = {**THRESHOLDS, "switched_points": 0.01}  # (a) 28 %, (b) 30 %: inside 25-30 % even without slack
    loose = {**THRESHOLDS, "damping_high": [2.6, 3.0]}  # the largest adjustable damping, 2.5, is then too small
    assert evaluate_claims(_other_results(), strict, ids=["switched_stiffness_normal_roads"])[0].holds
    assert not evaluate_claims(_other_results(), loose, ids=["adjustable_damping_range"])[0].holds
