"""The appendix (rules adjustable_*) of the reduced whole study (conftest's ``study``: two candidate bands, 6
stiffnesses and 12 dampings on the maps); the appendix has its own car and roads, so it meets the thesis."""

import pandas as pd
import pytest

pytestmark = pytest.mark.workflow


def test_tables_a_1_and_a_2_meet_the_contract_and_the_thesis(study):
    a1 = pd.read_csv(study.outdir / "tables/table_a_1.csv")
    assert {"group", "no", "rcp", "dtl_n", "ks", "cs", "rcp_thesis", "dtl_n_thesis", "cs_thesis"} <= set(a1.columns)
    for column in ("rcp", "dtl_n", "cs"):
        assert (abs(a1[column] / a1[f"{column}_thesis"] - 1) < 0.02).all(), column
    a2 = pd.read_csv(study.outdir / "tables/table_a_2.csv")
    assert set(a2["system"]) == {"5a", "4b", "3c", "standard"} and set(a2["condition"]) == {"a", "b", "c"}
    for column in ("rcp", "dtl_n", "sws_cm"):
        assert (abs(a2[column] / a2[f"{column}_thesis"] - 1) < 0.02).all(), column
    assert (a2["exceeds_limit"] == a2["exceeds_limit_thesis"]).all()


def test_identification_selects_the_fine_band(study):
    candidates = pd.read_csv(study.outdir / "tables/adjustable_identification.csv")
    selected = candidates[candidates["selected"]].iloc[0]
    assert selected["df"] == pytest.approx(0.025)
    assert candidates["cost"].max() > 100 * selected["cost"]
    for n in range(2, 9):
        assert (study.outdir / f"figures/fig_a_{n}.png").stat().st_size > 10000
