"""End-to-end runs of the workflow: the reduced whole study of conftest's ``study`` fixture (another car, every
chapter, the report) read by the contract tests, and the few runs that must be their own (a killed run's
recovery, a fresh rerun's bytes) or only plan (dry runs against the study)."""

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
import zipfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pandas as pd
import pytest
import yaml
from conftest import HANG_GUARD_S, snakemake

pytestmark = pytest.mark.workflow
ROOT = Path(__file__).resolve().parents[1]


def tree_sha256(folder, files=None):
    """One sha256 over the relative paths and bytes of every file under ``folder`` (or of ``files`` in it)."""
    digest = hashlib.sha256()
    paths = [folder / f for f in files] if files else [p for p in folder.rglob("*") if p.is_file()]
    for path in sorted(paths):
        digest.update(str(path.relative_to(folder)).encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def variant_file(tmp_path, name, changes):
    """A ``--configfile`` of ``changes`` (a partial config) to merge over the study's files."""
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(changes) if isinstance(changes, dict) else changes)
    return path


def test_chapters_write_their_contracts(study):
    outdir, config = study.outdir, study.config
    profiles = pd.read_csv(outdir / "road/profiles.csv")
    n_profiles = config["road_profiles"]["n_profiles"]
    assert list(profiles.columns) == ["t"] + [f"profile_{k}" for k in range(1, n_profiles + 1)]
    duration, rate = config["road_profiles"]["duration"], config["road_profiles"]["sample_rate"]
    assert len(profiles) == round(duration * rate) and profiles["t"].iloc[-1] == pytest.approx(duration - 1 / rate)
    assert list(pd.read_csv(outdir / "tables/passive_map.csv").columns) == \
        ["mass_ratio", "fn_hz", "gamma", "ks", "cs", "rcp", "dtl_n", "sws_cm"]
    table = pd.read_csv(outdir / "tables/table_4_1.csv")
    for column in ("group", "no", "sws_cm", "rcp", "dtl_n", "fn_hz", "gamma", "rcp_thesis", "fn_hz_thesis"):
        assert column in table.columns
    gain = pd.read_csv(outdir / "tables/absorber_gain.csv")
    assert {"rcp_gain_pct", "dtl_gain_pct"} <= set(gain.columns)
    for n in (2, 3, 4, 9, 10, 11, 13, 14, 15):
        assert (outdir / f"figures/fig_4_{n}.png").stat().st_size > 10000


def test_second_run_has_nothing_to_do(finished_study):
    result = snakemake(finished_study.configs, "-n")
    assert result.returncode == 0, result.stderr[-2000:]
    assert "Nothing to be done" in result.stdout + result.stderr


def _planned(result):
    """Rules of a dry run's job table."""
    text = result.stdout + result.stderr
    return set() if "Nothing to be done" in text else {
        line.split()[0] for line in text.split("Job stats:")[1].split("total")[0].splitlines()[3:] if line.strip()}


@pytest.mark.parametrize("section, key, value, reruns", [
    # a plot setting reruns its figure rule only, no computation
    ("road_profiles", "plot_duration", 3.0, {"road_figures"}),
    # a key that one computation reads reruns that rule and what reads its output
    ("passive", "map_gammas", [0.2, 0.4, 0.8], {"passive_map", "passive_figures"}),
])
def test_a_config_key_reruns_only_the_rules_that_read_it(study, tmp_path, section, key, value, reruns):
    variant = variant_file(tmp_path, f"variant_{key}", {section: {key: value}})
    result = snakemake([*study.configs, variant], "-n", "road", "passive")
    assert result.returncode == 0, result.stderr[-2000:]
    assert _planned(result) - {"road", "passive"} == reruns


def test_bad_config_stops_before_any_job_and_keeps_outputs(study, tmp_path):
    table = study.outdir / "tables/table_4_1.csv"
    before = (table.stat().st_mtime_ns, table.read_bytes())
    bad = variant_file(tmp_path, "bad", {"vehicle": {"body_mass": -250.0}})
    result = snakemake([*study.configs, bad], "passive")
    assert result.returncode != 0
    assert "vehicle.body_mass" in result.stderr + result.stdout
    assert (table.stat().st_mtime_ns, table.read_bytes()) == before


