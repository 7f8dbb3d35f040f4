"""The Snakefile includes every rule file once, explicitly, in an order where each file comes after the files whose
names it uses at parse time (so the workflow does not depend on the alphabetical order of file names)."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RULES = ROOT / "workflow" / "rules"


def included():
    return re.findall(r'^include:\s*"workflow/rules/([a-z_]+)\.smk"', (ROOT / "Snakefile").read_text(), re.M)


def test_every_rule_file_is_included_once():
    names = included()
    assert sorted(names) == sorted(p.stem for p in RULES.glob("*.smk"))
    assert len(names) == len(set(names))
    assert names[0] == "common" and names[-1] == "report"


def test_a_file_comes_after_the_files_defining_the_names_it_uses():
    order = {name: k for k, name in enumerate(included())}
    defined = {}
    for path in RULES.glob("*.smk"):
        for name in re.findall(r"^([A-Z][A-Z0-9_]+)\s*=", path.read_text(), re.M):
            defined.setdefault(name, path.stem)
    late = []
    for path in RULES.glob("*.smk"):
        # parse-time uses only: lines outside lambda bodies (a lambda runs after every file is read)
        text = "\n".join(line for line in path.read_text().splitlines() if "lambda" not in line)
        for name, home in defined.items():
            if home != path.stem and re.search(rf"\b{name}\b", text) and order[home] > order[path.stem]:
                late.append(f"{path.stem}.smk uses {name} of {home}.smk, included after it")
    assert not late, late
