import copy
import os
from pathlib import Path

import pytest
import yaml

from qsusp.config import DEFAULT_LIMITS, load_schema, load_yaml, validate_config, work_size
from qsusp.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = load_schema()  # the package's schema
CONFIG = yaml.safe_load((ROOT / "config.yaml").read_text())


def test_shipped_config_is_valid():
    validate_config(CONFIG, SCHEMA)


@pytest.mark.parametrize("section, key, value", [
    ("vehicle", "body_mass", 0.0),
    ("vehicle", "wheel_mass", -5.0),
    ("vehicle", "tyre_stiffness", "stiff"),
    ("road", "speed", 0.0),
    ("road", "roughness", -1e-6),
])
def test_bad_values_name_their_key(section, key, value):
    config = copy.deepcopy(CONFIG)
    config[section][key] = value
    with pytest.raises(ConfigError, match=f"{section}.{key}"):
        validate_config(config, SCHEMA)


def test_band_must_increase():
    config = copy.deepcopy(CONFIG)
    config["band"]["f_max"] = config["band"]["f_min"]
    with pytest.raises(ConfigError, match="band.f_max"):
        validate_config(config, SCHEMA)


def test_unknown_key_is_refused():
    config = copy.deepcopy(CONFIG)
    config["vehicle"]["body_mas"] = 250.0
    with pytest.raises(ConfigError, match="vehicle"):
        validate_config(config, SCHEMA)


@pytest.mark.parametrize("section, key, value", [
    ("vehicle", "body_mass", float("nan")),
    ("road", "speed", float("inf")),
    ("road", "roughness", float("nan")),
    ("band", "f_max", float("inf")),
    ("road_profiles", "duration", float("-inf")),
])
def test_non_finite_numbers_are_refused_by_key(section, key, value):
    config = copy.deepcopy(CONFIG)
    config[section][key] = value
    with pytest.raises(ConfigError, match=rf"^{section}\.{key}: must be a finite number"):
        validate_config(config, SCHEMA)


def test_non_finite_number_inside_a_list_names_its_index():
    config = copy.deepcopy(CONFIG)
    config["passive"]["map_gammas"][1] = float("nan")
    with pytest.raises(ConfigError, match=r"passive\.map_gammas\[1\]: must be a finite number"):
        validate_config(config, SCHEMA)


def test_unknown_top_level_key_names_the_nearest_known_one():
    config = copy.deepcopy(CONFIG)
    config["vehicel"] = {"body_mass": 300.0}
    with pytest.raises(ConfigError, match=r"^vehicel: unknown key; did you mean 'vehicle'\?"):
        validate_config(config, SCHEMA)


def test_every_object_of_the_schema_forbids_unknown_keys():
    def objects(node, where):
        if isinstance(node, dict):
            if node.get("type") == "object":
                yield where, node
            for key, value in node.items():
                yield from objects(value, f"{where}/{key}")
        elif isinstance(node, list):
            for i, value in enumerate(node):
                yield from objects(value, f"{where}/{i}")

    found = list(objects(SCHEMA, "#"))
    assert len(found) > 30
    for where, node in found:
        # maps keyed by the user (histories, conditions, systems) constrain their values instead
        assert node.get("additionalProperties") is False or isinstance(node.get("additionalProperties"), dict), where


def test_physical_ranges():
    for section, key, value in (("road", "speed", 1000.0), ("vehicle", "body_mass", 1.0e7), ("band", "f_max", 300.0)):
        config = copy.deepcopy(CONFIG)
        config[section][key] = value
        with pytest.raises(ConfigError, match=f"{section}.{key}"):
            validate_config(config, SCHEMA)


def test_work_size_guard_says_how_large_the_work_would_be():
    config = copy.deepcopy(CONFIG)
    config["band"]["df"] = 1.0e-7
    with pytest.raises(ConfigError, match=r"limits\.max_lines: the analysis lines of band would be 147,500,001, "
                                          r"above the limit of 20,000"):
        validate_config(config, SCHEMA)
    config = copy.deepcopy(CONFIG)
    config["road_profiles"]["duration"] = 1.0e5 + 2.0  # 5 x 51.2 M samples (a 1e5 s record after the transient)
    with pytest.raises(ConfigError, match=r"limits\.max_profile_samples: .* would be 256,005,120"):
        validate_config(config, SCHEMA)
    config["limits"]["max_profile_samples"] = 10 ** 9  # a raised limit lets it through to the next guard
    with pytest.raises(ConfigError, match=r"limits\.max_batch_elements: the profile synthesis elements"):
        validate_config(config, SCHEMA)


