import copy
from pathlib import Path

import pytest
import yaml

from qsusp.config import load_schema, validate_config
from qsusp.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = load_schema(ROOT / "workflow" / "schemas" / "config.schema.yaml")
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
