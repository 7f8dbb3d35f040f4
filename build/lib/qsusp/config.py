"""Validation of a configuration before any work starts: one path for the workflow and the ``qsusp`` command.

:func:`validate_config` is called by the Snakefile at parse time (so a bad config stops
Snakemake before any job, and no output is touched) and by ``qsusp --config`` and
``qsusp check``. It checks, in this order:

1. every number is finite (NaN and infinity are refused by key name; JSON Schema's
   ranges let them through);
2. numbers written as YAML 1.1 reads text (``1.0e6``, ``3e-6``: PyYAML, and so
   Snakemake, need a dot and a signed exponent, ``1.0e+6``) are read as numbers where
   the schema wants a number;
3. the schema (``qsusp/config.schema.yaml``, package data): types, physical ranges, no
   unknown key at any level (a misspelt key is named with the nearest known one);
4. cross-field rules (``f_min < f_max``, the band below the profiles' Nyquist frequency);
5. the size of the work (:func:`work_size`) against the ``limits`` section;
6. for the workflow, that ``outdir`` is a writable folder.
"""

import copy
from importlib import resources
import difflib
import math
import os
import re
import tempfile
from pathlib import Path

import jsonschema
import yaml

from .errors import ConfigError
from .linear import line_count

__all__ = ["SCHEMA_PATH", "DEFAULT_LIMITS", "ConfigLoader", "load_schema", "load_yaml", "merge_configs",
           "work_size", "check_work_size", "check_outdir", "validate_config"]

#: The schema of the workflow config (also used by the ``qsusp`` command).
#: the config schema, package data (read through importlib.resources: it ships in the wheel)
SCHEMA_PATH = resources.files(__package__) / "config.schema.yaml"

#: Work-size limits used when a config has no ``limits`` section (the command line); config.yaml states the same.
DEFAULT_LIMITS = {"max_lines": 20000, "max_profile_samples": 2000000, "max_batch_elements": 2000000}

# YAML 1.2 floats: 1.0e6, 3e-6, 1e+3 and .5 are numbers (YAML 1.1 wants a dot and a signed exponent)
# (tried after PyYAML's own int and float patterns, so 42 stays an int and 1.5 a float)
_FLOAT = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$")
_NUMERIC_TEXT = re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?$")


class ConfigLoader(yaml.SafeLoader):
    """PyYAML's safe loader that also reads ``1.0e6`` and ``3e-6`` as numbers (YAML 1.2)."""


ConfigLoader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT, list("-+0123456789."))


