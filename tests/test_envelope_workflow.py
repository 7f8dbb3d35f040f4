"""The envelope chapter (rules envelope_*) of the reduced whole study (conftest's ``study``: classes B and E,
speeds 30 and 40 m/s, another car); the envelope.csv contract itself is checked in tests/test_pipeline.py."""

import json

import pandas as pd
import pytest

pytestmark = pytest.mark.workflow


def test_adaptive_tunings_use_less_working_space_where_the_fixed_ones_overrun(study):
    frame = pd.read_csv(study.outdir / "tables/envelope.csv")
    limit = study.config["envelope"]["sws_limit_cm"]
    # the adaptive tuning uses less working space where the fixed one overruns it; with the spring free, within the limit
    rough = frame[(frame["road"] == "E") & (frame["speed_ms"] == 40)].set_index(["system", "tuning"])["sws_cm"]
    passive = [s["name"] for s in study.config["envelope"]["systems"] if s["type"] == "passive"]
    for system in passive:
        assert rough[(system, "fixed")] > limit and rough[(system, "adaptive")] < rough[(system, "fixed")]
    assert rough[("passive 4.1 (c)3, spring adapts", "adaptive")] <= limit + 1e-9
    # a fixed design's r.m.s. values grow with the road: class E is rougher than class B at every speed
    fixed = frame[frame["tuning"] == "fixed"].set_index(["system", "speed_ms", "road"])["rcp"].unstack("road")
    assert (fixed["E"] > fixed["B"]).all()


def test_standards_tables_and_summary(study):
    outdir = study.outdir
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
