"""End-to-end runs of the workflow on a small configuration."""

import hashlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml
from conftest import HANG_GUARD_S

pytestmark = pytest.mark.workflow
ROOT = Path(__file__).resolve().parents[1]


def snakemake(config, *args, cwd=ROOT):
    # targets go before --configfile, which takes several values
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "--nolock", *args, "--configfile", str(config)]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=HANG_GUARD_S)


def snakemake_files(configs, *args, cwd=ROOT, lock=False):
    """snakemake with several --configfile files merged in order; ``lock``: without --nolock."""
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", *([] if lock else ["--nolock"]), *args,
           "--configfile", *map(str, configs)]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=HANG_GUARD_S)


def tree_sha256(folder, files=None):
    """One sha256 over the relative paths and bytes of every file under ``folder`` (or of ``files`` in it)."""
    digest = hashlib.sha256()
    paths = [folder / f for f in files] if files else [p for p in folder.rglob("*") if p.is_file()]
    for path in sorted(paths):
        digest.update(str(path.relative_to(folder)).encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def small_config(tmp_path, changes=None):
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["outdir"] = str(tmp_path / "results")
    config["passive"]["map_fn_hz"]["points"] = 8
    config["passive"]["absorber_ratios"] = [0.0, 0.2, 0.5, 1.0]
    for (section, key), value in (changes or {}).items():
        config[section][key] = value
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(config))
    return path, Path(config["outdir"])


@pytest.fixture(scope="module")
def chapter_run(tmp_path_factory):
    tmp_path = tmp_path_factory.mktemp("pipeline")
    config, outdir = small_config(tmp_path)
    result = snakemake(config, "road", "passive")
    assert result.returncode == 0, result.stderr[-3000:]
    return tmp_path, config, outdir


def test_chapters_write_their_contracts(chapter_run):
    _, _, outdir = chapter_run
    profiles = pd.read_csv(outdir / "road/profiles.csv")
    assert list(profiles.columns) == ["t"] + [f"profile_{k}" for k in range(1, 6)]
    assert len(profiles) == 3072 and profiles["t"].iloc[-1] == pytest.approx(6 - 1 / 512)
    assert list(pd.read_csv(outdir / "tables/passive_map.csv").columns) == \
        ["mass_ratio", "fn_hz", "gamma", "ks", "cs", "rcp", "dtl_n", "sws_cm"]
    table = pd.read_csv(outdir / "tables/table_4_1.csv")
    for column in ("group", "no", "sws_cm", "rcp", "dtl_n", "fn_hz", "gamma", "rcp_thesis", "fn_hz_thesis"):
        assert column in table.columns
    assert (abs(table["rcp"] / table["rcp_thesis"] - 1) < 0.01).all()
    gain = pd.read_csv(outdir / "tables/absorber_gain.csv")
    assert {"rcp_gain_pct", "dtl_gain_pct"} <= set(gain.columns)
    for n in (2, 3, 4, 9, 10, 11, 13, 14, 15):
        assert (outdir / f"figures/fig_4_{n}.png").stat().st_size > 10000


def test_second_run_has_nothing_to_do(chapter_run):
    _, config, _ = chapter_run
    result = snakemake(config, "-n", "road", "passive")
    assert result.returncode == 0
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
def test_a_config_key_reruns_only_the_rules_that_read_it(chapter_run, section, key, value, reruns):
    tmp_path, config, outdir = chapter_run
    variant = yaml.safe_load(config.read_text())
    variant[section][key] = value
    path = tmp_path / f"variant_{key}.yaml"
    path.write_text(yaml.safe_dump(variant))
    result = snakemake(path, "-n", "road", "passive")
    assert result.returncode == 0, result.stderr[-2000:]
    assert _planned(result) - {"road", "passive"} == reruns