def load_schema(path=SCHEMA_PATH):
    """Read a YAML JSON-schema file."""
    text = (Path(path) if isinstance(path, (str, Path)) else path).read_text()  # a path or a package resource
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def load_yaml(path):
    """Read a config file with :class:`ConfigLoader`.

    Raises
    ------
    ConfigError
        Naming the file (and line and column of a YAML syntax error) when the file is
        missing, not YAML, or not a mapping.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as error:
        raise ConfigError(str(path), f"cannot read the config file ({error.strerror or error})") from None
    try:
        data = yaml.load(text, Loader=ConfigLoader)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark is not None else str(path)
        problem = getattr(error, "problem", None) or str(error)
        raise ConfigError(where, f"YAML syntax error: {problem}") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(str(path), f"a config file must be a mapping of keys, got {type(data).__name__}")
    return data


def merge_configs(base, *overrides):
    """Deep merge of config dicts, later ones winning (as Snakemake merges ``--configfile`` over the Snakefile's)."""
    merged = copy.deepcopy(base)
    for override in overrides:
        for key, value in override.items():
            if isinstance(value, dict) and isinstance(merged.get(key), dict):
                merged[key] = merge_configs(merged[key], value)
            else:
                merged[key] = copy.deepcopy(value)
    return merged


def _key(path):
    """``passive.map_gammas[1]`` for the path ["passive", "map_gammas", 1]."""
    text = ""
    for p in path:
        text += f"[{p}]" if isinstance(p, int) else (f".{p}" if text else str(p))
    return text or "<config>"


def _check_finite(value, path):
    if isinstance(value, dict):
        for k, v in value.items():
            _check_finite(v, path + [k])
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            _check_finite(v, path + [i])
    elif isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(_key(path), f"must be a finite number, got {value!r}")


def _get(config, path):
    for p in path:
        config = config[p]
    return config


def _set(config, path, value):
    _get(config, path[:-1])[path[-1]] = value


def _coerce_numeric_text(config, validator, notes):
    """Read numbers that YAML 1.1 left as text where the schema wants a number; return the notes made."""
    for _ in range(10000):  # one coercion per pass; a config has far fewer values
        for error in validator.iter_errors(config):
            wanted = error.validator_value if error.validator == "type" else None
            wanted = [wanted] if isinstance(wanted, str) else (wanted or [])
            if ("number" in wanted or "integer" in wanted) and isinstance(error.instance, str) \
                    and _NUMERIC_TEXT.match(error.instance.strip()):
                number = float(error.instance)
                if "integer" in wanted and "number" not in wanted:
                    if not number.is_integer():
                        continue
                    number = int(number)
                _set(config, list(error.absolute_path), number)
                notes.append(f"{_key(error.absolute_path)}: read {error.instance!r} as the number {number!r} "
                             f"(YAML 1.1 reads it as text; write it with a dot and a signed exponent, "
                             f"for example 1.0e+6)")
                break
        else:
            return notes
    return notes


def _message(error):
    """One line naming the key and the reason, with the nearest known key for a misspelt one."""
    path = list(error.absolute_path)
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        known = sorted(error.schema.get("properties", {}))
        unknown = sorted(k for k in error.instance if k not in known)
        if known and unknown:
            name = unknown[0]
            close = difflib.get_close_matches(str(name), known, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            return _key(path + [name]), f"unknown key{hint} (known keys here: {', '.join(known)})"
    if error.validator == "type" and isinstance(error.instance, str) and _NUMERIC_TEXT.match(error.instance):
        return _key(path), f"{error.message} (write the number with a dot and a signed exponent, for example 1.0e+6)"
    return _key(path), error.message


def _require_increasing(config, section, low, high):
    block = config.get(section, {})
    if isinstance(block, dict) and low in block and high in block and not block[high] > block[low]:
        raise ConfigError(f"{section}.{high}", f"must be greater than {section}.{low} "
                                               f"(got {block[high]!r} <= {block[low]!r})")


def _samples(profiles):
    return int(round(profiles["duration"] * profiles["sample_rate"]))


def work_size(config):
    """Sizes of the work a config asks for, computed before any job.

    Parameters
    ----------
    config : dict
        A validated (finite, schema-conforming) config; sections may be missing.

    Returns
    -------
    list of (str, int, str)
        (what, size, limit key of ``limits``): analysis lines of every band, road-profile
        samples, and the largest batches (designs x lines of one evaluation, lines x samples
        of the profile synthesis, simulated lanes x samples).
    """
    sizes = []
    band = config.get("band")
    lines = line_count(**band) if band else None
    if band:
        sizes.append(("analysis lines of band", lines, "max_lines"))
    adjustable = config.get("adjustable") or {}
    if "band" in adjustable:
        sizes.append(("analysis lines of adjustable.band", line_count(**adjustable["band"]), "max_lines"))
    for i, candidate in enumerate((adjustable.get("identification") or {}).get("candidate_bands", [])):
        sizes.append((f"analysis lines of adjustable.identification.candidate_bands[{i}]", line_count(*candidate),
                      "max_lines"))
    profiles = config.get("road_profiles")
    if profiles:
        samples = _samples(profiles)
        sizes.append(("road-profile samples (n_profiles x duration x sample_rate)",
                      int(profiles["n_profiles"]) * samples, "max_profile_samples"))
        if lines:
            sizes.append(("profile synthesis elements (lines x samples)", lines * samples, "max_batch_elements"))
    passive = config.get("passive")
    if passive and lines:
        sizes.append(("passive map elements (fn points x gammas x lines)",
                      passive["map_fn_hz"]["points"] * len(passive["map_gammas"]) * lines, "max_batch_elements"))
    active = config.get("active")
    if active and lines:
        sweep = active["sweep"]
        sizes.append(("active sweep elements (q1 points x q2 points x lines)",
                      sweep["q1"]["points"] * sweep["q2"]["points"] * lines, "max_batch_elements"))
    if "map_ks" in adjustable and "band" in adjustable:
        sizes.append(("adjustable map elements (ks points x gammas x lines)",
                      adjustable["map_ks"]["points"] * len(adjustable["map_gammas"])
                      * line_count(**adjustable["band"]), "max_batch_elements"))
    return sizes


def check_work_size(config, limits=None):
    """Refuse a config whose work (:func:`work_size`) exceeds its ``limits`` (or :data:`DEFAULT_LIMITS`).

    Raises
    ------
    ConfigError
        Naming the limit key, how large the work would be and what drives it.
    """
    limits = {**DEFAULT_LIMITS, **(limits if limits is not None else config.get("limits") or {})}
    for what, size, key in work_size(config):
        if size > limits[key]:
            raise ConfigError(f"limits.{key}", f"the {what} would be {size:,}, above the limit of "
                                               f"{limits[key]:,}; make the work smaller or raise limits.{key}")


def check_outdir(outdir):
    """Refuse an output folder that is a file or cannot be written (the nearest existing parent is checked)."""
    path = Path(outdir)
    if path.exists() and not path.is_dir():
        raise ConfigError("outdir", f"{outdir!r} exists and is not a folder")
    existing = path
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise ConfigError("outdir", f"{outdir!r} cannot be created: {str(existing)!r} is a file")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise ConfigError("outdir", f"{outdir!r} is not writable ({str(existing)!r} does not allow writing)")
    try:  # permissions are not the whole story (root, read-only or special file systems): try, leaving nothing
        descriptor, probe = tempfile.mkstemp(prefix=".qsusp-write-test-", dir=existing)
        os.close(descriptor)
        os.unlink(probe)
    except OSError as error:
        raise ConfigError("outdir", f"{outdir!r} is not writable ({str(existing)!r}: {error.strerror or error})") \
            from None


def validate_config(config, schema=None, *, partial=False, notes=None):
    """Check a configuration against the schema, the cross-field rules and the work-size limits.

    Parameters
    ----------
    config : dict
        The parsed configuration (not changed).
    schema : dict, optional
        JSON schema (default: the package's ``config.schema.yaml``).
    partial : bool, optional
        True for the ``qsusp`` command: top-level sections may be missing and ``outdir``
        is not checked. False (the workflow): every required section must be there and
        ``outdir`` must be a writable folder.
    notes : list, optional
        Receives one line per number that was read from text (see the module docstring).

    Returns
    -------
    dict
        The config, with numbers that YAML 1.1 left as text read as numbers.

    Raises
    ------
    ConfigError
        Naming the offending key (for example ``vehicle.body_mass``) and the reason.
    """
    schema = load_schema() if schema is None else schema
    if partial:
        schema = {k: v for k, v in schema.items() if k != "required"}
    config = copy.deepcopy(dict(config))
    _check_finite(config, [])
    validator = jsonschema.Draft202012Validator(schema)
    _coerce_numeric_text(config, validator, notes if notes is not None else [])
    errors = sorted(validator.iter_errors(config), key=lambda e: (len(e.absolute_path), list(e.absolute_path)))
    if errors:
        raise ConfigError(*_message(errors[0]))
    _require_increasing(config, "band", "f_min", "f_max")
    passive = config.get("passive", {})
    if isinstance(passive, dict) and "map_fn_hz" in passive:
        _require_increasing(passive, "map_fn_hz", "min", "max")
    adjustable = config.get("adjustable", {})
    if isinstance(adjustable, dict):
        _require_increasing(adjustable, "band", "f_min", "f_max")
    band, profiles = config.get("band"), config.get("road_profiles")
    if band and profiles and not band["f_max"] < profiles["sample_rate"] / 2:
        raise ConfigError("band.f_max", f"must be below half the profiles' sample rate "
                                        f"(road_profiles.sample_rate / 2 = {profiles['sample_rate'] / 2:g} Hz), "
                                        f"got {band['f_max']!r}")
    _check_envelope_systems(config.get("envelope", {}))
    check_work_size(config)
    if not partial:
        check_outdir(config["outdir"])
    return config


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
