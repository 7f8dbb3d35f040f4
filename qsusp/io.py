"""Reading published thesis tables and writing reproducible result files.

Kept apart from the numerics: only workflow scripts and the report call these.
"""

import json
from pathlib import Path

import numpy as np
import pandas as pd

__all__ = ["read_thesis_table", "attach_thesis", "write_csv", "write_json", "deviation"]


def read_thesis_table(path):
    """A published table transcribed to CSV (``workflow/resources/thesis/*.csv``)."""
    return pd.read_csv(path, comment="#")


def attach_thesis(reproduced, thesis, key, columns):
    """Put each published column ``c`` beside the reproduced one as ``c_thesis``.

    Parameters
    ----------
    reproduced : DataFrame
    thesis : DataFrame
        Published values; must hold every ``key`` and ``columns`` column.
    key : list of str
        Columns identifying a row (for example ``["group", "no"]``).
    columns : list of str
        Published columns to attach.

    Returns
    -------
    DataFrame
        ``reproduced`` with ``c_thesis`` inserted right after each ``c``.
    """
    missing = [c for c in list(key) + list(columns) if c not in thesis.columns]
    if missing:
        raise KeyError(f"thesis table lacks columns {missing}")
    published = thesis[list(key) + list(columns)].rename(columns={c: f"{c}_thesis" for c in columns})
    merged = reproduced.merge(published, on=list(key), how="left", validate="one_to_one")
    order = []
    for c in reproduced.columns:
        order.append(c)
        if c in columns:
            order.append(f"{c}_thesis")
    return merged[order + [c for c in merged.columns if c not in order]]


def deviation(reproduced, published):
    """Relative deviation (reproduced - published) / |published|."""
    reproduced, published = np.asarray(reproduced, dtype=float), np.asarray(published, dtype=float)
    return (reproduced - published) / np.abs(published)


def write_csv(frame, path, digits=6):
    """Write a table with fixed significant digits so that reruns are byte-identical."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    frame.to_csv(path, index=False, float_format=f"%.{digits}g", lineterminator="\n")


def write_json(data, path, digits=8):
    """Write JSON with floats rounded to fixed significant digits and sorted keys."""
    def clean(value):
        if isinstance(value, dict):
            return {str(k): clean(v) for k, v in value.items()}
        if isinstance(value, (list, tuple, np.ndarray)):
            return [clean(v) for v in value]
        if isinstance(value, (float, np.floating)):
            return float(f"{float(value):.{digits}g}")
        if isinstance(value, np.integer):
            return int(value)
        if isinstance(value, np.bool_):
            return bool(value)
        return value

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(clean(data), indent=2, sort_keys=True) + "\n")
