"""Reading and validation of a configuration before any work starts: one path for the workflow and ``qsusp``.

:func:`load_yaml` reads every config file (the Snakefile re-reads Snakemake's ``configfile:`` and
``--configfile`` files through it, :func:`workflow_config`; ``qsusp check`` and ``qsusp --config``
call it too). It reads a file once, as UTF-8, and refuses: an empty file, a YAML syntax error
(with file, line and column), a duplicate key (naming the key and both lines; PyYAML and so
Snakemake keep the last one silently), and aliases that expand to more than
:data:`MAX_YAML_VALUES` values (an "alias bomb", refused from the composed node graph in time
proportional to the file, before anything walks the data). YAML 1.2 floats (``1.0e6``,
``3e-6``) are read as numbers.

:func:`validate_config` is called by the Snakefile at parse time (so a bad config stops
Snakemake before any job, and no output is touched) and by ``qsusp --config`` and
``qsusp check``. It checks, in this order:

1. no unknown key at any level, walking only the keys the schema knows (a misspelt key is
   named with the nearest known one), and at most :data:`MAX_YAML_VALUES` values in all, both
   before anything else walks the data;
2. numbers are coerced where the schema says so: text that YAML 1.1 leaves as text (``1e400``,
   ``3e-6`` from ``--config``) is read as a number, an integer written as a float is accepted
   only where the schema wants an integer and the value is integral (``60.0`` becomes ``60``,
   ``60.5`` is refused), and every integer where the schema wants a number becomes a float (so
   ``20`` and ``20.0`` are the same rule parameter);
3. every number is finite, after the coercion (NaN, infinity and overflowing text such as
   ``1e400`` are refused by key name);
4. the schema (``qsusp/config.schema.yaml``, package data): types and runnable ranges;
5. cross-field rules, each naming both keys (:data:`CROSS_FIELD_RULES`): ordered pairs, indices
   within their lists, times within durations, names among the declared ones, rows among the
   thesis's rows;
6. the preconditions of the chapters' searches (:func:`check_runnable`);
7. the size of the work (:func:`work_size`) against the ``limits`` section, and the peak memory
   of each job (:func:`job_memory`) against the machine's available memory or ``limits.max_memory_bytes``;
8. for the workflow, that ``outdir`` is a folder the study may write (:func:`check_outdir`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import copy
from importlib import resources
import difflib
import math
import os
import re
import tempfile
from pathlib import Path

import yaml

from .errors import ConfigError

if TYPE_CHECKING:
    from collections.abc import Mapping, Sequence
    from importlib.resources.abc import Traversable

__all__ = ["SCHEMA_PATH", "DEFAULT_LIMITS", "MAX_YAML_VALUES", "ConfigLoader", "load_schema", "load_yaml",
           "merge_configs", "workflow_config", "work_size", "check_work_size", "job_memory", "check_memory",
           "available_memory", "check_outdir", "outdir_entries", "check_cross_fields", "check_runnable",
           "validate_config"]

#: The schema of the workflow config (also used by the ``qsusp`` command).
#: the config schema, package data (read through importlib.resources: it ships in the wheel)
SCHEMA_PATH = resources.files(__package__) / "config.schema.yaml"

#: Work-size limits used when a config has no ``limits`` section (the command line); config.yaml states the same.
DEFAULT_LIMITS = {"max_lines": 20000, "max_profile_samples": 2000000, "max_batch_elements": 2000000}

#: Most values (scalars, lists and mappings, aliases counted at every use) a config may hold; the thesis's
#: config has about 1,100. A larger file is refused before anything walks it (a YAML "alias bomb" of 500 bytes
#: expands to hundreds of millions).
MAX_YAML_VALUES = 100_000

# YAML 1.2 floats: 1.0e6, 3e-6, 1e+3 and .5 are numbers (YAML 1.1 wants a dot and a signed exponent)
# (tried after PyYAML's own int and float patterns, so 42 stays an int and 1.5 a float)
_FLOAT = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$")
_NUMERIC_TEXT = re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?$")
_MERGE_TAG = "tag:yaml.org,2002:merge"


class _LoadError(Exception):
    """A problem found while reading a YAML file: the line (1-based, or None) and the message."""

    def __init__(self, line, message):
        self.line, self.message = line, message
        super().__init__(message)


class ConfigLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """PyYAML's safe loader (libyaml's parser where installed) that reads ``1.0e6`` and ``3e-6`` as numbers
    (YAML 1.2) and refuses a key given twice in one mapping.

    Parameters
    ----------
    stream : str, bytes or file
        The YAML text to read (as ``yaml.load(stream, Loader=ConfigLoader)`` passes it).
    """

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            first = {}
            for key_node, _ in node.value:
                if key_node.tag == _MERGE_TAG or not isinstance(key_node, yaml.ScalarNode):
                    continue  # "<<" merges may be overridden by explicit keys (that is what they are for)
                key = self.construct_object(key_node)
                line = key_node.start_mark.line + 1
                if key in first:
                    raise _LoadError(line, f"duplicate key {key!r} (first at line {first[key]}, again at line "
                                           f"{line}; YAML readers keep only the last one)")
                first[key] = line
        return super().construct_mapping(node, deep=deep)


ConfigLoader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT, list("-+0123456789."))


def _expanded_values(root, limit):
    """Values of a composed YAML node graph with every alias expanded, counted without expanding anything
    (each node once, memoised); stops as soon as the count passes ``limit``.

    Raises
    ------
    _LoadError
        On a recursive alias (a value that contains itself).
    """
    sizes, open_nodes = {}, set()
    stack = [(root, False)]
    while stack:  # iterative post-order walk: deep nesting cannot overflow Python's stack
        node, children_done = stack.pop()
        if id(node) in sizes:
            continue
        if isinstance(node, yaml.ScalarNode):
            sizes[id(node)] = 1
            continue
        children = ([c for pair in node.value for c in pair] if isinstance(node, yaml.MappingNode)
                    else list(node.value))
        if children_done:
            open_nodes.discard(id(node))
            sizes[id(node)] = 1 + sum(sizes[id(c)] for c in children)
            if sizes[id(node)] > limit:
                return sizes[id(node)]
            continue
        if id(node) in open_nodes:
            raise _LoadError(node.start_mark.line + 1, "a recursive alias (a value that contains itself)")
        open_nodes.add(id(node))
        stack.append((node, True))
        for child in children:
            if id(child) in open_nodes:
                raise _LoadError(child.start_mark.line + 1, "a recursive alias (a value that contains itself)")
            if id(child) not in sizes:
                stack.append((child, False))
    return sizes.get(id(root), 0)


def load_schema(path: str | Path | Traversable = SCHEMA_PATH) -> dict:
    """Read a YAML JSON-schema file.

    Parameters
    ----------
    path : str, Path or importlib.resources.abc.Traversable
        The schema file (by default the package's ``config.schema.yaml``).

    Returns
    -------
    dict
        The JSON schema.
    """
    text = (Path(path) if isinstance(path, (str, Path)) else path).read_text()  # a path or a package resource
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def load_yaml(path: str | os.PathLike) -> dict:
    """Read a config file: UTF-8, one YAML mapping, no duplicate key, aliases bounded.

    Parameters
    ----------
    path : str or path-like
        The config file.

    Returns
    -------
    dict
        Its mapping, as read (not validated).

    Raises
    ------
    ConfigError
        Naming the file (and the line, and column of a syntax error) when the file is missing,
        not UTF-8, empty, not YAML, not a mapping, gives a key twice in one mapping (both lines
        named) or expands to more than :data:`MAX_YAML_VALUES` values.
    """
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as error:
        raise ConfigError(str(path), f"cannot read the config file ({error.strerror or error})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as error:
        line = raw[:error.start].count(b"\n") + 1
        raise ConfigError(f"{path}:{line}", f"not UTF-8 text (byte 0x{raw[error.start]:02x} at offset "
                                            f"{error.start}); save the config file as UTF-8") from None
    loader = ConfigLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise ConfigError(str(path), "the config file is empty (no keys); give at least one key, or leave "
                                         "the file out")
        size = _expanded_values(node, MAX_YAML_VALUES)
        if size > MAX_YAML_VALUES:
            raise ConfigError(str(path), f"the YAML expands to more than {MAX_YAML_VALUES:,} values through its "
                                         f"aliases (*name); a config needs far fewer (refused before reading it)")
        data = loader.construct_document(node)
    except _LoadError as error:
        where = f"{path}:{error.line}" if error.line else str(path)
        raise ConfigError(where, error.message) from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark is not None else str(path)
        problem = getattr(error, "problem", None) or str(error)
        raise ConfigError(where, f"YAML syntax error: {problem}") from None
    finally:
        loader.dispose()
    if data is None:
        raise ConfigError(str(path), "the config file is empty (no keys); give at least one key, or leave the "
                                     "file out")
    if not isinstance(data, dict):
        raise ConfigError(str(path), f"a config file must be a mapping of keys, got {type(data).__name__}")
    return data


def merge_configs(base: dict, *overrides: dict) -> dict:
    """Deep merge of config dicts, later ones winning (as Snakemake merges ``--configfile`` over the Snakefile's).

    Parameters
    ----------
    base : dict
        The config merged into (not changed).
    *overrides : dict
        Configs merged over it in order: a mapping is merged key by key, any other value replaces the base's.

    Returns
    -------
    dict
        A new config (values deep-copied, so editing it changes none of the arguments).
    """
    merged = copy.deepcopy(base)
    for override in overrides:
        for key, value in override.items():
            if isinstance(value, dict) and isinstance(merged.get(key), dict):
                merged[key] = merge_configs(merged[key], value)
            else:
                merged[key] = copy.deepcopy(value)
    return merged


def workflow_config(snakefile_configfiles: Sequence[str | Path], cli_configfiles: Sequence[str | Path] = (),
                    cli_config: Mapping | None = None, schema: dict | None = None, notes: list | None = None,
                    repository: str | Path | None = None, memo: str | Path | None = None) -> dict:
    """The workflow's config as the Snakefile validates it: every config file re-read by :func:`load_yaml`.

    Snakemake reads ``configfile:`` and ``--configfile`` with its own YAML reader, which keeps the last of
    two equal keys and reads ``1e400`` as text; the Snakefile passes the same file names here instead, so a
    duplicate key or an alias bomb in any of them is refused before any job.

    Parameters
    ----------
    snakefile_configfiles : sequence of path
        The Snakefile's ``configfile:`` files (merged first).
    cli_configfiles : sequence of path
        ``--configfile`` files, merged over them in order.
    cli_config : mapping, optional
        ``--config key=value`` settings (Snakemake has parsed their values), merged last.
    schema, notes, repository
        As for :func:`validate_config`.
    memo : path, optional
        A file keeping the configs validated before (for the workflow ``.snakemake/qsusp/config.json``): a config
        whose files, ``--config`` settings, schema and checking code (every file of the package) are byte for byte
        those of a config that passed is not read and checked again, but the checks of the machine and the file
        system (:func:`check_memory`, :func:`check_outdir`) run every time. A config that fails is never kept.

    Returns
    -------
    dict
        The validated config.
    """
    schema = load_schema() if schema is None else schema
    paths = list(snakefile_configfiles) + list(cli_configfiles)
    key = _validation_key(paths, cli_config, schema) if memo is not None else None
    kept = _read_validation_memo(memo, key) if key is not None else None
    if kept is not None:
        config, kept_notes = kept
        check_memory(config)
        check_outdir(config["outdir"], repository)
        if notes is not None:
            notes.extend(kept_notes)
        return config
    merged = merge_configs({}, *(load_yaml(path) for path in paths), dict(cli_config or {}))
    own_notes = []
    config = validate_config(merged, schema, notes=own_notes, repository=repository)
    if notes is not None:
        notes.extend(own_notes)
    if key is not None:
        _write_validation_memo(memo, key, config, own_notes)
    return config


#: configs kept by a validation memo (the most recent ones; a key matrix of variants does not grow it)
VALIDATION_MEMO_ENTRIES = 8


def _validation_key(paths, cli_config, schema):
    """SHA-256 of everything a config's validation reads but the machine and the file system: the config files
    (names and bytes), the ``--config`` settings, the schema, every file of the package (the checks, the evaluator
    that :func:`check_runnable` runs, the thesis tables), Python's version and the installed numpy and jsonschema; None
    when a config file cannot be read (the reading reports it)."""
    import hashlib
    import importlib.util
    import json
    import sys

    digest = hashlib.sha256()
    try:
        for path in paths:
            digest.update(str(Path(path).absolute()).encode() + b"\0" + Path(path).read_bytes() + b"\0")
    except OSError:
        return None
    digest.update(json.dumps([cli_config or {}, schema], sort_keys=True, default=repr).encode())
    package = Path(__file__).parent
    for source in sorted(package.rglob("*")):
        if source.is_file() and "__pycache__" not in source.parts:
            digest.update(str(source.relative_to(package)).encode() + b"\0" + source.read_bytes())
    for name in ("numpy", "jsonschema"):  # their installed sources (an upgrade rewrites them), not their metadata:
        spec = importlib.util.find_spec(name)  # importlib.metadata's first look-up costs a tenth of a second
        origin = Path(spec.origin) if spec is not None and spec.origin else None
        digest.update(f"{name}={origin}:{origin.stat().st_mtime_ns if origin else ''}".encode())
    digest.update(sys.version.encode())
    return digest.hexdigest()


def _read_validation_memo(memo, key):
    import json

    try:
        entry = json.loads(Path(memo).read_text())[key]
        return entry["config"], list(entry["notes"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def _write_validation_memo(memo, key, config, notes):
    """Keep a validated config, replacing the memo file whole (concurrent runs never read a torn one); a folder
    that cannot be written is left alone."""
    import json

    memo = Path(memo)
    try:
        entries = json.loads(memo.read_text())
        entries = entries if isinstance(entries, dict) else {}
    except (OSError, ValueError):
        entries = {}
    entries.pop(key, None)
    entries[key] = {"config": config, "notes": list(notes)}
    entries = dict(list(entries.items())[-VALIDATION_MEMO_ENTRIES:])
    temporary = memo.with_name(f"{memo.name}.{os.getpid()}.tmp")
    try:
        memo.parent.mkdir(parents=True, exist_ok=True)
        temporary.write_text(json.dumps(entries))
        os.replace(temporary, memo)
    except OSError:
        temporary.unlink(missing_ok=True)


def _key(path):
    """``passive.map_gammas[1]`` for the path ["passive", "map_gammas", 1]."""
    text = ""
    for p in path:
        text += f"[{p}]" if isinstance(p, int) else (f".{p}" if text else str(p))
    return text or "<config>"


class _Schema:
    """Navigation of the config schema: resolves ``$ref`` and gives the sub-schema of a key or list item."""

    def __init__(self, root):
        self.root = root

    def resolve(self, schema):
        while isinstance(schema, dict) and "$ref" in schema:
            target = self.root
            for part in schema["$ref"].lstrip("#/").split("/"):
                target = target[part]
            schema = target
        return schema if isinstance(schema, dict) else {}

    def child(self, schema, key):
        """The sub-schema of ``key`` (a mapping key or list index); None where the schema knows no such key."""
        schema = self.resolve(schema)
        if isinstance(key, int):
            prefix = schema.get("prefixItems", [])
            if key < len(prefix):
                return self.resolve(prefix[key])
            items = schema.get("items")
            return self.resolve(items) if isinstance(items, dict) else {}
        properties = schema.get("properties", {})
        if key in properties:
            return self.resolve(properties[key])
        extra = schema.get("additionalProperties", True)
        if extra is False:
            return None
        return self.resolve(extra) if isinstance(extra, dict) else {}


def _check_known_keys(config, schema):
    """Refuse an unknown key, walking only the keys the schema knows (nothing under an unknown key is read), and
    a config of more than :data:`MAX_YAML_VALUES` values (counted, not walked beyond the bound)."""
    nav = _Schema(schema)
    stack, count = [(config, schema, [])], 0
    while stack:
        value, sub, path = stack.pop()
        count += 1
        if count > MAX_YAML_VALUES:
            raise ConfigError(_key(path), f"the config holds more than {MAX_YAML_VALUES:,} values (YAML aliases "
                                          f"expanded); a config needs far fewer")
        if isinstance(value, dict):
            resolved = nav.resolve(sub)
            for key in value:
                child = nav.child(resolved, key)
                if child is None:
                    known = sorted(resolved.get("properties", {}))
                    close = difflib.get_close_matches(str(key), known, n=1)
                    hint = f"; did you mean {close[0]!r}?" if close else ""
                    raise ConfigError(_key(path + [key]), f"unknown key{hint} (known keys here: {', '.join(known)})")
                stack.append((value[key], child, path + [key]))
        elif isinstance(value, (list, tuple)):
            for i, item in enumerate(value):
                stack.append((item, nav.child(sub, i), path + [i]))


def _wanted_types(schema):
    wanted = schema.get("type")
    return {wanted} if isinstance(wanted, str) else set(wanted or ())


def _coerce_numbers(value, schema, nav, path, notes):
    """Numbers as the schema wants them (see the module docstring, step 2); returns the coerced value."""
    schema = nav.resolve(schema)
    if isinstance(value, dict):
        return {k: _coerce_numbers(v, nav.child(schema, k) or {}, nav, path + [k], notes) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_coerce_numbers(v, nav.child(schema, i), nav, path + [i], notes) for i, v in enumerate(value)]
    wanted = _wanted_types(schema)
    if not wanted & {"number", "integer"} or isinstance(value, bool):
        return value
    if isinstance(value, str) and _NUMERIC_TEXT.match(value.strip()):
        number = float(value)
        notes.append(f"{_key(path)}: read {value!r} as the number {number!r} (YAML 1.1 reads it as text; write it "
                     f"with a dot and a signed exponent, for example 1.0e+6)")
        value = number
    if "number" in wanted and isinstance(value, int):
        return float(value)
    if wanted == {"integer"} and isinstance(value, float) and math.isfinite(value) and value.is_integer():
        return int(value)  # 60.0 -> 60 (JSON Schema counts 60.0 as an integer; numpy does not)
    return value


def _check_finite(value, path):
    stack = [(value, path)]
    while stack:
        value, path = stack.pop()
        if isinstance(value, dict):
            stack.extend((v, path + [k]) for k, v in value.items())
        elif isinstance(value, (list, tuple)):
            stack.extend((v, path + [i]) for i, v in enumerate(value))
        elif isinstance(value, float) and not math.isfinite(value):
            raise ConfigError(_key(path), f"must be a finite number, got {value!r}")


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


def _lines(f_min, f_max, df):
    """:func:`qsusp.linear.line_count`, also for a band whose count overflows a float (df = 5e-324)."""
    ratio = (f_max - f_min) / df
    return int(round(min(ratio, 1e300))) + 1 if math.isfinite(ratio) else 10 ** 300


def _samples(profiles):
    return int(round(profiles["duration"] * profiles["sample_rate"]))


def work_size(config: dict) -> list[tuple[str, int, str]]:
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
    lines = _lines(**band) if band else None
    if band:
        sizes.append(("analysis lines of band", lines, "max_lines"))
    adjustable = config.get("adjustable") or {}
    if "band" in adjustable:
        sizes.append(("analysis lines of adjustable.band", _lines(**adjustable["band"]), "max_lines"))
    for i, candidate in enumerate((adjustable.get("identification") or {}).get("candidate_bands", [])):
        sizes.append((f"analysis lines of adjustable.identification.candidate_bands[{i}]", _lines(*candidate),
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
                      * _lines(**adjustable["band"]), "max_batch_elements"))
    if passive and lines:
        sizes.append(("passive absorber search elements (mass ratios x absorber ratios x lines)",
                      len(passive["mass_ratios"]) * len(passive["absorber_ratios"]) * lines, "max_batch_elements"))
    envelope = config.get("envelope")
    if envelope and lines:  # the envelope evaluates its linear candidates on its own log-spaced lines
        sizes.append(("envelope candidate elements (gamma points x fn points x lines)",
                      _envelope_candidates(envelope) * _envelope_lines(envelope, lines), "max_batch_elements"))
    semi = config.get("semiactive")
    if semi and profiles:
        sizes.append(("semi-active sweep lane samples (laws x profiles x samples)",
                      _semiactive_sweep_laws(semi) * int(profiles["n_profiles"]) * _samples(profiles)
                      * int(semi["substeps"]), "max_batch_elements"))
    return sizes


def _envelope_lines(envelope, band_lines):
    """Analysis lines of the envelope's linear candidates: ``envelope.linear_points`` where given, else the band's."""
    return int(envelope.get("linear_points", band_lines))


def _envelope_candidates(envelope):
    grids = envelope["candidates"]
    return int(grids["gamma"]["points"]) * int(grids["fn_hz"]["points"])


def _semiactive_sweep_laws(semi):
    return len(semi["sweep"]["q1"]) * int(semi["sweep"]["q2"]["points"])


def check_work_size(config: dict, limits: dict | None = None) -> None:
    """Refuse a config whose work (:func:`work_size`) exceeds its ``limits`` (or :data:`DEFAULT_LIMITS`).

    Parameters
    ----------
    config : dict
        The study's config.
    limits : dict, optional
        Limit key -> largest allowed size (counts of elements, lines or samples); keys it lacks take
        :data:`DEFAULT_LIMITS`'. When None, the config's own ``limits`` section.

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


#: Files qsusp writes at the top of an outdir besides the rules' folders: the study stamp (config hash) and the
#: temporary files of the atomic writers (``.<name>.<pid>.tmp<suffix>``).
OUTDIR_FILES = (".qsusp-study.json",)
_TEMPORARY = re.compile(r"^\..+\.\d+\.tmp(\.[^.]*)?$")
_RULE_FOLDER = re.compile(r"""(?:out\(f?["']|\{OUTDIR\}/)([A-Za-z0-9_.-]+)/""")

#: The package, and the checkout it sits in (when it is one: a Snakefile beside it).
PACKAGE = Path(__file__).resolve().parent
REPOSITORY = PACKAGE.parent


def outdir_entries(rules: str | os.PathLike | None = None) -> set[str]:
    """The names a study writes at the top of its outdir: every folder a rule's output lies in (read from the
    ``out("<folder>/...")`` paths of ``workflow/rules/*.smk``, so a new chapter's folder is known without a list
    to keep), and :data:`OUTDIR_FILES`.

    Parameters
    ----------
    rules : str or path-like, optional
        The folder of rule files (by default the repository's ``workflow/rules``; a missing folder gives only
        :data:`OUTDIR_FILES`).

    Returns
    -------
    set of str
        Folder and file names.
    """
    rules = Path(rules) if rules is not None else REPOSITORY / "workflow" / "rules"
    names = set(OUTDIR_FILES)
    for path in sorted(rules.glob("*.smk")) if rules.is_dir() else ():
        names.update(_RULE_FOLDER.findall(path.read_text()))
    return names


def check_outdir(outdir: str, repository: str | Path | None = None, rules: str | Path | None = None) -> None:
    """Refuse an output folder the study must not write to.

    Refused: the file-system root; the repository (checkout) itself, or any folder inside the package
    (``qsusp/``), the report sources (``report/``), the workflow (``workflow/``) or ``.git``; a path that is a
    file or cannot be written (the nearest existing parent is tried); and an existing folder holding anything
    at its top that a study does not write (:func:`outdir_entries`: the rules' output folders, the study stamp,
    atomic writers' temporary files), so that a study never mixes its files into a folder of other files.

    Parameters
    ----------
    outdir : str
        As configured (relative to the working directory).
    repository : path, optional
        The checkout (default: the one this package sits in, if it has a Snakefile).
    rules : path, optional
        The folder of the ``.smk`` rule files (default: ``<repository>/workflow/rules``).

    Raises
    ------
    ConfigError
        Naming ``outdir``, the folder and why.
    """
    path = Path(outdir)
    where = Path(os.path.abspath(path))
    resolved = where.resolve()
    if resolved == Path(resolved.anchor):
        raise ConfigError("outdir", f"{outdir!r} is the file-system root; give the study a folder of its own "
                                    f"(for example results_my_car)")
    repository = Path(repository).resolve() if repository is not None else (
        REPOSITORY if (REPOSITORY / "Snakefile").exists() else None)
    protected = [(PACKAGE, "the qsusp package's source")]
    if repository is not None:
        if resolved == repository:
            raise ConfigError("outdir", f"{outdir!r} is the repository itself ({repository}); the study's tables/, "
                                        f"figures/ and report/ would be written among its sources (use results/ "
                                        f"or a folder of its own)")
        protected += [(repository / name, what) for name, what in (
            ("qsusp", "the qsusp package's source"), ("report", "the report's sources"),
            ("workflow", "the workflow's rules, scripts and resources"), (".git", "git's own data"))]
    for folder, what in protected:
        if resolved == folder or resolved.is_relative_to(folder):
            raise ConfigError("outdir", f"{outdir!r} is inside {what} ({folder}); give the study a folder of its "
                                        f"own (for example results_my_car)")
    if path.exists() and not path.is_dir():
        raise ConfigError("outdir", f"{outdir!r} exists and is not a folder")
    if path.is_dir():
        known = outdir_entries(rules if rules is not None else
                               (repository / "workflow" / "rules" if repository is not None else None))
        try:
            foreign = sorted(e.name for e in os.scandir(path) if e.name not in known and not _TEMPORARY.match(e.name))
        except OSError as error:
            raise ConfigError("outdir", f"{outdir!r} cannot be read ({error.strerror or error})") from None
        if foreign:
            shown = ", ".join(foreign[:5]) + (f" and {len(foreign) - 5} more" if len(foreign) > 5 else "")
            raise ConfigError("outdir", f"{outdir!r} holds files a qsusp study does not write ({shown}); an outdir "
                                        f"is new, empty or a previous study's (its folders: "
                                        f"{', '.join(sorted(known - set(OUTDIR_FILES)))})")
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


def validate_config(config: dict, schema: dict | None = None, *, partial: bool = False, notes: list | None = None,
                    repository: str | Path | None = None) -> dict:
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
    repository : path, optional
        The checkout whose sources the outdir must stay out of (:func:`check_outdir`).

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
    _check_known_keys(dict(config), schema)
    config = _coerce_numbers(dict(config), schema, _Schema(schema), [], notes if notes is not None else [])
    _check_finite(config, [])
    import jsonschema  # here, not at the top: a no-op rerun whose config is in the memo imports none of it

    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: (len(e.absolute_path), list(e.absolute_path)))
    if errors:
        raise ConfigError(*_message(errors[0]))
    check_band_order(config)
    check_work_size(config)
    check_memory(config)
    check_cross_fields(config)
    check_runnable(config)
    if not partial:
        check_outdir(config["outdir"], repository)
    return config


# ---------------------------------------------------------------------------------------------
# Cross-field rules: relations between keys that the schema cannot express, each message naming both keys.
# A rule is data (the kind of relation and the two keys), so a new key needs one line here.

#: Where the published tables are (``<table>.csv``, columns ``group, no, ...``): rows a config may name.
#: The thesis's tables, transcribed (package data; the workflow reads them through workflow/resources/thesis).
THESIS_TABLES = resources.files(__package__) / "thesis_tables"

_MISSING = object()


def _lookup(config, key):
    """The value at a dotted key with list indices (``semiactive.history_window[1]``), or ``_MISSING``."""
    value = config
    for part in re.findall(r"[^.\[\]]+|\[\d+\]", key):
        index = int(part[1:-1]) if part.startswith("[") else part
        try:
            value = value[index]
        except (KeyError, IndexError, TypeError):
            return _MISSING
    return value


def _less(config, key, other, strict=True):
    a, b = _lookup(config, key), _lookup(config, other)
    if _MISSING not in (a, b) and not (a < b if strict else a <= b):
        raise ConfigError(key, f"must be {'below' if strict else 'at most'} {other} (got {a!r} and {b!r})")


def _one_based_index(config, key, count_key):
    index, count = _lookup(config, key), _lookup(config, count_key)
    if _MISSING not in (index, count) and not 1 <= index <= count:
        raise ConfigError(key, f"must be one of 1..{count} ({count_key}, 1-based), got {index!r}")


def _member(config, key, list_key):
    value, values = _lookup(config, key), _lookup(config, list_key)
    if _MISSING in (value, values):
        return
    names = list(values) if isinstance(values, dict) else values
    found = value in names if isinstance(value, str) else any(math.isclose(value, v, rel_tol=1e-9) for v in names)
    if not found:
        raise ConfigError(key, f"must be one of {list_key} ({', '.join(map(str, names))}), got {value!r}")


def _member_if(config, key, list_key, switch_key):
    """``key`` among ``list_key`` when the switch ``switch_key`` is on."""
    if _lookup(config, switch_key) is True:
        _member(config, key, list_key)


def _multiple_of_record(config, key, duration_key, transient_key):
    """Band lines on the semi-active record's FFT grid: multiples of 1 / (duration - transient)."""
    value, duration, transient = (_lookup(config, k) for k in (key, duration_key, transient_key))
    if _MISSING in (value, duration, transient) or duration <= transient:
        return
    resolution = 1.0 / (duration - transient)
    if abs(value / resolution - round(value / resolution)) > 1e-6:
        raise ConfigError(key, f"must be a multiple of 1 / ({duration_key} - {transient_key}) = {resolution:g} Hz, "
                               f"the line spacing of the analysed semi-active record, got {value!r}")


def _ratio_within(config, key, denominator_key, ratio_key):
    """``key / denominator_key`` within the schema's range of mass ratios (``ratio_key``'s bounds)."""
    value, denominator = _lookup(config, key), _lookup(config, denominator_key)
    low, high = _MASS_RATIO_RANGE
    if _MISSING not in (value, denominator) and not low <= value / denominator <= high:
        raise ConfigError(key, f"{key} / {denominator_key} = {value / denominator:.3g} must be within {low:g}..{high:g}"
                               f" (the mass ratios of {ratio_key} that the passive searches run on)")


#: wheel mass / body mass that the chapters run on (the schema's range of passive.mass_ratios)
_MASS_RATIO_RANGE = (0.05, 0.5)

#: (check, key, other keys...): every relation between two keys that a chapter's script relies on.
CROSS_FIELD_RULES = (
    (_less, "semiactive.transient", "road_profiles.duration"),        # simulate: the record after the transient
    (_less, "semiactive.history_window[0]", "semiactive.history_window[1]"),
    (_less, "semiactive.history_window[1]", "road_profiles.duration", False),   # semiactive_figures: shown window
    (_one_based_index, "semiactive.history_profile", "road_profiles.n_profiles"),   # semiactive_histories
    (_multiple_of_record, "band.df", "road_profiles.duration", "semiactive.transient"),     # one_sided_psd
    (_multiple_of_record, "band.f_min", "road_profiles.duration", "semiactive.transient"),
    (_member, "passive.absorber_comparison.mass_ratio", "passive.mass_ratios"),       # passive_absorber's seed
    (_member, "passive.absorber_comparison.absorber_ratio", "passive.absorber_ratios"),
    (_member, "adjustable.standard.condition", "adjustable.conditions"),              # adjustable_tables
    (_member, "semiactive.lag", "semiactive.lags_compared"),                          # semiactive_check's lag table
    (_ratio_within, "vehicle.wheel_mass", "vehicle.body_mass", "passive.mass_ratios"),
    (_ratio_within, "adjustable.vehicle.wheel_mass", "adjustable.vehicle.body_mass", "passive.mass_ratios"),
    # envelope_study: the band-convergence table compares the configured road at its own speed
    (_member_if, "road.speed", "envelope.speeds", "envelope.thesis_road"),
)

#: envelope system type -> the thesis tables a published row of it may come from
_ENVELOPE_TABLES = {"passive": ("table_4_1", "table_4_2"), "active_full": ("table_5_1",),
                    "active_limited": ("table_5_2",), "semiactive": ("table_6_1", "table_6_2", "table_6_3"),
                    "slowactive": ("table_7_1",)}

_THESIS_ROWS = {}


def thesis_rows(table, columns=("group", "no"), directory=None):
    """The (group, no) rows (or other key columns) of a published table, as read from its CSV."""
    import csv

    path = Path(directory or THESIS_TABLES) / f"{table}.csv"
    cache_key = (str(path), tuple(columns))
    if cache_key not in _THESIS_ROWS:
        with open(path, newline="") as handle:
            reader = csv.DictReader(line for line in handle if not line.startswith("#"))
            _THESIS_ROWS[cache_key] = {tuple(int(r[c]) if c == "no" else r[c] for c in columns) for r in reader}
    return _THESIS_ROWS[cache_key]


def _require_thesis_row(key, table, row, table_key):
    rows = thesis_rows(table)
    if tuple(row) not in rows:
        groups = sorted({g for g, _ in rows})
        numbers = {g: max(n for gg, n in rows if gg == g) for g in groups}
        raise ConfigError(key, f"{table} ({table_key}) has no row {list(row)}; its rows are "
                               + ", ".join(f"[{g}, 1..{numbers[g]}]" for g in groups))


def _ordered_pairs(value, path):
    """Every ``{min, max}`` and ``{f_min, f_max}`` mapping of the config must increase (generic: new keys too)."""
    if isinstance(value, dict):
        for low, high in (("min", "max"), ("f_min", "f_max")):
            if low in value and high in value and isinstance(value[low], (int, float)) \
                    and isinstance(value[high], (int, float)) and not value[high] > value[low]:
                raise ConfigError(_key(path + [high]), f"must be greater than {_key(path + [low])} "
                                                       f"(got {value[high]!r} <= {value[low]!r})")
        for k, v in value.items():
            _ordered_pairs(v, path + [k])


def check_band_order(config):
    """Every min/max pair increases and the band lies below the profiles' Nyquist frequency (checked before the
    work sizes, which are computed from them)."""
    _ordered_pairs(config, [])
    band, profiles = config.get("band"), config.get("road_profiles")
    if band and profiles and not band["f_max"] < profiles["sample_rate"] / 2:
        raise ConfigError("band.f_max", f"must be below half the profiles' sample rate "
                                        f"(road_profiles.sample_rate / 2 = {profiles['sample_rate'] / 2:g} Hz), "
                                        f"got {band['f_max']!r}")


def check_cross_fields(config: dict) -> None:
    """Refuse a config whose keys contradict each other (the rules of :data:`CROSS_FIELD_RULES`, ordered pairs,
    rows named among the thesis's rows); each message names both keys.

    Parameters
    ----------
    config : dict
        The study's config, its schema already checked.

    Raises
    ------
    ConfigError
    """
    check_band_order(config)
    for check, key, *others in CROSS_FIELD_RULES:
        check(config, key, *others)
    semi = config.get("semiactive") or {}
    for figure, (table, group, no) in (semi.get("histories") or {}).items():
        _require_thesis_row(f"semiactive.histories.{figure}", table, (group, no), "the history's table")
    adjustable = config.get("adjustable") or {}
    for name, (group, no) in (adjustable.get("systems") or {}).items():
        _require_thesis_row(f"adjustable.systems.{name}", "table_a_1", (group, no), "Table A.1 of the appendix")
    if "conditions" in adjustable:
        for (group,) in sorted(thesis_rows("table_a_1", ("group",))):
            if group not in adjustable["conditions"]:
                raise ConfigError("adjustable.conditions", f"must hold condition {group!r}: Table A.1's group "
                                                           f"{group!r} is identified on it (adjustable_identify)")
    if "standard" in adjustable:
        printed = {c for s, c in thesis_rows("table_a_2", ("system", "condition")) if s == "standard"}
        if adjustable["standard"]["condition"] not in printed:
            raise ConfigError("adjustable.standard.condition",
                              f"must be a condition of Table A.2's standard car ({', '.join(sorted(printed))}), "
                              f"the row its damping is fitted to, got {adjustable['standard']['condition']!r}")
    comparison = _lookup(config, "passive.absorber_comparison.sws_cm")
    if comparison is not _MISSING:
        printed = sorted({s for (s,) in thesis_rows("table_4_2", ("sws_cm",))}, key=float)
        if not any(math.isclose(comparison, float(s)) for s in printed):
            raise ConfigError("passive.absorber_comparison.sws_cm",
                              f"must be a working space of Table 4.2's groups ({', '.join(printed)} cm, the "
                              f"two-mass systems the absorber is compared with), got {comparison!r}")
    for i, entry in enumerate((config.get("best") or {}).get("corrected_targets") or []):
        _require_thesis_row(f"best.corrected_targets[{i}].row", entry["table"],
                            (entry["row"][0], int(entry["row"][1:])), f"best.corrected_targets[{i}].table")
    _check_envelope_systems(config.get("envelope") or {})


def _check_envelope_systems(section):
    """Each envelope system that is a published row names a table of its type and one of its rows; names are
    unique."""
    systems = section.get("systems", [])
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
        _require_thesis_row(f"{key}.row", system["table"], system["row"], f"{key}.table")



# ---------------------------------------------------------------------------------------------
# Runnable: the preconditions of the chapters' searches, checked on the config's car, road and band before any
# job (each costs one batched frequency-domain evaluation, milliseconds).

#: Fewest analysis lines of a band: the r.m.s. values are trapezoidal integrals over the lines.
MIN_LINES = 2

# passive tables reproduced for the first mass ratios, in order (workflow/scripts/passive_tables.py)
_PASSIVE_TABLES = ("table_4_1", "table_4_2")


def _thesis_column_rows(table, columns):
    import csv

    with open(THESIS_TABLES / f"{table}.csv", newline="") as handle:
        reader = csv.DictReader(line for line in handle if not line.startswith("#"))
        return [tuple(float(r[c]) for c in columns) for r in reader]


def check_runnable(config: dict) -> None:
    """Refuse a config on which a chapter's search cannot start: too few band lines, or a passive SWS target of
    Tables 4.1/4.2 that the root search's fn bracket (``passive.fn_bracket_hz``) does not bracket on this car,
    road and band (the r.m.s. SWS falls as fn rises, so both ends are evaluated, all rows in one batch).

    Parameters
    ----------
    config : dict
        The study's config, its schema and cross-field rules already checked.

    Raises
    ------
    ConfigError
        Naming the keys that decide it and the row that cannot be met.
    """
    for key in ("band", "adjustable.band"):
        band = _lookup(config, key)
        if band is not _MISSING and _lines(**band) < MIN_LINES:
            raise ConfigError(f"{key}.df", f"gives {_lines(**band)} analysis line(s) on {key}.f_min..f_max; the "
                                           f"r.m.s. integrals need at least {MIN_LINES} (make df smaller)")
    if not all(k in config for k in ("vehicle", "road", "band", "passive")):
        return
    import numpy as np

    from .linear import Band, evaluate
    from .models import two_mass
    from .road import Road
    from .vehicle import QuarterCar, damping_coefficient, spring_stiffness

    vc, band, road = config["vehicle"], Band(**config["band"]), Road(**config["road"])
    mb = vc["body_mass"]
    fn = np.asarray(config["passive"]["fn_bracket_hz"], dtype=float)
    for table, ratio in zip(_PASSIVE_TABLES, config["passive"]["mass_ratios"]):
        rows = _thesis_column_rows(table, ("gamma", "sws_cm"))
        gamma = np.array([[g] for g, _ in rows])
        target = np.array([s for _, s in rows]) / 100.0
        car = QuarterCar(mb, ratio * mb, vc["tyre_stiffness"], name=f"mw/mb={ratio:g}")
        ks = spring_stiffness(fn[None, :], mb)
        with np.errstate(all="ignore"):
            sws = np.asarray(evaluate(two_mass(car, ks, damping_coefficient(gamma, ks, mb)), road, band,
                                      require_stable=False).sws)
        bracketed = np.isfinite(sws).all(axis=1) & (sws[:, 0] > target) & (sws[:, 1] < target)
        if not bracketed.all():
            i = int(np.flatnonzero(~bracketed)[0])
            raise ConfigError("road", f"with vehicle, road and band as configured, the {table} target SWS "
                                      f"{100 * target[i]:g} cm at gamma {gamma[i, 0]:g} (mass ratio {ratio:g}) is not "
                                      f"reached for fn in {fn[0]:g}..{fn[1]:g} Hz (passive.fn_bracket_hz; SWS {100 * sws[i, 0]:.3g} to "
                                      f"{100 * sws[i, 1]:.3g} cm); the passive chapter cannot run: make the road "
                                      f"smoother or slower (road.roughness, road.speed, road.exponent) or change "
                                      f"the vehicle")



# ---------------------------------------------------------------------------------------------
# Memory guard: each job's peak bytes estimated from the config, refused above the machine's available memory (or
# limits.max_memory_bytes), whatever the work-size limits say.

#: Peak bytes per design x analysis line of :func:`qsusp.linear.evaluate` (frequency response, |H|^2 and the
#: weighted sums; measured with tracemalloc: 481 for the two-mass model, 866 for the three-mass), rounded up.
EVALUATE_BYTES = {"two_mass": 500, "three_mass": 900}

#: Peak bytes per line x sample of the eq 3.3 profile synthesis (measured: 16-17.5), rounded up.
SYNTHESIS_BYTES = 18

#: Bytes per semi-active lane x analysis line (the PSDs kept: 3 outputs of float64) and per lane x sample of the
#: road and its derivative refined 2 x substeps (the records themselves are bounded by the simulator's chunks).
SEMIACTIVE_PSD_BYTES, SEMIACTIVE_ROAD_BYTES = 24, 32


def job_memory(config: dict) -> list[tuple[str, int, str]]:
    """Each job's peak memory, estimated from the config before any job.

    Parameters
    ----------
    config : dict
        A validated config (sections may be missing).

    Returns
    -------
    list of (str, int, str)
        (job, bytes, what drives it), for the jobs whose largest batch the config sizes.
    """
    jobs = []
    band, profiles = config.get("band"), config.get("road_profiles")
    lines = _lines(**band) if band else 0
    samples = _samples(profiles) if profiles else 0
    if profiles and lines:
        jobs.append(("road_profiles", lines * samples * SYNTHESIS_BYTES + int(profiles["n_profiles"]) * samples * 16,
                     f"{lines:,} lines x {samples:,} samples"))
    passive = config.get("passive")
    if passive and lines:
        designs = int(passive["map_fn_hz"]["points"]) * len(passive["map_gammas"])
        jobs.append(("passive_map", designs * lines * EVALUATE_BYTES["two_mass"],
                     f"{designs:,} designs (fn points x gammas) x {lines:,} lines"))
        jobs.append(("passive_absorber", lines * EVALUATE_BYTES["three_mass"] * 4, f"{lines:,} lines"))
    active = config.get("active")
    if active and lines:
        designs = int(active["sweep"]["q1"]["points"]) * int(active["sweep"]["q2"]["points"])
        jobs.append(("active_sweep", designs * lines * EVALUATE_BYTES["two_mass"],
                     f"{designs:,} laws (q1 points x q2 points) x {lines:,} lines"))
    envelope = config.get("envelope")
    if envelope and lines:
        designs, lines = _envelope_candidates(envelope), _envelope_lines(envelope, lines)
        roads = (len(envelope["classes"]) + bool(envelope.get("thesis_road"))) * len(envelope["speeds"])
        jobs.append(("envelope_study", designs * lines * EVALUATE_BYTES["two_mass"] + designs * roads * 4 * 8 * 3,
                     f"{designs:,} candidates (gamma points x fn points) x {lines:,} lines, x {roads} roads"))
    semi = config.get("semiactive")
    if semi and profiles and lines:
        lanes = _semiactive_sweep_laws(semi) * int(profiles["n_profiles"])
        refined = int(profiles["n_profiles"]) * samples * 2 * int(semi["substeps"])
        jobs.append(("semiactive_sweep", lanes * lines * SEMIACTIVE_PSD_BYTES + refined * SEMIACTIVE_ROAD_BYTES
                     + 8_000_000 * 8, f"{lanes:,} lanes (laws x profiles) x {lines:,} lines, "
                                      f"{refined:,} refined road samples"))
    best = config.get("best")
    if best and lines:
        designs = int(best["linear"]["population"]) * (2 * 4 + 1)
        jobs.append(("best_linear", designs * lines * EVALUATE_BYTES["two_mass"],
                     f"{designs:,} designs (population x the 2p + 1 stencil) x {lines:,} lines"))
    adjustable = config.get("adjustable") or {}
    if "map_ks" in adjustable and "band" in adjustable:
        adjustable_lines = _lines(**adjustable["band"])
        designs = int(adjustable["map_ks"]["points"]) * len(adjustable["map_gammas"])
        jobs.append(("adjustable_maps", designs * adjustable_lines * EVALUATE_BYTES["two_mass"],
                     f"{designs:,} designs (ks points x gammas) x {adjustable_lines:,} lines of adjustable.band"))
    return jobs


def available_memory() -> int | None:
    """Bytes of memory available to a new process now (Linux's MemAvailable; else free physical pages), or None."""
    try:
        with open("/proc/meminfo") as handle:
            for line in handle:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def _gib(size):
    return f"{size / 2 ** 30:.3g} GiB" if size >= 2 ** 30 else f"{size / 2 ** 20:.3g} MiB"


def check_memory(config: dict, budget: int | None = None) -> None:
    """Refuse a config of which a job would need more memory than ``limits.max_memory_bytes``, or, without that
    key, than the machine has available now (:func:`job_memory`); independent of the work-size limits.

    Parameters
    ----------
    config : dict
        The study's config.
    budget : int, optional
        Bytes a job may use; when None, the config's ``limits.max_memory_bytes``, or without it the memory
        available on this machine now.

    Raises
    ------
    ConfigError
        Naming the job, the size it would need and what drives it.
    """
    if budget is None:
        budget = (config.get("limits") or {}).get("max_memory_bytes")
    source = "limits.max_memory_bytes"
    if budget is None:
        budget, source = available_memory(), "the memory available on this machine"
    if budget is None:
        return
    for job, size, what in job_memory(config):
        if size > budget:
            raise ConfigError("limits.max_memory_bytes", f"the job {job} would need about {_gib(size)} ({what}), "
                                                         f"above {_gib(budget)} ({source}); make the work smaller "
                                                         f"or run it on a larger machine")