def test_bad_config_stops_before_any_job_and_keeps_outputs(chapter_run):
    tmp_path, _, outdir = chapter_run
    table = outdir / "tables/table_4_1.csv"
    before = (table.stat().st_mtime_ns, table.read_bytes())
    (tmp_path / "bad").mkdir()
    bad, _ = small_config(tmp_path / "bad", {("vehicle", "body_mass"): -250.0})
    bad_text = yaml.safe_load(bad.read_text())
    bad_text["outdir"] = str(outdir)
    bad.write_text(yaml.safe_dump(bad_text))
    result = snakemake(bad, "passive")
    assert result.returncode != 0
    assert "vehicle.body_mass" in result.stderr + result.stdout
    assert (table.stat().st_mtime_ns, table.read_bytes()) == before


def test_model_diagrams_of_a_variant_car_show_its_values(tmp_path):
    config, outdir = small_config(tmp_path, {("vehicle", "body_mass"): 321.0, ("vehicle", "wheel_mass"): 43.0,
                                             ("slowactive", "design_cutoff_hz"): 3.0})
    result = snakemake(config, "active_diagrams", "slowactive_diagrams")
    assert result.returncode == 0, result.stderr[-3000:]
    for rule, figure in (("active_diagrams", "fig_2_1"), ("slowactive_diagrams", "fig_7_1")):
        assert (outdir / f"figures/{figure}.png").stat().st_size > 10000
        labels = (outdir / f"logs/{rule}.log").read_text()
        assert "$m_b$ = 321 kg" in labels and "$m_w$ = 43 kg" in labels and "250 kg" not in labels
    assert "$f_c$ = 3 Hz" in (outdir / "logs/slowactive_diagrams.log").read_text()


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


@pytest.mark.parametrize("case", sorted(BAD_VARIANTS))
def test_bad_variant_starts_no_job_and_results_stay_byte_identical(chapter_run, case):
    tmp_path, config, outdir = chapter_run
    text, message = BAD_VARIANTS[case]
    variant = tmp_path / f"{case}.yaml"
    variant.write_text(text)
    before = tree_sha256(outdir)
    result = snakemake_files([config, variant], "road", "passive")
    output = result.stdout + result.stderr
    assert result.returncode != 0
    assert message in output
    assert "Job stats" not in output and "rule " not in output  # no plan was made, no job started
    assert tree_sha256(outdir) == before


def test_readme_command_forces_one_rule(chapter_run):
    from qsusp.bench_pipeline import planned_jobs

    _, config, _ = chapter_run
    command = "snakemake --cores 2 passive --forcerun passive_figures"
    assert f"`{command}`" in (ROOT / "README.md").read_text()
    result = snakemake(config, "-n", "passive", "--forcerun", "passive_figures")
    assert result.returncode == 0, result.stderr[-2000:]
    assert planned_jobs(result.stdout + result.stderr) == {"passive_figures": 1, "passive": 1}


def test_interrupted_run_recovers_byte_identical_with_locks(chapter_run, tmp_path):
    """A run killed mid-job (SIGKILL, so its lock and incomplete markers stay) is recovered with --unlock and
    --rerun-incomplete; the workflow runs with Snakemake's locking (no --nolock) in a private copy."""
    from qsusp.bench_pipeline import copy_workflow

    _, reference_config, reference = chapter_run
    workdir = tmp_path / "wf"
    copy_workflow(ROOT, workdir)
    config = yaml.safe_load(reference_config.read_text())
    config["outdir"] = "results"
    (workdir / "small.yaml").write_text(yaml.safe_dump(config))
    cmd = [sys.executable, "-m", "snakemake", "--cores", "1", "road", "--configfile", "small.yaml"]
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
    assert tree_sha256(workdir / "results", parts) == tree_sha256(reference, parts)
    assert not list((workdir / "results").rglob(".*.tmp*"))  # no temporary file is left behind


def test_reruns_are_byte_identical(tmp_path):
    config, outdir = small_config(tmp_path)
    assert snakemake(config, "road_profiles", "passive_tables").returncode == 0
    first = {p: (outdir / p).read_bytes() for p in ("road/profiles.csv", "tables/table_4_2.csv")}
    assert snakemake(config, "--forceall", "road_profiles", "passive_tables").returncode == 0
    assert first == {p: (outdir / p).read_bytes() for p in first}