def test_shipped_limits_are_the_command_line_defaults():
    assert CONFIG["limits"] == DEFAULT_LIMITS
    sizes = {what: size for what, size, _ in work_size(CONFIG)}
    assert sizes["analysis lines of band"] == 60 and sizes["road-profile samples (n_profiles x duration x "
                                                              "sample_rate)"] == 5 * 3072


def test_yaml_1_2_numbers(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("band: {df: 1.0e-1, f_max: 3e+1, f_min: .25}\nroad: {roughness: 3e-6}\nn: 42\n")
    assert load_yaml(path) == {"band": {"df": 0.1, "f_max": 30.0, "f_min": 0.25}, "road": {"roughness": 3e-6},
                               "n": 42}


def test_numbers_left_as_text_by_yaml_1_1_are_read_with_a_note():
    config = copy.deepcopy(CONFIG)
    config["band"]["df"] = yaml.safe_load("df: 5e-1")["df"]  # PyYAML (and so Snakemake): the text '5e-1'
    assert config["band"]["df"] == "5e-1"
    notes = []
    assert validate_config(config, SCHEMA, notes=notes)["band"]["df"] == 0.5
    assert notes and "band.df" in notes[0] and "1.0e+6" in notes[0]
    config["band"]["df"] = "fast"
    with pytest.raises(ConfigError, match="band.df: 'fast' is not of type 'number'"):
        validate_config(config, SCHEMA)


def test_yaml_syntax_error_names_file_and_line(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("vehicle: {body_mass: 250\n  wheel: [1,\n")
    with pytest.raises(ConfigError, match=r"broken\.yaml:2:8: YAML syntax error"):
        load_yaml(path)
    with pytest.raises(ConfigError, match=r"missing\.yaml: cannot read"):
        load_yaml(tmp_path / "missing.yaml")


def test_outdir_that_is_a_file_or_unwritable(tmp_path, monkeypatch):
    config = copy.deepcopy(CONFIG)
    (tmp_path / "afile").write_text("x")
    config["outdir"] = str(tmp_path / "afile")
    with pytest.raises(ConfigError, match="outdir: .* exists and is not a folder"):
        validate_config(config, SCHEMA)
    config["outdir"] = str(tmp_path / "afile" / "results")
    with pytest.raises(ConfigError, match="outdir: .* is a file"):
        validate_config(config, SCHEMA)
    config["outdir"] = str(tmp_path / "new" / "results")
    validate_config(config, SCHEMA)  # a folder still to be made under a writable one is fine
    # permissions are not enforced for root, so the refusal is checked on what os.access reports
    monkeypatch.setattr(os, "access", lambda path, mode: Path(path) != tmp_path)
    with pytest.raises(ConfigError, match=f"outdir: .* is not writable \\('{tmp_path}' does not allow writing"):
        validate_config(config, SCHEMA)


def test_outdir_on_a_read_only_file_system(tmp_path, monkeypatch):
    import errno
    import tempfile

    config = copy.deepcopy(CONFIG)
    config["outdir"] = str(tmp_path / "results")

    def read_only(*args, **kwargs):
        raise OSError(errno.EROFS, os.strerror(errno.EROFS))

    monkeypatch.setattr(tempfile, "mkstemp", read_only)
    with pytest.raises(ConfigError, match="outdir: .* is not writable .*Read-only file system"):
        validate_config(config, SCHEMA)


@pytest.mark.parametrize("change, key", [
    ({"type": "active_full", "table": "table_4_1"}, "envelope.systems.0.table"),
    ({"type": "semiactive", "table": None}, "envelope.systems.0"),
])
def test_envelope_systems_name_a_table_of_their_type(change, key):
    config = copy.deepcopy(CONFIG)
    system = config["envelope"]["systems"][0]
    for k, v in change.items():
        if v is None:
            system.pop(k)
        else:
            system[k] = v
    with pytest.raises(ConfigError, match=key):
        validate_config(config, SCHEMA)


def test_envelope_system_names_are_unique():
    config = copy.deepcopy(CONFIG)
    config["envelope"]["systems"][1]["name"] = config["envelope"]["systems"][0]["name"]
    with pytest.raises(ConfigError, match="used twice"):
        validate_config(config, SCHEMA)
