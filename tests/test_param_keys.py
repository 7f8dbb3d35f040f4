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


def numeric_leaves(config, path=()):
    """(path, value) of every number (not bool) in the config, nested mappings followed."""
    for key, value in config.items():
        if isinstance(value, dict):
            yield from numeric_leaves(value, path + (key,))
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            yield path + (key,), value


ALL_LEAVES = [path for path, _ in numeric_leaves(yaml.safe_load((ROOT / "config.yaml").read_text()))]

#: Every numeric key with QSUSP_KEY_MATRIX=full (one dry run each, about ten minutes on 2 cores); by default every
#: fifth key, a fixed sample across every section, so that the suite stays within its time.
LEAVES = ALL_LEAVES if os.environ.get("QSUSP_KEY_MATRIX") == "full" else ALL_LEAVES[::5]


def _candidates(value):
    # other values of the same kind: seeds and counts up by one (or two), fractions (levels, tolerances) down,
    # other settings up or down by an eighth, or doubled (a band's lines must stay on the record's FFT grid)
    if isinstance(value, int):
        return [value + 1, value + 2]
    return [value * 0.875, value * 1.125, value * 2.0, value * 0.5] if 0 < value < 1 else \
        [value * 1.125, value * 0.875, value * 2.0, value * 0.5]


def _changed_variant(config, path):
    """The config with the key at ``path`` changed to the first candidate value that passes validation (a value
    that is refused is refused before any job, which the bad-input tests cover); None if none passes."""
    import copy

    from qsusp.config import ConfigError, load_schema, validate_config

    node = config
    for key in path[:-1]:
        node = node[key]
    for value in _candidates(node[path[-1]]):
        variant = copy.deepcopy(config)
        target = variant
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
        try:
            validate_config(copy.deepcopy(variant), load_schema())
        except ConfigError:
            continue
        return variant
    return None


def reads(rule_script, key):
    """Whether a key's name is read (as a string or keyword) by a script or by the library modules it runs."""
    script = ROOT / "workflow" / "scripts" / f"{rule_script}.py"
    sources = [script] + library_modules(script, ROOT / "qsusp")
    # a string key, a keyword, an attribute, or a parameter of a function a section is unpacked into (**section)
    pattern = re.compile(rf"[\"']{key}[\"']|\b{key}\s*=|\.{key}\b|\bdef \w+\([^)]*\b{key}\b")
    return any(pattern.search(path.read_text()) for path in sources)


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
    scripts = rule_scripts(root)
    print(".".join(path), "->", " ".join(sorted(changed)))
    assert not {rule for rule in changed if not reads(scripts[rule], path[-1])}
