"""Validation of the workflow configuration before any job runs."""

from pathlib import Path

import jsonschema
import yaml

from .errors import ConfigError

__all__ = ["load_schema", "validate_config"]


def load_schema(path):
    """Read a YAML JSON-schema file."""
    return yaml.load(Path(path).read_text(), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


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