# Every output contract (file -> the columns it must hold), checked on a whole run for another car, road speed and tyre.
CONTRACTS = {
    "road/profiles.csv": ["t"],
    "tables/passive_map.csv": ["mass_ratio", "fn_hz", "gamma", "ks", "cs", "rcp", "dtl_n", "sws_cm"],
    "tables/table_4_1.csv": ["group", "no", "sws_cm", "rcp", "dtl_n", "fn_hz", "gamma"],
    "tables/table_4_2.csv": ["group", "no", "sws_cm", "rcp", "dtl_n", "fn_hz", "gamma"],
    "tables/table_4_3.csv": ["group", "no", "rcp_pct", "dtl_pct", "fn_pct", "gamma"],
    "tables/absorber_gain.csv": ["rcp_gain_pct", "dtl_gain_pct"],
    "tables/table_5_1_check.csv": ["group", "no", "k1", "k2", "k3", "k4", "rcp", "dtl_n", "sws_cm"],
    "tables/table_5_2_check.csv": ["group", "no", "k1", "k2", "k3", "k4", "rcp", "dtl_n", "sws_cm"],
    "tables/table_5_1.csv": ["group", "no", "q1", "q2", "k1", "k2", "k3", "k4", "rcp", "dtl_n", "sws_cm"],
    "tables/table_5_2.csv": ["group", "no", "q1", "q2", "k1", "k2", "k3", "k4", "rcp", "dtl_n", "sws_cm"],
    **{f"tables/table_6_{n}{s}.csv": ["group", "no", "k1", "k2", "k3", "k4", "rcp", "dtl_n", "sws_cm"]
       for n in (1, 2, 3) for s in ("", "_check")},
    "tables/slowactive_bandwidth.csv": ["ks", "gamma", "fc_hz", "rcp", "dtl_n", "sws_cm", "k1", "k2", "k3", "k4"],
    "tables/table_7_1_check.csv": ["group", "no", "ks", "cs", "k1", "k2", "k3", "k4", "rcp", "dtl_n", "sws_cm"],
    "tables/table_7_1.csv": ["group", "no", "ks", "cs", "k1", "k2", "k3", "k4", "rcp", "dtl_n", "sws_cm"],
    "tables/table_a_1.csv": ["group", "no", "rcp", "dtl_n", "ks", "cs"],
    "tables/table_a_2.csv": ["system", "condition", "rcp", "dtl_n", "sws_cm"],
    "tables/ch8_ratios.csv": ["sws_cm", "ratio"],
    "tables/claims.csv": ["claim", "chapter", "evidence", "value", "holds"],
}


def test_whole_study_for_another_car(tmp_path):
    config = {"outdir": str(tmp_path / "results"), "road": {"speed": 30.0},
              "vehicle": {"body_mass": 300.0, "wheel_mass": 40.0, "tyre_stiffness": 150000.0}}
    path = tmp_path / "car.yaml"
    path.write_text(yaml.safe_dump(config))
    result = snakemake(path)
    assert result.returncode == 0, result.stderr[-4000:]
    outdir = tmp_path / "results"
    for name, columns in CONTRACTS.items():
        frame = pd.read_csv(outdir / name)
        assert set(columns) <= set(frame.columns), (name, set(columns) - set(frame.columns))
        assert len(frame) > 0, name
    figures = {p.name for p in (outdir / "figures").glob("fig_*.png")}
    assert {"fig_3_1.png", "fig_4_15.png", "fig_5_10.png", "fig_6_11.png", "fig_7_11.png", "fig_8_3.png",
            "fig_a_8.png", "fig_2_1.png", "fig_3_3.png", "fig_3_4.png", "fig_4_1.png", "fig_4_12.png", "fig_7_1.png",
            "fig_a_1.png"} <= figures
    html = (outdir / "report/report.html").read_text()
    assert "Table 4.1" in html and "Table A.2" in html and 'id="findings"' in html
    assert (outdir / "report/report.pdf").read_bytes()[:5] == b"%PDF-"
    # the variant really is another car: its passive table differs from the thesis's
    table = pd.read_csv(outdir / "tables/table_4_1.csv")
    assert not (abs(table["rcp"] / table["rcp_thesis"] - 1) < 0.01).all()