def test_model_diagrams_of_the_study_s_car_show_its_values(study):
    vehicle = study.config["vehicle"]
    assert (vehicle["body_mass"], vehicle["wheel_mass"]) == (300.0, 40.0)  # not the thesis's 250 kg and 50 kg
    for rule, figure in (("active_diagrams", "fig_2_1"), ("slowactive_diagrams", "fig_7_1")):
        assert (study.outdir / f"figures/{figure}.png").stat().st_size > 10000
        labels = (study.outdir / f"logs/{rule}.log").read_text()
        assert "$m_b$ = 300 kg" in labels and "$m_w$ = 40 kg" in labels and "250 kg" not in labels
    cutoff = study.config["slowactive"]["design_cutoff_hz"]
    assert f"$f_c$ = {cutoff:g} Hz" in (study.outdir / "logs/slowactive_diagrams.log").read_text()


# Each bad variant of the issue "bad input never starts work": (variant file, the one-line reason printed).
BAD_VARIANTS = {
    "nan_body_mass": ("vehicle: {body_mass: .nan}\n", "vehicle.body_mass: must be a finite number, got nan"),
    "inf_speed": ("road: {speed: .inf}\n", "road.speed: must be a finite number, got inf"),
    "nan_roughness": ("road: {roughness: .nan}\n", "road.roughness: must be a finite number"),
    "inf_f_max": ("band: {f_max: .inf}\n", "band.f_max: must be a finite number"),
    "nan_in_map_gammas": ("passive: {map_gammas: [0.2, .nan]}\n", "passive.map_gammas[1]: must be a finite number"),
    "unknown_top_level_key": ("vehicel: {body_mass: 300}\n", "vehicel: unknown key; did you mean 'vehicle'?"),
    "huge_band": ("band: {df: 1.0e-7}\n", "limits.max_lines: the analysis lines of band would be 147,500,001"),
}


@pytest.fixture(scope="module")
def study_sha256(finished_study):
    """The finished study's results, hashed once (tests that must leave them untouched compare with it)."""
    return tree_sha256(finished_study.outdir)


@pytest.fixture(scope="module")
def bad_variant_runs(study, study_sha256, tmp_path_factory):
    """Case -> the run of ``road`` and ``passive`` with that bad variant over the study's configs; the runs (each
    refused before any job, so none writes) side by side on the machine's cores, after the study was hashed."""
    folder = tmp_path_factory.mktemp("bad_variants")
    run = lambda case: snakemake([*study.configs, variant_file(folder, case, BAD_VARIANTS[case][0])], "road",
                                 "passive")
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        return dict(zip(sorted(BAD_VARIANTS), pool.map(run, sorted(BAD_VARIANTS))))


@pytest.mark.parametrize("case", sorted(BAD_VARIANTS))
def test_bad_variant_starts_no_job_and_results_stay_byte_identical(study, study_sha256, bad_variant_runs, case):
    _, message = BAD_VARIANTS[case]
    result = bad_variant_runs[case]
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert message in output
    assert "Job stats" not in output and "rule " not in output  # no plan was made, no job started
    assert tree_sha256(study.outdir) == study_sha256


