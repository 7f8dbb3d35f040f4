"""Bad input, round two: one loader and one validation for Snakemake, ``qsusp check`` and ``qsusp --config``."""

import copy
import re
import time
from pathlib import Path

import pytest
import snakemake_worker
from conftest import HANG_GUARD_S

from qsusp.cli import main
from qsusp.config import MAX_YAML_VALUES, load_schema, load_yaml, validate_config, workflow_config
from qsusp.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = load_schema()
CONFIG_FILE = ROOT / "config.yaml"


@pytest.fixture(scope="module")
def config():
    return load_yaml(CONFIG_FILE)


def _write(tmp_path, name, text):
    path = tmp_path / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    return path


def _alias_bomb(depth=9, width=9):
    """Lists of aliases ``depth`` deep and ``width`` wide under an unknown key: width**depth values, 0.5 kB."""
    lines = ["bomb:", "  a0: &a0 [" + ", ".join(["x"] * width) + "]"]
    for i in range(1, depth):
        lines.append(f"  a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]")
    return "\n".join(lines) + "\n"


def test_duplicate_key_names_the_key_and_both_lines(tmp_path):
    path = _write(tmp_path, "fast.yaml", "outdir: results_30ms\nroad: {speed: 30.0}\noutdir: results\n")
    with pytest.raises(ConfigError, match=r"fast\.yaml:3: duplicate key 'outdir' \(first at line 1, again at "
                                          r"line 3"):
        load_yaml(path)
    nested = _write(tmp_path, "nested.yaml", "road:\n  speed: 30.0\n  roughness: 1.0e-6\n  speed: 20.0\n")
    with pytest.raises(ConfigError, match=r"duplicate key 'speed' \(first at line 2, again at line 4"):
        load_yaml(nested)


def test_merge_keys_may_be_overridden_without_a_duplicate(tmp_path):
    path = _write(tmp_path, "merge.yaml", "base: &b {speed: 20.0, roughness: 1.0}\nroad: {<<: *b, speed: 30.0}\n")
    assert load_yaml(path)["road"] == {"speed": 30.0, "roughness": 1.0}


#: CPU seconds (of this process, so other work on the machine does not count) within which an alias bomb must be
#: refused: walking its 9**9 values takes minutes, refusing it milliseconds, so the bound is far from both.
EXPANSION_CPU_S = 5.0

def test_alias_bomb_is_refused_before_it_expands(tmp_path):
    path = _write(tmp_path, "bomb.yaml", _alias_bomb())
    assert path.stat().st_size < 600
    start = time.process_time()
    with pytest.raises(ConfigError, match=f"more than {MAX_YAML_VALUES:,} values through its aliases"):
        load_yaml(path)
    assert time.process_time() - start < EXPANSION_CPU_S


def test_alias_bomb_built_in_python_is_refused_before_any_walk(config):
    leaf = ["x"] * 9
    for _ in range(8):
        leaf = [leaf] * 9  # shared references: 9**9 values, a few hundred objects
    bad = copy.deepcopy(config)
    bad["passive"]["map_gammas"] = leaf
    start = time.process_time()
    with pytest.raises(ConfigError, match="more than"):
        validate_config(bad, SCHEMA)
    assert time.process_time() - start < EXPANSION_CPU_S
    bad = copy.deepcopy(config)
    bad["bomb"] = leaf
    with pytest.raises(ConfigError, match="^bomb: unknown key"):
        validate_config(bad, SCHEMA)


def test_recursive_alias_is_refused(tmp_path):
    path = _write(tmp_path, "loop.yaml", "a: &a [1, *a]\n")
    with pytest.raises(ConfigError, match="recursive alias"):
        load_yaml(path)


def test_unknown_key_is_refused_before_the_finiteness_walk(config):
    bad = copy.deepcopy(config)
    bad["vehicle"]["body_mas"] = float("nan")
    with pytest.raises(ConfigError, match=r"^vehicle\.body_mas: unknown key; did you mean 'body_mass'"):
        validate_config(bad, SCHEMA)


