"""End-to-end run of the envelope target (rules envelope_*) on a reduced configuration."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
ENVELOPE_COLUMNS = ["system", "road", "speed_ms", "tuning", "rcp", "aw_wk_ms2", "comfort", "dtl_n", "dtl_ratio",
                    "sws_cm", "p_travel", "p_travel_ci", "strikes_per_km", "p_lift", "p_lift_ci", "contact_ok"]


@pytest.fixture(scope="module")
def envelope_run(tmp_path_factory):
    tmp_path = tmp_path_factory.mktemp("envelope")
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["outdir"] = str(tmp_path / "results")
    section = config["envelope"]
    section["classes"], section["speeds"] = ["B", "E"], [20.0, 40.0]
    section["candidates"] = {"gamma": {"min": 0.05, "max": 2.0, "points": 20}, "fn_hz": {"min": 0.3, "max": 3.0, "points": 8}}
    section["systems"] = [s for s in section["systems"] if s["type"] in ("passive", "standard", "switched")]
    section["best_designs"] = False  # the best-designs chapter's searches are tested on their own
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(config))
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "--nolock", "envelope", "--configfile", str(path)]
    result = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    return Path(config["outdir"]), section


def test_envelope_table_meets_the_contract(envelope_run):
    outdir, section = envelope_run
    frame = pd.read_csv(outdir / "tables/envelope.csv")
    assert list(frame.columns) == ENVELOPE_COLUMNS
    assert set(frame["road"]) == {"B", "E", "thesis"} and set(frame["speed_ms"]) == {20.0, 40.0}
    assert set(frame["tuning"]) == {"fixed", "adaptive"}
    assert set(frame["system"]) == {s["name"] for s in section["systems"]}
    assert len(frame) == len(section["systems"]) * 3 * 2 * 2
    # the thesis's road at 20 m/s: the published 4.1 (c)3 design as in Table 4.1 (RCP 1.0678, SWS 2.5 cm)
    # (on the envelope's band; on the thesis's band the convergence table has it as published)
    row = frame.query("system == 'passive 4.1 (c)3' and road == 'thesis' and speed_ms == 20 and tuning == 'fixed'").iloc[0]
    assert row["sws_cm"] == pytest.approx(2.5, rel=0.05)
    bands = pd.read_csv(outdir / "tables/envelope_bands.csv").set_index("system")
    assert bands.loc["passive 4.1 (c)3", "sws_cm_thesis_band"] == pytest.approx(2.5, rel=0.01)
    # the adaptive tuning uses less working space where the fixed one overruns it; with the spring free, within the limit
    rough = frame[(frame["road"] == "E") & (frame["speed_ms"] == 40)].set_index(["system", "tuning"])["sws_cm"]
    for system in set(frame["system"]):
        assert rough[(system, "fixed")] > 2.5 and rough[(system, "adaptive")] < rough[(system, "fixed")]
    assert rough[("passive 4.1 (c)3, spring adapts", "adaptive")] <= 2.5 + 1e-9


def test_standards_tables_and_summary(envelope_run):
    outdir, _ = envelope_run
    classes = pd.read_csv(outdir / "tables/road_classes.csv")
    assert list(classes.columns[:4]) == ["road_class", "gd_n0_m3", "gd_lower_m3", "gd_upper_m3"]
    assert classes.set_index("road_class").loc["thesis", "iso_class"] == "D"
    weights = pd.read_csv(outdir / "tables/weightings.csv")
    assert list(weights.columns) == ["f_hz", "w2", "wk", "wb"] and len(weights) == 60
    check = pd.read_csv(outdir / "tables/weighting_check.csv")
    assert (abs(check["w"] / check["w_thesis"] - 1) < 5e-3).all()
    summary = json.loads((outdir / "tables/envelope_summary.json").read_text())
    assert summary["linear_scaling_min"] == pytest.approx(2.0, rel=1e-9)
    assert summary["linear_scaling_max"] == pytest.approx(2.0, rel=1e-9)
    for n in range(1, 6):
        assert (outdir / f"figures/fig_env_{n}.png").stat().st_size > 10000