def test_the_report_figures_are_flagged_for_snakemake_s_report(study, tmp_path):
    """The figures of the report sections are flagged for Snakemake's own report (``--report`` on the study, which
    has them all; the zip is written outside its outdir). (Here with the study's other readers, so that
    test_bench_pipeline's own runs need not wait for the study.)"""
    done = subprocess.run([sys.executable, "-m", "snakemake", "--nolock", "--report", str(tmp_path / "sm.zip"), "road",
                           "--configfile", *map(str, study.configs)],
                          cwd=ROOT, capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert done.returncode == 0, done.stderr[-2000:]
    names = zipfile.ZipFile(tmp_path / "sm.zip").namelist()
    assert all(any(n.endswith(f"fig_3_{k}.png") for n in names) for k in (1, 2, 3, 4))


def test_readme_command_forces_one_rule(study):
    from qsusp.bench_pipeline import planned_jobs

    command = "snakemake --cores 2 passive --forcerun passive_figures"
    assert f"`{command}`" in (ROOT / "README.md").read_text()
    result = snakemake(study.configs, "-n", "passive", "--forcerun", "passive_figures")
    assert result.returncode == 0, result.stderr[-2000:]
    assert planned_jobs(result.stdout + result.stderr) == {"passive_figures": 1, "passive": 1}


def test_interrupted_run_recovers_byte_identical_with_locks(study, tmp_path):
    """A run killed mid-job (SIGKILL, so its lock and incomplete markers stay) is recovered with --unlock and
    --rerun-incomplete; the workflow runs with Snakemake's locking (no --nolock) in a private copy, and its road
    outputs are the study's, byte for byte. The target is road_figures, the smallest with a job after another
    (its plot after the profiles), so that a kill can fall between two jobs' records."""
    from qsusp.bench_pipeline import copy_workflow

    workdir = tmp_path / "wf"
    copy_workflow(ROOT, workdir)
    local = variant_file(workdir, "local_outdir", {"outdir": "results"})
    cmd = [sys.executable, "-m", "snakemake", "--cores", "1", "road_figures", "--configfile", *map(str, study.configs),
           str(local)]
    run = subprocess.Popen(cmd, cwd=workdir, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           start_new_session=True)
    incomplete, profiles = workdir / ".snakemake/incomplete", workdir / "results/road/profiles.csv"
    deadline = time.monotonic() + HANG_GUARD_S
    # kill while road_figures runs, after road_profiles has finished
    while not (profiles.exists() and incomplete.is_dir() and any(incomplete.iterdir())):
        assert run.poll() is None and time.monotonic() < deadline, "the run ended before it could be interrupted"
        time.sleep(0.05)
    os.killpg(run.pid, signal.SIGKILL)
    run.wait()
    again = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=HANG_GUARD_S)
    # refused: the killed job's output is marked incomplete (and the dead run's lock may remain)
    assert again.returncode != 0 and "--rerun-incomplete" in again.stdout + again.stderr
    assert subprocess.run(cmd + ["--unlock"], cwd=workdir, capture_output=True, timeout=HANG_GUARD_S).returncode == 0
    recovered = subprocess.run(cmd + ["--rerun-incomplete"], cwd=workdir, capture_output=True, text=True,
                               timeout=HANG_GUARD_S)
    assert recovered.returncode == 0, recovered.stderr[-3000:]
    parts = ["road/profiles.csv", "figures/fig_3_1.png", "figures/fig_3_2.png"]
    assert tree_sha256(workdir / "results", parts) == tree_sha256(study.outdir, parts)
    assert not list((workdir / "results").rglob(".*.tmp*"))  # no temporary file is left behind


def test_a_fresh_run_is_byte_identical_to_the_study(study, tmp_path):
    fresh = variant_file(tmp_path, "fresh_outdir", {"outdir": str(tmp_path / "results")})
    result = snakemake([*study.configs, fresh], "road_profiles", "passive_tables")
    assert result.returncode == 0, result.stderr[-3000:]
    for part in ("road/profiles.csv", "tables/table_4_2.csv"):
        assert (tmp_path / "results" / part).read_bytes() == (study.outdir / part).read_bytes(), part