def test_overflowing_text_number_is_refused_by_key(tmp_path, config):
    path = _write(tmp_path, "huge.yaml", "road_profiles: {duration: 1e400}\n")
    with pytest.raises(ConfigError, match=r"^road_profiles\.duration: must be a finite number"):
        validate_config(load_yaml(CONFIG_FILE) | {"road_profiles": {**config["road_profiles"],
                                                                      **load_yaml(path)["road_profiles"]}}, SCHEMA)
    bad = copy.deepcopy(config)
    bad["passive"]["absorber_comparison"]["sws_cm"] = "1e400"  # as Snakemake's YAML 1.1 reader leaves it
    with pytest.raises(ConfigError, match=r"^passive\.absorber_comparison\.sws_cm: must be a finite number"):
        validate_config(bad, SCHEMA)


@pytest.mark.parametrize("section, key, value, expected", [
    (("passive", "map_fn_hz"), "points", 60.0, 60),
    (("road_profiles",), "seed", 19880601.0, 19880601),
    (("road_profiles",), "n_profiles", 5.0, 5),
    (("road",), "speed", 20, 20.0),
])
def test_integers_written_as_floats_and_numbers_written_as_integers(config, section, key, value, expected):
    bad = copy.deepcopy(config)
    block = bad
    for part in section:
        block = block[part]
    block[key] = value
    checked = validate_config(bad, SCHEMA)
    for part in section:
        checked = checked[part]
    assert checked[key] == expected and type(checked[key]) is type(expected)


def test_non_integral_float_where_an_integer_is_wanted_is_refused(config):
    bad = copy.deepcopy(config)
    bad["passive"]["map_fn_hz"]["points"] = 60.5
    with pytest.raises(ConfigError, match=r"^passive\.map_fn_hz\.points: 60\.5 is not of type 'integer'"):
        validate_config(bad, SCHEMA)


def test_non_utf8_and_empty_files_name_the_file(tmp_path):
    with pytest.raises(ConfigError, match=r"latin\.yaml:2: not UTF-8"):
        load_yaml(_write(tmp_path, "latin.yaml", b"# car\nroad: {speed: 2\xe90}\n"))
    for text in ("", "# only a comment\n", "---\n"):
        with pytest.raises(ConfigError, match=r"empty\.yaml: the config file is empty"):
            load_yaml(_write(tmp_path, "empty.yaml", text))


def test_check_and_cli_refuse_what_the_workflow_refuses(tmp_path, capsys):
    dup = _write(tmp_path, "dup.yaml", "outdir: a\nroad: {speed: 30.0}\noutdir: b\n")
    empty = _write(tmp_path, "empty.yaml", "")
    for argv in (["check", str(CONFIG_FILE), str(dup)], ["check", str(CONFIG_FILE), str(empty)],
                 ["passive", "--fn", "1", "--gamma", "0.4", "--config", str(dup)]):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and ("duplicate key 'outdir'" in err or "is empty" in err)


def test_workflow_config_rereads_every_file_and_merges_cli_settings(tmp_path):
    variant = _write(tmp_path, "v.yaml", f"outdir: {tmp_path / 'out'}\nroad: {{speed: 30}}\n")
    config = workflow_config([CONFIG_FILE], [variant], {"band": {"f_min": 0.25, "f_max": 15.0, "df": 0.5}},
                             SCHEMA)
    assert config["road"]["speed"] == 30.0 and isinstance(config["road"]["speed"], float)
    assert config["band"]["df"] == 0.5
    dup = _write(tmp_path, "dup.yaml", "outdir: a\noutdir: b\n")
    with pytest.raises(ConfigError, match="duplicate key"):
        workflow_config([CONFIG_FILE], [dup], None, SCHEMA)


@pytest.mark.workflow  # it asks Snakemake (the marker's definition), so it is not in the fast suite
def test_snakemake_refuses_a_duplicate_key_in_a_configfile_before_any_job(tmp_path):
    dup = _write(tmp_path, "dup.yaml", f"outdir: {tmp_path / 'a'}\nroad: {{speed: 30.0}}\noutdir: {tmp_path / 'b'}\n")
    result = snakemake_worker.run(["-n", "--configfile", str(dup)], ROOT, timeout=HANG_GUARD_S)  # a dry run
    assert result.returncode != 0
    assert "duplicate key 'outdir' (first at line 1, again at line 3" in result.stdout + result.stderr
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


