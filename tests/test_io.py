from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from qsusp.io import attach_thesis, deviation, response_arrays, response_frame, write_csv, write_json


def test_attach_thesis_puts_published_beside_reproduced():
    repro = pd.DataFrame({"group": ["a", "a"], "no": [1, 2], "rcp": [1.0, 2.0], "extra": [5, 6]})
    thesis = pd.DataFrame({"group": ["a", "a"], "no": [2, 1], "rcp": [2.2, 1.1]})
    out = attach_thesis(repro, thesis, ["group", "no"], ["rcp"])
    assert list(out.columns) == ["group", "no", "rcp", "rcp_thesis", "extra"]
    assert list(out["rcp_thesis"]) == [1.1, 2.2]
    with pytest.raises(KeyError):
        attach_thesis(repro, thesis, ["group", "no"], ["dtl_n"])


def test_deviation():
    assert deviation([1.01, 0.99], [1.0, 1.0]) == pytest.approx([0.01, -0.01])


def test_writers_are_byte_stable(tmp_path):
    frame = pd.DataFrame({"x": [1 / 3, 2 / 3], "y": ["a", "b"]})
    write_csv(frame, tmp_path / "a.csv")
    write_csv(frame.copy(), tmp_path / "b.csv")
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    assert (tmp_path / "a.csv").read_text().splitlines()[1] == "0.333333,a"
    write_json({"b": np.float64(1 / 3), "a": [np.int64(2)]}, tmp_path / "c.json")
    assert (tmp_path / "c.json").read_text() == '{\n  "a": [\n    2\n  ],\n  "b": 0.33333333\n}\n'


def test_response_frame_round_trip():
    f = np.array([1.0, 2.0])
    h = np.arange(12).reshape(2, 2, 3) * (1 + 1j)
    psd = np.arange(12.0).reshape(2, 2, 3)
    frame = response_frame(f, h, psd, pd.DataFrame({"no": [1, 3]}))
    f2, gain, psd2, keys = response_arrays(frame, ["no"])
    assert keys == [1, 3] and np.allclose(f2, f) and np.allclose(gain, np.abs(h)) and np.allclose(psd2, psd)


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "tables" / "t.csv"
    write_csv(pd.DataFrame({"a": [1.0]}), path)
    before = path.read_bytes()

    class Broken(pd.DataFrame):
        def to_csv(self, target, **kwargs):
            Path(target).write_text("a\n1")  # half a table, then the writer dies
            raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        write_csv(Broken({"a": [2.0]}), path)
    assert path.read_bytes() == before
    assert sorted(p.name for p in path.parent.iterdir()) == ["t.csv"]
    write_json({"x": 1.5}, tmp_path / "d.json")
    assert (tmp_path / "d.json").read_text() == '{\n  "x": 1.5\n}\n'
    assert sorted(p.name for p in tmp_path.iterdir()) == ["d.json", "tables"]