OUTCOME_COLUMNS = ["targets_met", "status", "reason", "on_bound", "start", "evaluations"]
DESIGN = ["group", "no", "k1", "k2", "k3", "k4", "rcp", "dtl_n", "sws_cm"]
# Every output contract of docs/architecture.md (file -> the columns it must hold), checked on the study
CONTRACTS = {
    "road/profiles.csv": ["t"],
    "tables/passive_map.csv": ["mass_ratio", "fn_hz", "gamma", "ks", "cs", "rcp", "dtl_n", "sws_cm"],
    "tables/table_4_1.csv": ["group", "no", "sws_cm", "rcp", "dtl_n", "fn_hz", "gamma"],
    "tables/table_4_2.csv": ["group", "no", "sws_cm", "rcp", "dtl_n", "fn_hz", "gamma"],
    "tables/table_4_3.csv": ["group", "no", "rcp_pct", "dtl_pct", "fn_pct", "gamma"],
    "tables/absorber_gain.csv": ["rcp_gain_pct", "dtl_gain_pct"],
    "tables/table_5_1_check.csv": DESIGN,
    "tables/table_5_2_check.csv": DESIGN,
    "tables/table_5_1.csv": ["group", "no", "q1", "q2", *DESIGN[2:], *OUTCOME_COLUMNS],
    "tables/table_5_2.csv": ["group", "no", "q1", "q2", *DESIGN[2:], *OUTCOME_COLUMNS],
    **{f"tables/table_6_{n}_check.csv": [*DESIGN, "off_fraction"] for n in (1, 2, 3)},
    **{f"tables/table_6_{n}.csv": [*DESIGN, "off_fraction", *OUTCOME_COLUMNS] for n in (1, 2, 3)},
    "tables/slowactive_bandwidth.csv": ["ks", "gamma", "fc_hz", "rcp", "dtl_n", "sws_cm", "k1", "k2", "k3", "k4"],
    "tables/table_7_1_check.csv": ["group", "no", "ks", "cs", *DESIGN[2:]],
    "tables/table_7_1.csv": ["group", "no", "ks", "cs", *DESIGN[2:], *OUTCOME_COLUMNS],
    "tables/table_a_1.csv": ["group", "no", "rcp", "dtl_n", "ks", "cs"],
    "tables/table_a_2.csv": ["system", "condition", "rcp", "dtl_n", "sws_cm"],
    "tables/ch8_ratios.csv": ["sws_cm", "ratio"],
    "tables/claims.csv": ["id", "claim", "chapter", "evidence", "value", "holds"],
    "tables/claims_best.csv": ["id", "claim", "chapter", "evidence", "value", "holds"],
    "tables/best_bounds.csv": ["laws", "tables", "parameter", "lower", "upper", "unit"],
    "tables/weightings.csv": ["f_hz", "w2", "wk", "wb"],
    "tables/road_classes.csv": ["road_class", "gd_n0_m3", "gd_lower_m3", "gd_upper_m3"],
    "tables/envelope.csv": ["system", "road", "speed_ms", "tuning", "rcp", "aw_wk_ms2", "comfort", "dtl_n",
                            "dtl_ratio", "sws_cm", "p_travel", "p_travel_ci", "strikes_per_km", "p_lift", "p_lift_ci",
                            "contact_ok"],
}
BEST_TABLES = ("5_1", "5_2", "6_1", "6_2", "6_3", "7_1")


def _best_columns(t):
    """The columns of ``table_<t>_best.csv`` that docs/architecture.md names (the key columns first)."""
    key = ["group", "no", "ks", "cs"] if t == "7_1" else ["group", "no"]  # 7_1: its Ks, Cs as printed
    metrics = [c for m in ("rcp", "dtl_n", "sws_cm") for c in (m, f"{m}_thesis")]
    semiactive = ["rcp_ci_pct", "off_fraction"] if t.startswith("6_") else []
    return [*key, "k1", "k2", "k3", "k4", *metrics, "rcp_gain_pct", "targets_met", "on_bound", "evaluations",
            "seconds", *semiactive, "sws_target_cm", "dtl_target_n", "target_note", "status", "start", "reason",
            "rcp_weight_family", "dtl_floor_n"]