@pytest.mark.parametrize("change, message", [
    ({"semiactive": {"history_profile": 99}},
     r"^semiactive\.history_profile: must be one of 1\.\.5 \(road_profiles\.n_profiles"),
    ({"semiactive": {"transient": 10.0}}, r"^semiactive\.transient: must be below road_profiles\.duration"),
    ({"semiactive": {"history_window": [2.0, 7.0]}},
     r"^semiactive\.history_window\[1\]: must be at most road_profiles\.duration"),
    ({"adjustable": {"standard": {"ks": 21000.0, "condition": "z"}}},
     r"^adjustable\.standard\.condition: must be one of adjustable\.conditions \(a, b, c\)"),
    ({"passive": {"absorber_comparison": {"mass_ratio": 0.3, "absorber_ratio": 0.2, "sws_cm": 2.5}}},
     r"^passive\.absorber_comparison\.mass_ratio: must be one of passive\.mass_ratios"),
    ({"semiactive": {"histories": {"6.7": ["table_6_2", "a", 9]}}},
     r"^semiactive\.histories\.6\.7: table_6_2 \(the history's table\) has no row \['a', 9\]"),
    ({"adjustable": {"systems": {"5a": ["a", 50]}}}, r"^adjustable\.systems\.5a: table_a_1 .* has no row"),
    ({"best": {"corrected_targets": [{"table": "table_5_1", "row": "a9", "dtl_n": 862.0}]}},
     r"^best\.corrected_targets\[0\]\.row: table_5_1 \(best\.corrected_targets\[0\]\.table\) has no row"),
    ({"band": {"f_min": 0.25, "f_max": 15.0, "df": 0.1}},
     r"^band\.df: must be a multiple of 1 / \(road_profiles\.duration - semiactive\.transient\) = 0\.25 Hz"),
    ({"active": {"sweep": {"q1": {"min": 1.0e+9, "max": 1.0e+8, "points": 3}}}},
     r"^active\.sweep\.q1\.max: must be greater than active\.sweep\.q1\.min"),
])
def test_cross_field_rules_name_both_keys(config, change, message):
    from qsusp.config import merge_configs

    with pytest.raises(ConfigError, match=message):
        validate_config(merge_configs(config, change), SCHEMA)


def test_envelope_row_must_be_a_thesis_row(config):
    bad = copy.deepcopy(config)
    bad["envelope"]["systems"][0]["row"] = ["c", 99]
    with pytest.raises(ConfigError, match=r"^envelope\.systems\.0\.row: table_4_1 \(envelope\.systems\.0\.table\) "
                                          r"has no row \['c', 99\]; its rows are \[a, 1\.\.\d+\]"):
        validate_config(bad, SCHEMA)


@pytest.mark.parametrize("change, message", [
    ({"road": {"speed": 149.0}, "envelope": {"thesis_road": False}}, r"^road: .*table_4_1 target SWS 1\.5 cm at gamma 0\.4 .* is not reached for fn in "
                                 r"0\.05\.\.10 Hz"),
    ({"vehicle": {"tyre_stiffness": 1.0e+9}}, r"^vehicle\.tyre_stiffness: .* greater than the maximum"),
    ({"vehicle": {"body_mass": 1.0e-9}}, r"^vehicle\.body_mass: .* less than the minimum"),
    ({"band": {"f_min": 0.25, "f_max": 15.0, "df": 100.0}}, r"^band\.df: gives 1 analysis line"),
    ({"vehicle": {"wheel_mass": 200.0}}, r"^vehicle\.wheel_mass: vehicle\.wheel_mass / vehicle\.body_mass = 0\.8"),
    ({"passive": {"absorber_comparison": {"mass_ratio": 0.125, "absorber_ratio": 0.2, "sws_cm": 7.0}}},
     r"^passive\.absorber_comparison\.sws_cm: must be a working space of Table 4\.2's groups"),
])
def test_configs_no_chapter_can_run_are_refused(config, change, message):
    from qsusp.config import merge_configs

    with pytest.raises(ConfigError, match=message):
        validate_config(merge_configs(config, change), SCHEMA)


def test_the_bracket_checked_is_the_passive_search_s(config):
    """The precondition reads the same bracket as the root search (passive.fn_bracket_hz): a bracket that holds no
    thesis row's fn is refused before any job, naming it."""
    from qsusp.config import merge_configs

    with pytest.raises(ConfigError, match=r"passive\.fn_bracket_hz"):
        validate_config(merge_configs(config, {"passive": {"fn_bracket_hz": [2.0, 3.0]}}), SCHEMA)


