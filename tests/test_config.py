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
