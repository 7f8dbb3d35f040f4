"""Narrow params: a config key reruns only rules whose code reads it.

For every numeric leaf key of config.yaml, a variant changes that one value and ``snakemake --summary`` on a
finished copy of the workflow names the outputs whose params changed. Each rule it names must read the key:
its name appears in the rule's script or in a library module the script runs (a section passed whole to a
library function is read there). A rule that is given a whole section but reads one key of it fails this.
"""

import os
import re
from concurrent.futures import ThreadPoolExecutor

import pytest
import yaml

from qsusp.provenance import library_modules
from workflow_copy import ROOT, params_changed, rule_scripts


def leaves(config, path=()):
    """(path, value) of every leaf of the config: numbers, text, booleans and lists (a list is one key), nested
    mappings followed; ``outdir`` left out (another outdir is another study: every output is missing there)."""
    for key, value in config.items():
        if isinstance(value, dict):
            yield from leaves(value, path + (key,))
        elif path + (key,) != ("outdir",):
            yield path + (key,), value


ALL_LEAVES = [path for path, _ in leaves(yaml.safe_load((ROOT / "config.yaml").read_text()))]


def _sample(paths, step=16):
    """A fixed sample that covers every section: the first key of each section, then every ``step``-th key (28 of
    the 239 keys of config.yaml: each is one ``--summary`` of about two CPU seconds, and every section's rules are
    asked about by its first key)."""
    chosen, seen = [], set()
    for index, path in enumerate(paths):
        if path[0] not in seen or index % step == 0:
            chosen.append(path)
            seen.add(path[0])
    return chosen


#: Every leaf key with QSUSP_KEY_MATRIX=full (one ``--summary`` each, about two CPU seconds per key with the
#: Snakemake workers of tests/snakemake_worker.py: about five minutes on 2 cores); by default a fixed sample covering
#: every section, so that the suite stays within its time.
LEAVES = ALL_LEAVES if os.environ.get("QSUSP_KEY_MATRIX") == "full" else _sample(ALL_LEAVES)


def _number_candidates(value):
    # other values of the same kind: seeds and counts up by one (or two), fractions (levels, tolerances) down,
    # other settings up or down by an eighth, or doubled (a band's lines must stay on the record's FFT grid)
    # (a count doubled where it must be among listed ones, a duration tripled where the record's lines must stay on
    # the band's)
    if isinstance(value, int):
        return [value + 1, value + 2, value * 2]
    return [value * 0.875, value * 1.125, value * 2.0, value * 0.5] if 0 < value < 1 else \
        [value * 1.125, value * 0.875, value * 2.0, value * 0.5, value * 3.0]


def _candidates(value, schema):
    """Other values for a leaf, most likely valid first: a number changed as above, a boolean flipped, a name
    among the schema's other choices, a list with one entry dropped, one entry changed, or every number scaled."""
    if isinstance(value, bool):
        return [not value]
    if isinstance(value, (int, float)):
        return _number_candidates(value)
    if isinstance(value, str):
        return [choice for choice in schema.get("enum", []) if choice != value]
    if not isinstance(value, list):
        return []
    found = []
    numbers = [i for i, item in enumerate(value) if isinstance(item, (int, float)) and not isinstance(item, bool)]
    if numbers and len(numbers) == len(value):
        found += [[item * factor for item in value] for factor in (1.125, 0.875)]
    for i in reversed(numbers):
        found += [value[:i] + [changed] + value[i + 1:] for changed in _number_candidates(value[i])]
    if len(value) > 1:
        found += [value[:-1], value[1:]]
    item_schema = schema.get("items") if isinstance(schema.get("items"), dict) else {}
    for i, item in enumerate(value):
        if isinstance(item, str):
            choices = item_schema.get("enum") or (schema.get("prefixItems", [{}] * len(value))[i] or {}).get("enum", [])
            found += [value[:i] + [choice] + value[i + 1:] for choice in choices if choice != item][:2]
    return found


def _siblings(section, value):
    """Other members of the lists, or other names of the mappings, of a section that hold ``value`` (a key that
    must name one of them: ``passive.absorber_comparison.mass_ratio``, ``adjustable.standard.condition``)."""
    found, pending = [], [section]
    while pending:
        node = pending.pop()
        members = list(node) if isinstance(node, dict) else node if isinstance(node, list) else []
        if isinstance(value, (str, float)) and not isinstance(value, bool) and value in members:
            found += [member for member in members if member != value and type(member) is type(value)]
        pending += list(node.values()) if isinstance(node, dict) else node if isinstance(node, list) else []
    return found