@pytest.mark.parametrize("outdir, message", [
    ("/", "is the file-system root"),
    (".", "is the repository itself"),
    ("qsusp", "is inside the qsusp package's source"),
    ("qsusp/results", "is inside the qsusp package's source"),
    ("report", "is inside the report's sources"),
    ("workflow/results", "is inside the workflow's rules"),
])
def test_dangerous_outdirs_are_refused(monkeypatch, outdir, message):
    from qsusp.config import check_outdir

    monkeypatch.chdir(ROOT)
    with pytest.raises(ConfigError, match=f"^outdir: {re.escape(repr(outdir))} {message}"):
        check_outdir(outdir, ROOT)


def test_outdir_holding_other_files_is_refused_and_a_study_s_is_not(tmp_path):
    from qsusp.config import check_outdir, outdir_entries

    study = tmp_path / "study"
    for name in ("tables", "figures", "report", "logs", "benchmarks", "road"):
        (study / name).mkdir(parents=True)
    (study / ".qsusp-study.json").write_text("{}")
    (study / ".report.pdf.123.tmp.pdf").write_text("")  # a killed writer's temporary file
    check_outdir(str(study), ROOT)
    check_outdir(str(tmp_path / "new" / "folder"), ROOT)
    (study / "thesis.docx").write_text("mine")
    with pytest.raises(ConfigError, match=r"holds files a qsusp study does not write \(thesis\.docx\)"):
        check_outdir(str(study), ROOT)
    # every folder a rule writes to is known (read from the rule files, so a new chapter's is too)
    rules = "\n".join(p.read_text() for p in (ROOT / "workflow" / "rules").glob("*.smk"))
    for folder in set(re.findall(r'out\(f?"([a-z_]+)/', rules)):
        assert folder in outdir_entries(ROOT / "workflow" / "rules")


def test_memory_guard_names_the_job_and_size_whatever_the_limits(config):
    from qsusp.config import job_memory

    big = copy.deepcopy(config)
    big["limits"] = {"max_lines": 10 ** 18, "max_profile_samples": 10 ** 18, "max_batch_elements": 10 ** 18,
                     "max_memory_bytes": 24 * 2 ** 30}
    big["band"]["df"] = 1.0e-5
    with pytest.raises(ConfigError, match=r"^limits\.max_memory_bytes: the job road_profiles would need about 76 GiB "
                                          r"\(1,475,001 lines x 3,072 samples\), above 24 GiB"):
        validate_config(big, SCHEMA)
    # every batched array is counted: raising the envelope's candidates alone is refused naming its job
    big = copy.deepcopy(config)
    big["limits"]["max_batch_elements"] = 10 ** 18
    big["limits"]["max_memory_bytes"] = 2 ** 30
    big["envelope"]["candidates"]["gamma"]["points"] = 20000
    with pytest.raises(ConfigError, match=r"the job envelope_study would need about .* \(920,000 candidates"):
        validate_config(big, SCHEMA)
    jobs = dict((job, size) for job, size, _ in job_memory(validate_config(config, SCHEMA)))
    assert set(jobs) >= {"road_profiles", "passive_map", "active_sweep", "envelope_study", "semiactive_sweep",
                         "best_linear", "adjustable_maps"}
    assert max(jobs.values()) < 2 ** 30  # the thesis's study fits in a GiB per job


def test_work_size_counts_candidates_absorbers_and_lanes(config):
    from qsusp.config import work_size

    sizes = {what: size for what, size, _ in work_size(validate_config(config, SCHEMA))}
    candidates = config["envelope"]["candidates"]
    assert sizes["envelope candidate elements (gamma points x fn points x lines)"] == \
        candidates["gamma"]["points"] * candidates["fn_hz"]["points"] * config["envelope"]["linear_points"]
    assert sizes["passive absorber search elements (mass ratios x absorber ratios x lines)"] == 2 * 13 * 60
    assert sizes["semi-active sweep lane samples (laws x profiles x samples)"] == 3 * 30 * 5 * 3072


def test_the_envelope_speeds_hold_the_roads_own_speed(config):
    """The envelope's band-convergence table compares the configured road at its own speed: a speed outside
    envelope.speeds is refused before any job, naming both keys (unless the configured road is left out)."""
    from qsusp.config import merge_configs

    with pytest.raises(ConfigError, match=r"^road\.speed: must be one of envelope\.speeds"):
        validate_config(merge_configs(config, {"road": {"speed": 17.0}}), SCHEMA)
    validate_config(merge_configs(config, {"road": {"speed": 17.0}, "envelope": {"thesis_road": False}}), SCHEMA)