def test_whole_study_for_another_car_meets_every_contract(study):
    outdir = study.outdir
    for name, columns in CONTRACTS.items():
        frame = pd.read_csv(outdir / name)
        assert set(columns) <= set(frame.columns), (name, set(columns) - set(frame.columns))
        assert len(frame) > 0, name
    assert pd.read_csv(outdir / "tables/claims.csv").columns[0] == "id"
    assert list(pd.read_csv(outdir / "tables/envelope.csv").columns) == CONTRACTS["tables/envelope.csv"]
    figures = {p.name for p in (outdir / "figures").glob("fig_*.png")}
    assert {"fig_3_1.png", "fig_4_15.png", "fig_5_10.png", "fig_6_11.png", "fig_7_11.png", "fig_8_3.png",
            "fig_a_8.png", "fig_2_1.png", "fig_3_3.png", "fig_3_4.png", "fig_4_1.png", "fig_4_12.png", "fig_7_1.png",
            "fig_a_1.png", "fig_env_1.png"} <= figures
    html = (outdir / "report/report.html").read_text()
    assert "Table 4.1" in html and "Table A.2" in html and 'id="findings"' in html
    # the variant really is another car: its passive table differs from the thesis's
    table = pd.read_csv(outdir / "tables/table_4_1.csv")
    assert not (abs(table["rcp"] / table["rcp_thesis"] - 1) < 0.01).all()


def test_the_finished_study_has_its_pdf_report(finished_study):
    data = (finished_study.outdir / "report/report.pdf").read_bytes()
    assert data[:5] == b"%PDF-" and b"%%EOF" in data[-64:]
    assert not list((finished_study.outdir / "report").glob(".*.tmp*"))  # the atomic write left nothing behind


@pytest.mark.parametrize("t", BEST_TABLES)
def test_best_design_table_meets_its_contract(study, t):
    best = pd.read_csv(study.outdir / f"tables/table_{t}_best.csv")
    columns = _best_columns(t)
    assert set(columns) <= set(best.columns), set(columns) - set(best.columns)
    n_key = 4 if t == "7_1" else 2
    assert list(best.columns[:n_key]) == columns[:n_key]  # the row's key first
    published = pd.read_csv(study.outdir / f"tables/table_{t}.csv")
    assert len(best) == len(published) > 0  # one best design per design row
    assert set(best["status"]) <= {"met", "not met", "outside family", "infeasible"}
    assert (best["targets_met"] == (best["status"] == "met")).all()
    # rcp_gain_pct = (thesis - best) / thesis x 100
    gain = (best["rcp_thesis"] - best["rcp"]) / best["rcp_thesis"] * 100
    assert best["rcp_gain_pct"].to_numpy() == pytest.approx(gain.to_numpy(), rel=1e-4, abs=1e-3, nan_ok=True)  # 6 digits written
    met = best[best["targets_met"]]
    assert (abs(met["sws_cm"] / met["sws_target_cm"] - 1) <= study.config["best"]["sws_rtol"] + 1e-9).all()
    assert (met["dtl_n"] / met["dtl_target_n"] - 1 <= study.config["best"]["dtl_rtol"] + 1e-9).all()


def test_envelope_meets_its_contract(study):
    frame = pd.read_csv(study.outdir / "tables/envelope.csv")
    section = study.config["envelope"]
    assert set(frame["road"]) == {*section["classes"], "thesis"} and set(frame["speed_ms"]) == set(section["speeds"])
    assert set(frame["tuning"]) == {"fixed", "adaptive"}
    configured = {s["name"] for s in section["systems"]}
    systems = set(frame["system"])
    # besides the configured ones: the best designs and the registered types beyond the thesis (summary names them)
    registered = {p["system"] for p in json.loads((study.outdir / "tables/envelope_summary.json").read_text())
                  ["registry_systems"]}
    assert configured <= systems and all(s.startswith("best ") or s in registered for s in systems - configured)
    assert len(frame) == len(systems) * (len(section["classes"]) + 1) * len(section["speeds"]) * 2
    assert set(frame["comfort"]) <= {"not uncomfortable", "a little uncomfortable", "fairly uncomfortable",
                                     "uncomfortable", "very uncomfortable", "extremely uncomfortable"}
    assert ((frame["p_travel"] >= 0) & (frame["p_travel"] <= 1)).all()
