"""An output folder knows the configuration that filled it."""

import json

import pytest

from qsusp.errors import ConfigError
from qsusp.provenance import STUDY_RECORD, claim_outdir, resolved_outdir, study_hash


def test_a_folder_refuses_another_config_under_any_name(tmp_path):
    folder, config, other = tmp_path / "results", {"outdir": "a", "road": {"speed": 20.0}}, {"road": {"speed": 30.0}}
    first = claim_outdir(folder, config)
    assert json.loads((folder / STUDY_RECORD).read_text()) == {"config_hash": first}
    assert claim_outdir(folder, {**config, "outdir": "elsewhere"}) == first  # the folder's own name is not a setting
    (tmp_path / "link").symlink_to(folder)
    with pytest.raises(ConfigError, match=f"{first}.*{study_hash(other)}"):
        claim_outdir(resolved_outdir(tmp_path / "link"), other)
    with pytest.raises(ConfigError, match="QSUSP_FORCE_STUDY"):
        claim_outdir(folder, other, record_study=False)
    assert claim_outdir(folder, other, force=True) == study_hash(other)
    assert json.loads((folder / STUDY_RECORD).read_text()) == {"config_hash": study_hash(other)}


def test_a_symlinked_folder_resolves_to_the_folder(tmp_path):
    (tmp_path / "results").mkdir()
    (tmp_path / "alias").symlink_to(tmp_path / "results")
    assert resolved_outdir("alias", cwd=tmp_path) == "results"
    assert resolved_outdir("results", cwd=tmp_path) == "results"
    (tmp_path / "elsewhere").mkdir()
    assert resolved_outdir(tmp_path / "alias", cwd=tmp_path / "elsewhere") == str((tmp_path / "results").resolve())


def test_canonical_params_ignore_key_order_and_integer_spelling():
    from qsusp.config import load_schema
    from qsusp.provenance import canonical

    schema = load_schema()
    restated = canonical({"road": {"speed": 20, "roughness": 3.14e-06, "exponent": 2.5}}, schema)
    assert repr(restated) == repr(canonical({"road": {"exponent": 2.5, "roughness": 3.14e-06, "speed": 20.0}}, schema))
    assert isinstance(canonical({"road_profiles": {"seed": 5}}, schema)["road_profiles"]["seed"], int)
