"""End-to-end run of the appendix target (rules adjustable_*) on a reduced configuration."""

import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml
from conftest import HANG_GUARD_S

pytestmark = pytest.mark.workflow
ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def appendix_run(tmp_path_factory):
    tmp_path = tmp_path_factory.mktemp("appendix")
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["outdir"] = str(tmp_path / "results")
    section = config["adjustable"]
    section["identification"]["candidate_bands"] = [[0.25, 15.0, 0.25], [0.25, 15.0, 0.025]]
    section["map_ks"]["points"] = 6
    section["damping_range"]["points"] = 12
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(config))
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "--nolock", "adjustable", "--configfile", str(path)]
    result = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert result.returncode == 0, result.stderr[-3000:]
    return Path(config["outdir"])


def test_tables_a_1_and_a_2_meet_the_contract_and_the_thesis(appendix_run):
    a1 = pd.read_csv(appendix_run / "tables/table_a_1.csv")
    assert {"group", "no", "rcp", "dtl_n", "ks", "cs", "rcp_thesis", "dtl_n_thesis", "cs_thesis"} <= set(a1.columns)
    for column in ("rcp", "dtl_n", "cs"):
        assert (abs(a1[column] / a1[f"{column}_thesis"] - 1) < 0.02).all(), column
    a2 = pd.read_csv(appendix_run / "tables/table_a_2.csv")
    assert set(a2["system"]) == {"5a", "4b", "3c", "standard"} and set(a2["condition"]) == {"a", "b", "c"}
    for column in ("rcp", "dtl_n", "sws_cm"):
        assert (abs(a2[column] / a2[f"{column}_thesis"] - 1) < 0.02).all(), column
    assert (a2["exceeds_limit"] == a2["exceeds_limit_thesis"]).all()


def test_identification_selects_the_fine_band(appendix_run):
    candidates = pd.read_csv(appendix_run / "tables/adjustable_identification.csv")
    selected = candidates[candidates["selected"]].iloc[0]
    assert selected["df"] == pytest.approx(0.025)
    assert candidates["cost"].max() > 100 * selected["cost"]
    for n in range(2, 9):
        assert (appendix_run / f"figures/fig_a_{n}.png").stat().st_size > 10000
