"""The qsusp command, run in-process: numbers against the library and the thesis's tables."""

import json
from pathlib import Path

import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road, evaluate, two_mass
from qsusp import semiactive as sa
from qsusp.cli import main
from qsusp.io import read_thesis_table
from qsusp.road import random_phases, sine_sum_profiles
from qsusp.vehicle import damping_coefficient, spring_stiffness


def run_json(capsys, *argv):
    assert main([*argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_passive_by_fn_gamma_reproduces_table_4_1(capsys, thesis_dir):
    thesis = read_thesis_table(thesis_dir / "table_4_1.csv").iloc[:5]
    rows = run_json(capsys, "passive", "--fn", *map(str, thesis["fn_hz"]), "--gamma", *map(str, thesis["gamma"]))
    assert len(rows) == 5
    for row, (_, published) in zip(rows, thesis.iterrows()):
        # the printed fn is rounded to 4 digits: 1 % on RCP and DTL, 0.5 % on SWS
        assert row["rcp"] == pytest.approx(published["rcp"], rel=0.01)
        assert row["dtl_n"] == pytest.approx(published["dtl_n"], rel=0.01)
        assert row["sws_cm"] == pytest.approx(published["sws_cm"], rel=0.005)


def test_passive_by_ks_cs_equals_the_library_on_another_car_and_road(capsys):
    rows = run_json(capsys, "passive", "--ks", "16000", "--cs", "1200", "--body-mass", "300", "--wheel-mass", "40",
                    "--speed", "30", "--roughness", "5e-6")
    metrics = evaluate(two_mass(QuarterCar(300, 40, 120000.0), 16000, 1200), Road(5e-6, 2.5, 30), Band(0.25, 15.0, 0.25))
    (row,) = rows
    expected = (float(metrics.rcp), float(metrics.dtl), float(metrics.sws_cm))  # pytest 9.2 refuses 0-d arrays
    assert (row["rcp"], row["dtl_n"], row["sws_cm"]) == pytest.approx(expected,
                                                                      rel=1e-12)
    assert row["fn_hz"] == pytest.approx(np.sqrt(16000 / 300) / (2 * np.pi))
    assert row["gamma"] == pytest.approx(1200 / (2 * np.sqrt(16000 * 300)))


def test_config_file_then_options(capsys, tmp_path):
    (tmp_path / "c.yaml").write_text("vehicle: {body_mass: 250.0, wheel_mass: 31.25, tyre_stiffness: 120000.0}\n"
                                     "road: {roughness: 3.14e-6, exponent: 2.5, speed: 20.0}\n"
                                     "band: {f_min: 0.25, f_max: 15.0, df: 0.25}\n")
    (row,) = run_json(capsys, "passive", "--fn", "1.2", "--gamma", "0.4", "--config", str(tmp_path / "c.yaml"),
                      "--speed", "10")
    ks = spring_stiffness(1.2, 250.0)
    metrics = evaluate(two_mass(QuarterCar(250, 31.25, 120000.0), ks, damping_coefficient(0.4, ks, 250.0)),
                       Road(3.14e-6, 2.5, 10.0), Band(0.25, 15.0, 0.25))
    assert row["rcp"] == pytest.approx(float(metrics.rcp), rel=1e-12)


def test_active_full_state_law_reproduces_table_5_1(capsys, thesis_dir):
    # row a3's printed DTL (826 N) is 4.4 % below what its printed gains give: left out (chapter 5's erratum)
    thesis = read_thesis_table(thesis_dir / "table_5_1.csv").iloc[[0, 1, 3, 4, 6]]
    argv = ["active", "--road-relative"]
    for gains in thesis[["k1", "k2", "k3", "k4"]].to_numpy():
        argv += ["--gains", *map(str, gains)]
    rows = run_json(capsys, *argv)
    for row, (_, published) in zip(rows, thesis.iterrows()):
        assert row["rcp"] == pytest.approx(published["rcp"], rel=0.005)
        assert row["dtl_n"] == pytest.approx(published["dtl_n"], rel=0.005)
        assert row["sws_cm"] == pytest.approx(published["sws_cm"], rel=0.005)


def test_active_table_output_and_unstable_law(capsys):
    gains = ["45769", "-51015", "1378", "-4939"]
    assert main(["active", "--road-relative", "--gains", *gains]) == 0
    text = capsys.readouterr().out
    header, line = text.strip().splitlines()
    assert header.split() == ["system", "ks", "cs", "k1", "k2", "k3", "k4", "rcp", "dtl_n", "sws_cm"]
    metrics = evaluate(two_mass(QuarterCar(250.0, 50.0, 120000.0), 0, 0, gains=np.array(gains, float), road_relative=True),
                       Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25))
    assert float(line.split()[-3]) == pytest.approx(float(metrics.rcp), rel=1e-4)
    # no spring and no damping: the body floats on an undamped actuator-free wheel
    assert main(["active", "--gains", "0", "0", "0", "0"]) == 3
    error = capsys.readouterr().err
    assert "active law" in error and "non-negative real part" in error


def test_semiactive_equals_the_simulator(capsys):
    gains = [42714.0, -44000.0, 1326.0, -4500.0]  # Table 6.2 a1
    (row,) = run_json(capsys, "semiactive", "--family", "limited_state", "--profiles", "2", "--seed", "7",
                      "--gains", *map(str, gains))
    f = Band(0.25, 15.0, 0.25).frequencies
    t = np.arange(3072) / 512.0
    y = sine_sum_profiles(t, f, Road(3.14e-6, 2.5, 20.0).psd(f), 0.25, random_phases(2, f.size, 7))
    result = sa.simulate(QuarterCar(250.0, 50.0, 120000.0), sa.semiactive_law([gains], "limited_state"), y, 512.0, lag="gate",
                         time_constant=9.764e-3, substeps=1, transient=2.0, band=Band(0.25, 15.0, 0.25))
    assert row["rcp"] == pytest.approx(float(result.metrics.rcp[0]), rel=1e-12)
    assert row["sws_cm"] == pytest.approx(float(result.metrics.sws_cm[0]), rel=1e-12)
    assert 0 < row["off_fraction"] < 1
    assert row["family"] == "limited_state"


def test_passive_needs_a_complete_design(capsys):
    assert main(["passive", "--ks", "20000"]) == 2
    assert "give either --ks and --cs, or --fn and --gamma" in capsys.readouterr().err


@pytest.mark.parametrize("argv, message", [
    (["passive", "--fn", "-1", "--gamma", "0.4"], "--fn: must be positive, got -1.0"),
    (["passive", "--fn", "nan", "--gamma", "0.4"], "--fn: must be a finite number, got nan"),
    (["passive", "--fn", "1", "--gamma", "0.4", "--speed", "inf", "--json"], "--speed: must be a finite number"),
    (["passive", "--fn", "1", "--gamma", "0.4", "--f-max", "inf"], "--f-max: must be a finite number"),
    (["passive", "--ks", "20000", "--cs", "-5"], "--cs: must be non-negative"),
    (["passive", "--fn", "1", "--gamma", "0.4", "--body-mass", "-250"], "--body-mass: "),
    (["passive", "--fn", "1", "--gamma", "0.4", "--df", "1e-7"],
     "limits.max_lines: the analysis lines of band would be 147,500,001"),
    (["semiactive", "--family", "limited_state", "--gains", "nan", "44000", "1326", "4500"],
     "--gains: must be a finite number"),
])
def test_non_physical_input_is_one_line_and_exit_2(capsys, argv, message):
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    (line,) = captured.err.strip().splitlines()
    assert message in line


@pytest.mark.parametrize("text, message", [
    (None, "missing.yaml: cannot read the config file"),
    ("vehicle: {body_mass: 250\n  wheel: [1,\n", "c.yaml:2:8: YAML syntax error"),
    ("vehicle: {body_mas: 300}\n", "c.yaml: vehicle.body_mas: unknown key; did you mean 'body_mass'?"),
    ("vehicel: {body_mass: 300}\n", "c.yaml: vehicel: unknown key; did you mean 'vehicle'?"),
    ("road: {speed: .nan}\n", "c.yaml: road.speed: must be a finite number"),
    ("- 1\n- 2\n", "c.yaml: a config file must be a mapping"),
])
def test_bad_config_file_is_one_line_and_exit_2(capsys, tmp_path, text, message):
    path = tmp_path / ("missing.yaml" if text is None else "c.yaml")
    if text is not None:
        path.write_text(text)
    assert main(["passive", "--fn", "1", "--gamma", "0.4", "--config", str(path)]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert message in line


def test_partial_config_with_yaml_1_2_numbers(capsys, tmp_path):
    (tmp_path / "c.yaml").write_text("vehicle: {body_mass: 3e+2}\nroad: {roughness: 5e-6}\n")
    (row,) = run_json(capsys, "passive", "--ks", "16000", "--cs", "1200", "--config", str(tmp_path / "c.yaml"))
    metrics = evaluate(two_mass(QuarterCar(300, 50, 120000.0), 16000, 1200), Road(5e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25))
    assert row["rcp"] == pytest.approx(float(metrics.rcp), rel=1e-12)


def test_diverging_semiactive_law_exits_3_naming_where(capsys):
    # Table 6.2 a1 with every sign flipped: a negative spring, the body runs away
    argv = ["semiactive", "--family", "limited_state", "--profiles", "2", "--gains", "42714", "-44000", "1326",
            "-4500", "--gains", "-42714", "44000", "-1326", "4500"]
    assert main(argv) == 3
    captured = capsys.readouterr()
    assert captured.out == ""
    (line,) = captured.err.strip().splitlines()
    assert "semi-active limited_state law[1]: the simulation diverges on road profile" in line
    assert " at sample " in line and "t = " in line


def test_json_is_strict_and_batches_are_chunked(capsys, monkeypatch):
    import qsusp.cli as cli

    monkeypatch.setattr(cli, "CHUNK_ELEMENTS", 120)  # two designs per evaluation on the 60 lines
    fn = [f"{1 + 0.01 * i:.2f}" for i in range(5)]
    text = (main(["passive", "--fn", *fn, "--gamma", "0.4", "--json"]), capsys.readouterr().out)[1]
    rows = json.loads(text, parse_constant=lambda name: pytest.fail(f"non-strict JSON constant {name}"))
    whole = evaluate(two_mass(QuarterCar(250.0, 50.0, 120000.0), spring_stiffness(np.array(fn, float), 250.0),
                              damping_coefficient(0.4, spring_stiffness(np.array(fn, float), 250.0), 250.0)),
                     Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25))
    assert [r["rcp"] for r in rows] == pytest.approx(whole.rcp, rel=1e-12)


def test_check_validates_merged_files(capsys, tmp_path):
    root = Path(__file__).resolve().parents[1]
    (tmp_path / "v.yaml").write_text(f"outdir: {tmp_path / 'out'}\nroad: {{speed: 30.0}}\n")
    assert main(["check", str(root / "config.yaml"), str(tmp_path / "v.yaml")]) == 0
    assert "valid" in capsys.readouterr().out
    (tmp_path / "bad.yaml").write_text("road: {speed: .inf}\n")
    assert main(["check", str(root / "config.yaml"), str(tmp_path / "bad.yaml")]) == 2
    assert "road.speed: must be a finite number" in capsys.readouterr().err
