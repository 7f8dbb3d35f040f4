"""Narrow params: a config key reruns only rules whose code reads it.

For every numeric leaf key of config.yaml, a variant changes that one value and ``snakemake --summary`` on a
finished copy of the workflow names the outputs whose params changed. Each rule it names must read the key:
its name appears in the rule's script or in a library module the script runs (a section passed whole to a
library function is read there). A rule that is given a whole section but reads one key of it fails this.
"""

import re

import pytest
import yaml

from qsusp.provenance import library_modules
from test_rerun_triggers import ROOT, finished_copy, params_changed, rule_scripts  # noqa: F401 (fixture)


def numeric_leaves(config, path=()):
    """(path, value) of every number (not bool) in the config, nested mappings followed."""
    for key, value in config.items():
        if isinstance(value, dict):
            yield from numeric_leaves(value, path + (key,))
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            yield path + (key,), value


LEAVES = [path for path, _ in numeric_leaves(yaml.safe_load((ROOT / "config.yaml").read_text()))]


def _changed(value):
    # a valid other value of the same kind: seeds and counts up by one, fractions (levels, tolerances) down, other
    # settings up by an eighth, all within the schema's ranges
    if isinstance(value, int):
        return value + 1
    return value * 0.875 if 0 < value < 1 else value * 1.125


def reads(rule_script, key):
    """Whether a key's name is read (as a string or keyword) by a script or by the library modules it runs."""
    script = ROOT / "workflow" / "scripts" / f"{rule_script}.py"
    sources = [script] + library_modules(script, ROOT / "qsusp")
    pattern = re.compile(rf"[\"']{key}[\"']|\b{key}\s*=|\.{key}\b")
    return any(pattern.search(path.read_text()) for path in sources)


@pytest.mark.workflow
@pytest.mark.slow
@pytest.mark.parametrize("path", LEAVES, ids=[".".join(p) for p in LEAVES])
def test_a_key_reruns_only_rules_that_read_it(finished_copy, path):  # noqa: F811
    root, _ = finished_copy
    variant = yaml.safe_load((root / "config.yaml").read_text())
    node = variant
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = _changed(node[path[-1]])
    variant_file = root / f"variant_{'_'.join(path)}.yaml"
    variant_file.write_text(yaml.safe_dump(variant))
    changed = params_changed(root, "--configfile", str(variant_file))
    scripts = rule_scripts(root)
    print(".".join(path), "->", " ".join(sorted(changed)))
    assert not {rule for rule in changed if not reads(scripts[rule], path[-1])}
