"""The registered types beyond the thesis in the reduced whole study's envelope (conftest's ``study``): every one that
the registry builds has its rows, the preview law one design per speed, and they count in the verdicts."""

import json

import pandas as pd
import pytest

pytestmark = pytest.mark.workflow


def test_registered_systems_have_every_condition_and_count_in_the_verdicts(study):
    outdir, section = study.outdir, study.config["envelope"]
    summary = json.loads((outdir / "tables/envelope_summary.json").read_text())
    registered = [p["system"] for p in summary["registry_systems"]]
    assert registered and summary["preview_distance_m"] == section["preview_distance_m"]
    frame = pd.read_csv(outdir / "tables/envelope.csv")
    for name in registered:
        rows = frame[frame["system"] == name]
        assert len(rows) == (len(section["classes"]) + 1) * len(section["speeds"]) * 2
    assert {p["system"] for p in summary["systems"]} >= set(registered)
    # the preview law's candidates: its own weights, then every law of the full-state sweep
    systems = pd.read_csv(outdir / "tables/envelope_systems.csv").set_index("system")
    sweep = pd.read_csv(outdir / "active/sweep_full.csv")
    preview = [p for p in summary["registry_systems"] if p["per_speed"]]
    assert len(preview) == 1 and systems.loc[preview[0]["system"], "candidates"] == 1 + int(sweep["ok"].sum())
    # the fixed preview law at the designs' road and speed is preview_best.csv's design of its row
    best = pd.read_csv(outdir / "tables/preview_best.csv")
    g, no = section["registry_row"]
    speed = study.config["road"]["speed"]
    design = best[(best["group"] == g) & (best["no"] == no)
                  & ((best["preview_s"] - section["preview_distance_m"] / speed).abs() < 1e-9)].iloc[0]
    bands = pd.read_csv(outdir / "tables/envelope_bands.csv").set_index("system")
    assert bands.loc[preview[0]["system"], "sws_cm_thesis_band"] == pytest.approx(design["sws_cm"], rel=1e-6)
    assert bands.loc[preview[0]["system"], "dtl_n_thesis_band"] == pytest.approx(design["dtl_n"], rel=1e-6)
