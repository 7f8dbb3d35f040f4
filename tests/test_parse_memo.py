"""The parse-time memos of a no-op rerun: what they keep is used only while its sources are byte-identical.

The Snakefile keeps each library module's parsed imports (:class:`qsusp.provenance.ImportMemo`) and the validated
config (:func:`qsusp.config.workflow_config` with ``memo``) in ``.snakemake/qsusp/``. A kept entry must give what
parsing or validating again would give, and any change to what it was computed from must compute it again.
"""

from pathlib import Path

import pytest
import yaml

import qsusp.config as config_module
import qsusp.provenance as provenance
from qsusp.config import ConfigError, load_schema, workflow_config
from qsusp.provenance import ImportMemo, code_hash, library_modules

ROOT = Path(__file__).resolve().parents[1]


def _package(tmp_path):
    pkg = tmp_path / "pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("_DEFINED_IN = {'f': 'a'}\n")
    (pkg / "a.py").write_text("from .b import g\n")
    (pkg / "b.py").write_text("def g():\n    from . import c\n")
    (pkg / "c.py").write_text("x = 1\n")
    (pkg / "d.py").write_text("y = 2\n")
    script = tmp_path / "script.py"
    script.write_text("from pkg import f\n")
    return pkg, script


def test_kept_imports_are_used_unchanged_and_a_changed_module_is_parsed_again(tmp_path, monkeypatch):
    pkg, script = _package(tmp_path)
    memo_file = tmp_path / ".snakemake" / "qsusp" / "imports.json"
    first = ImportMemo(memo_file)
    found = library_modules(script, pkg, {}, first)
    assert [p.name for p in found] == ["a.py", "b.py", "c.py"] and found == library_modules(script, pkg)
    first.save()

    def no_parse(*args):
        raise AssertionError("parsed again")

    real_parse = provenance._parse_imports
    monkeypatch.setattr(provenance, "_parse_imports", no_parse)
    assert library_modules(script, pkg, {}, ImportMemo(memo_file)) == found  # every module read from the memo
    (pkg / "b.py").write_text("from . import d\n")  # b now imports d at module level, and c no more
    monkeypatch.setattr(provenance, "_parse_imports", real_parse)
    again = ImportMemo(memo_file)
    assert [p.name for p in library_modules(script, pkg, {}, again)] == ["a.py", "b.py", "d.py"]
    again.save()
    assert code_hash(library_modules(script, pkg, {}, ImportMemo(memo_file))) == code_hash(library_modules(script, pkg))


def test_a_damaged_import_memo_is_ignored(tmp_path):
    pkg, script = _package(tmp_path)
    memo_file = tmp_path / "imports.json"
    memo_file.write_text('{"parser": "')
    assert library_modules(script, pkg, {}, ImportMemo(memo_file)) == library_modules(script, pkg)


@pytest.fixture
def study(tmp_path):
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["outdir"] = str(tmp_path / "results")
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(config))
    return path, tmp_path / ".snakemake" / "qsusp" / "config.json"


def test_a_config_validated_before_is_not_validated_again(study, monkeypatch):
    path, memo = study
    notes = []
    first = workflow_config([path], (), {"road": {"speed": "2.0e+1"}}, load_schema(), notes=notes, memo=memo)
    assert memo.exists() and notes  # the text 2.0e+1 read as a number, with its note

    def no_validation(*args, **kwargs):
        raise AssertionError("validated again")

    monkeypatch.setattr(config_module, "validate_config", no_validation)
    kept_notes = []
    assert workflow_config([path], (), {"road": {"speed": "2.0e+1"}}, load_schema(), notes=kept_notes,
                           memo=memo) == first
    assert kept_notes == notes
    with pytest.raises(AssertionError, match="validated again"):  # another --config setting: checked again
        workflow_config([path], (), {"road": {"speed": 25.0}}, load_schema(), memo=memo)
    path.write_text(path.read_text() + "\n")  # the same config, other bytes: checked again
    with pytest.raises(AssertionError, match="validated again"):
        workflow_config([path], (), {"road": {"speed": "2.0e+1"}}, load_schema(), memo=memo)


def test_the_outdir_is_checked_every_run_and_a_bad_config_never_kept(study):
    path, memo = study
    config = workflow_config([path], schema=load_schema(), memo=memo)
    Path(config["outdir"]).parent.mkdir(parents=True, exist_ok=True)
    Path(config["outdir"]).write_text("a file where the outdir should be")
    with pytest.raises(ConfigError, match="outdir"):
        workflow_config([path], schema=load_schema(), memo=memo)
    Path(config["outdir"]).unlink()
    kept = memo.read_text()
    with pytest.raises(ConfigError, match="vehicle.body_mass"):
        workflow_config([path], (), {"vehicle": {"body_mass": -1.0}}, load_schema(), memo=memo)
    assert memo.read_text() == kept
