"""Validation of the workflow configuration before any job runs."""

from pathlib import Path

import jsonschema
import yaml

from .errors import ConfigError

__all__ = ["load_schema", "validate_config"]


def load_schema(path):
    """Read a YAML JSON-schema file."""
    return yaml.safe_load(Path(path).read_text())


def _key(path):
    return ".".join(str(p) for p in path) or "<config>"


def _require_increasing(config, section, low, high):
    block = config.get(section, {})
    if isinstance(block, dict) and low in block and high in block and not block[high] > block[low]:
        raise ConfigError(f"{section}.{high}", f"must be greater than {section}.{low} "
                                               f"(got {block[high]!r} <= {block[low]!r})")


def validate_config(config, schema):
    """Check a configuration against the schema and the cross-field rules.

    Parameters
    ----------
    config : dict
        The parsed configuration.
    schema : dict
        JSON schema (see ``workflow/schemas/config.schema.yaml``).

    Raises
    ------
    ConfigError
        Naming the offending key (for example ``vehicle.body_mass``) and the reason.
    """
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: (len(e.absolute_path), list(e.absolute_path)))
    if errors:
        error = errors[0]
        raise ConfigError(_key(error.absolute_path), error.message)
    _require_increasing(config, "band", "f_min", "f_max")
    passive = config.get("passive", {})
    if isinstance(passive, dict) and "map_fn_hz" in passive:
        _require_increasing(passive, "map_fn_hz", "min", "max")
    _check_envelope_systems(config.get("envelope", {}))


# envelope system type -> the thesis tables a published row of it may come from
_ENVELOPE_TABLES = {"passive": ("table_4_1", "table_4_2"), "active_full": ("table_5_1",),
                    "active_limited": ("table_5_2",), "semiactive": ("table_6_1", "table_6_2", "table_6_3"),
                    "slowactive": ("table_7_1",)}


def _check_envelope_systems(section):
    """Each envelope system that is a published row names a table of its type and the row; names are unique."""
    systems = section.get("systems", []) if isinstance(section, dict) else []
    names = [s.get("name") for s in systems]
    for k, system in enumerate(systems):
        key = f"envelope.systems.{k}"
        if names.count(system.get("name")) > 1:
            raise ConfigError(f"{key}.name", f"system name {system.get('name')!r} is used twice")
        tables = _ENVELOPE_TABLES.get(system.get("type"))
        if tables is None:
            continue
        if "table" not in system or "row" not in system:
            raise ConfigError(key, f"a {system['type']} system needs 'table' and 'row' (a published design)")
        if system["table"] not in tables:
            raise ConfigError(f"{key}.table", f"a {system['type']} system's table is one of {', '.join(tables)}, "
                                              f"got {system['table']!r}")
