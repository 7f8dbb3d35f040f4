"""The ``qsusp`` command's output and exit status when the output cannot be written or the input overflows."""

import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import HANG_GUARD_S

from qsusp.cli import EXIT_BAD_INPUT, EXIT_OUTPUT, main

ROOT = Path(__file__).resolve().parents[1]
PASSIVE = ["passive", "--fn", "1.0", "--gamma", "0.4"]


def _qsusp(args, **kwargs):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "qsusp.cli", *args], capture_output=kwargs.pop("capture", True),
                          text=True, timeout=HANG_GUARD_S, env=env, cwd=ROOT, **kwargs)


def _one_line(stderr):
    assert stderr.count("\n") == 1 and "Traceback" not in stderr, stderr
    return stderr


@pytest.mark.parametrize("args", [PASSIVE, ["check", "config.yaml"]])
def test_closed_stdout_is_one_line_and_exit_4(args):
    result = subprocess.run([sys.executable, "-m", "qsusp.cli", *args], stdout=None, stderr=subprocess.PIPE,
                            text=True, timeout=HANG_GUARD_S, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)},
                            preexec_fn=lambda: os.close(1))
    assert result.returncode == EXIT_OUTPUT
    assert "cannot write the output: standard output is closed" in _one_line(result.stderr)


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="no /dev/full")
@pytest.mark.parametrize("args", [PASSIVE, ["check", "config.yaml"], PASSIVE + ["--json"]])
def test_full_disk_is_one_line_and_exit_4(args):
    with open("/dev/full", "w") as full:
        result = _qsusp(args, capture=False, stdout=full, stderr=subprocess.PIPE)
    assert result.returncode == EXIT_OUTPUT
    assert "cannot write the output: No space left on device" in _one_line(result.stderr)


def test_broken_pipe_is_one_line_and_exit_4():
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    read, write = os.pipe()
    os.close(read)  # the reader has gone before the first byte: every write is a broken pipe
    process = subprocess.Popen([sys.executable, "-m", "qsusp.cli", *PASSIVE], stdout=write, stderr=subprocess.PIPE,
                               text=True, cwd=ROOT, env=env)
    os.close(write)
    _, stderr = process.communicate(timeout=HANG_GUARD_S)
    assert process.returncode == EXIT_OUTPUT
    assert "cannot write the output: broken pipe" in _one_line(stderr)


@pytest.mark.parametrize("argv, option", [
    (["passive", "--fn", "1e308", "--gamma", "0.4"], "--fn"),
    (["passive", "--ks", "1e308", "--cs", "1000"], "--ks"),
    (["passive", "--ks", "10000", "--cs", "1e300"], "--cs"),
    (["active", "--gains", "1e308", "0", "0", "0"], "--gains"),
    (["active", "--gains", "0", "0", "0", "0", "--ks", "1e300"], "--ks"),
])
def test_overflowing_input_is_bad_input_naming_the_option(capsys, argv, option):
    assert main(argv) == EXIT_BAD_INPUT
    err = _one_line(capsys.readouterr().err)
    assert err.startswith(f"qsusp {argv[0]}: {option}: ") and ("overflow" in err or "too large" in err)


def test_undamped_design_is_not_called_unstable_for_rounding_noise(capsys):
    assert main(["passive", "--fn", "1.0", "--gamma", "0", "--json"]) == 0
    assert '"rcp"' in capsys.readouterr().out
    # a design that really is unstable still is (exit 3, its eigenvalue named)
    assert main(["active", "--gains", "0", "0", "0", "2000"]) == 3
    assert "eigenvalue" in capsys.readouterr().err


def test_config_file_problems_name_the_file(tmp_path, capsys):
    latin = tmp_path / "latin.yaml"
    latin.write_bytes(b"road: {speed: 2\xe90}\n")
    empty = tmp_path / "empty.yaml"
    empty.write_text("")
    for path, message in ((latin, "not UTF-8"), (empty, "is empty")):
        for argv in (PASSIVE + ["--config", str(path)], ["check", str(ROOT / "config.yaml"), str(path)]):
            assert main(argv) == EXIT_BAD_INPUT
            err = _one_line(capsys.readouterr().err)
            assert str(path) in err and message in err


def test_semiactive_rules_do_not_refuse_a_frequency_domain_evaluation(capsys):
    assert main(PASSIVE + ["--df", "0.1"]) == 0
    capsys.readouterr()
    assert main(["semiactive", "--gains", "42714", "-44000", "1326", "-4500", "--family", "limited_state",
                 "--df", "0.1"]) == EXIT_BAD_INPUT
    assert "--df: must be a multiple of 1 / (road_profiles.duration - semiactive.transient)" in \
        _one_line(capsys.readouterr().err)