def _changed_variant(config, path):
    """The config with the key at ``path`` changed to the first candidate value that passes validation (a value
    that is refused is refused before any job, which the bad-input tests cover); None if none passes."""
    import copy

    from qsusp.config import ConfigError, _Schema, load_schema, validate_config

    schema = load_schema()
    navigation, node, sub = _Schema(schema), config, schema
    for key in path[:-1]:
        node, sub = node[key], navigation.child(sub, key)
    value = node[path[-1]]
    for value in _candidates(value, navigation.resolve(navigation.child(sub, path[-1]) or {})) + \
            _siblings(config[path[0]], value):
        variant = copy.deepcopy(config)
        target = variant
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
        if path[0] != "limits":  # the work-size guard raised (it plans no rule, as its own keys show) so that a
            variant["limits"] = {key: 10 * limit for key, limit in variant["limits"].items()}  # longer record passes
        try:
            validate_config(copy.deepcopy(variant), schema)
        except ConfigError:
            continue
        return variant
    return None


def param_aliases(root=ROOT):
    """Rule name -> the names under which its params pass single config keys on (``factor=config["compare"]
    ["scaling_factor"]``: the script reads ``params.factor``), key name -> param names."""
    from test_rerun_triggers import _RULE

    aliases = {}
    for rules in sorted((root / "workflow" / "rules").glob("*.smk")):
        for name, body in _RULE.findall(rules.read_text()):
            for alias, key in re.findall(r"^\s+(\w+)=config(?:\[\"\w+\"\])*\[\"(\w+)\"\],?\s*$", body, re.M):
                aliases.setdefault(name, {}).setdefault(key, []).append(alias)
    return aliases


def reads(rule_script, path, aliases=None):
    """Whether the key at ``path`` is read by a script or by the library modules it runs: its name appears as a
    string, a keyword, an attribute or a parameter of a function a section is unpacked into (``**section``). A key
    of a mapping of free names (``semiactive.histories."6.7"``, ``adjustable.conditions.a``) is read through its
    mapping's name (the script iterates it), a key its rule passes on under another name (``aliases``, from
    :func:`param_aliases`) through that name; a script handed the whole config (``snakemake.config``) reads all."""
    script = ROOT / "workflow" / "scripts" / f"{rule_script}.py"
    sources = [script] + library_modules(script, ROOT / "qsusp")
    texts = [source.read_text() for source in sources]
    if "snakemake.config" in texts[0]:
        return True
    names = [path[-1]] + ([path[-2]] if len(path) > 1 and not path[-1].isidentifier() else [])
    names += [alias for name in names for alias in (aliases or {}).get(name, [])]
    patterns = [re.compile(rf"[\"']{re.escape(key)}[\"']|\b{key}\s*=|\.{key}\b|\bdef \w+\([^)]*\b{key}\b")
                for key in names if key.isidentifier()]
    return any(pattern.search(text) for pattern in patterns for text in texts)


def _variant_changes(root, path):
    """The rules whose params a one-key variant of the copy's config changes (None: no other value passes), or the
    error of asking Snakemake (raised by the key's test, not by the fixture, so one key fails alone)."""
    variant = _changed_variant(yaml.safe_load((root / "config.yaml").read_text()), path)
    if variant is None:
        return None
    variant_file = root / f"variant_{'_'.join(path)}.yaml"
    variant_file.write_text(yaml.safe_dump(variant))
    try:
        return params_changed(root, "--configfile", str(variant_file))
    except AssertionError as error:
        return error


@pytest.fixture(scope="module")
def key_changes(finished_copy):
    """Key path -> what :func:`_variant_changes` found: the read-only ``--summary`` runs, one per key, side by side
    on the machine's cores (each is one single-threaded Snakemake process)."""
    root, _ = finished_copy
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        return dict(zip(LEAVES, pool.map(lambda path: _variant_changes(root, path), LEAVES)))


@pytest.mark.workflow
@pytest.mark.slow
@pytest.mark.parametrize("path", LEAVES, ids=[".".join(p) for p in LEAVES])
def test_a_key_reruns_only_rules_that_read_it(finished_copy, key_changes, path):
    root, _ = finished_copy
    changed = key_changes[path]
    if changed is None:
        pytest.skip(f"no other value of {'.'.join(path)} passes validation")
    if isinstance(changed, Exception):
        raise changed
    scripts, aliases = rule_scripts(root), param_aliases(root)
    print(".".join(path), "->", " ".join(sorted(changed)))
    assert not {rule for rule in changed if not reads(scripts[rule], path, aliases.get(rule))}
