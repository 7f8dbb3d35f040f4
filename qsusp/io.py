"""Reading published thesis tables and writing reproducible result files.

Kept apart from the numerics: only workflow scripts and the report call these.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import contextlib
import json
import logging
import os
import re
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from .errors import QsuspError

if TYPE_CHECKING:
    from .search.outcome import DesignOutcome

# table columns of a four-gain control law (k1..k4 as the thesis prints them)
GAIN_COLUMNS = ["k1", "k2", "k3", "k4"]

__all__ = ["GAIN_COLUMNS", "DESIGN_KEYS", "GROUP_SWS_CM", "ResultsTableError", "read_results_table", "read_thesis_table", "attach_thesis", "atomic_path", "remove_stale_temporaries", "write_csv", "write_json",
           "write_text", "deviation", "response_frame", "response_arrays", "script_logger", "best_design_table"]


#: Row key of a design table (Tables 4.1-7.1 and their best-design tables): group a, b, c, each numbered 1..n.
DESIGN_KEYS = ("group", "no")

#: Working space of each design group of the thesis's tables, cm.
GROUP_SWS_CM = {"a": 1.5, "b": 2.0, "c": 2.5}


class ResultsTableError(QsuspError):
    """A results table does not meet its contract (unreadable, a column or a row missing, a value not finite);
    ``system`` is the file."""


def read_results_table(path: str | Path, columns: Sequence[str] = (), finite: Sequence[str] = (),
                       design_rows: bool = False, complete: Sequence[str] = ()) -> pd.DataFrame:
    """Read a results table written by the workflow and check it against its contract.

    Parameters
    ----------
    path : path
    columns : sequence of str
        Columns the reader needs.
    finite : sequence of str
        Columns whose every value must be a finite number (but in rows whose ``status`` is neither ``met`` nor
        ``not met``, such as ``infeasible``: an outcome that found no design leaves its values empty and gives its
        reason).
    design_rows : bool
        The rows are designs keyed by :data:`DESIGN_KEYS`: groups ``a``, ``b``, ``c``, each numbered ``1..n`` with
        one ``n`` (a removed or a cut row breaks it).
    complete : sequence of str
        Columns with a value in every row (a row's key, text or number).

    Returns
    -------
    DataFrame

    Raises
    ------
    ResultsTableError
        Naming the file and what is wrong; the table's own rule rebuilds it (delete it, or ``--forcerun`` the rule).
    """
    def fail(reason):
        raise ResultsTableError(str(path), f"{reason}; rerun the rule that writes it (delete the file first)")

    try:
        with open(path, "rb") as handle:  # the writer (write_csv) ends every line, the last one included
            if handle.seek(0, os.SEEK_END) and (handle.seek(-1, os.SEEK_END), handle.read(1))[1] != b"\n":
                fail("cut short: its last line has no line break (the file was truncated)")
        frame = pd.read_csv(path)
    except OSError as error:
        fail(f"cannot be read ({error.strerror or error})")
    except (pd.errors.EmptyDataError, pd.errors.ParserError, UnicodeDecodeError) as error:
        fail(f"not a readable table ({type(error).__name__}: {str(error).strip()})")
    needed = list(dict.fromkeys([*columns, *finite, *complete, *(DESIGN_KEYS if design_rows else ())]))
    missing = [column for column in needed if column not in frame.columns]
    if missing:
        fail(f"columns {missing} missing")
    if not len(frame):
        fail("no rows")
    # a design row whose outcome found no design ("infeasible", "outside family": any status but "met" and "not
    # met", which give a design) leaves its values empty by contract, and says why in its reason
    exempt = (~frame["status"].isin(("met", "not met"))).to_numpy() if "status" in frame.columns else \
        np.zeros(len(frame), bool)
    for column in complete:
        empty = frame[column].isna().to_numpy()
        if empty.any():
            fail(f"column {column!r} empty in {int(empty.sum())} row(s), first at row {int(np.argmax(empty)) + 1}")
    for column in finite:
        values = pd.to_numeric(frame[column], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(values) & ~exempt
        if bad.any():
            fail(f"column {column!r} not finite in {int(bad.sum())} row(s), first at row {int(np.argmax(bad)) + 1}")
    if design_rows:
        numbers = pd.to_numeric(frame["no"], errors="coerce")
        groups = {group: sorted(numbers[frame["group"] == group].tolist()) for group in ("a", "b", "c")}
        count = len(groups["a"])
        if set(frame["group"]) != set(groups) or any(rows != list(range(1, count + 1)) for rows in groups.values()):
            fail(f"design rows are not groups a, b, c numbered 1..{count} each: "
                 + "; ".join(f"{group}: {rows}" for group, rows in groups.items()))
    return frame


def read_thesis_table(path: "str | os.PathLike") -> pd.DataFrame:
    """A published table transcribed to CSV (``workflow/resources/thesis/*.csv``).

    Parameters
    ----------
    path : path-like
        The CSV file (lines starting with ``#`` are comments).

    Returns
    -------
    DataFrame
    """
    return pd.read_csv(path, comment="#")


def attach_thesis(reproduced: pd.DataFrame, thesis: pd.DataFrame, key: Sequence[str],
                  columns: Sequence[str]) -> pd.DataFrame:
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


def deviation(reproduced: ArrayLike, published: ArrayLike) -> NDArray[np.float64]:
    """Relative deviation (reproduced - published) / |published|.

    Parameters
    ----------
    reproduced, published : array_like
        Broadcast together.

    Returns
    -------
    ndarray
    """
    reproduced, published = np.asarray(reproduced, dtype=float), np.asarray(published, dtype=float)
    return (reproduced - published) / np.abs(published)


@contextlib.contextmanager
def atomic_path(path: "str | os.PathLike") -> Iterator[Path]:
    """A temporary file beside ``path`` to write to; renamed onto ``path`` only when the block succeeds.

    No reader ever sees a half-written file: ``path`` is either absent, the old file or the
    complete new one (``os.replace`` is atomic on one file system). On an error the
    temporary file is removed and ``path`` is left as it was. The temporary name keeps the
    suffix, so writers that choose the format by extension (``savefig``) still work.

    A writer killed before its rename (``kill -9``, a node lost) cannot remove its
    temporary file; the next writer of the same target does (:func:`remove_stale_temporaries`),
    so a rerun leaves none behind.

    Parameters
    ----------
    path : path-like
        The file to write (its folder is created).

    Yields
    ------
    Path
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(path)
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp{path.suffix}")
    try:
        yield temporary
        os.replace(temporary, path)
    finally:
        temporary.unlink(missing_ok=True)


def _process_alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OSError):
        return True  # someone else's process, or cannot tell: leave its file
    return True


def remove_stale_temporaries(path: str | os.PathLike) -> list[Path]:
    """Remove the temporary files of earlier writers of ``path`` (``.<name>.<pid>.tmp<suffix>``, see
    :func:`atomic_path`) whose process no longer runs; returns the paths removed.

    Only the same target's temporaries are touched, and a live writer's never.

    Parameters
    ----------
    path : path-like
        The target whose earlier temporaries are removed.
    """
    path = Path(path)
    pattern = re.compile(rf"^\.{re.escape(path.name)}\.(\d+)\.tmp{re.escape(path.suffix)}$")
    removed = []
    if not path.parent.is_dir():
        return removed
    for sibling in path.parent.iterdir():
        match = pattern.match(sibling.name)
        if match and int(match.group(1)) != os.getpid() and not _process_alive(int(match.group(1))):
            sibling.unlink(missing_ok=True)
            removed.append(sibling)
    return removed


def write_text(text: str, path: "str | os.PathLike") -> None:
    """Write a text file through :func:`atomic_path`.

    Parameters
    ----------
    text : str
    path : path-like
    """
    with atomic_path(path) as temporary:
        temporary.write_text(text)


def write_csv(frame: pd.DataFrame, path: "str | os.PathLike", digits: int = 6) -> None:
    """Write a table with fixed significant digits so that reruns are byte-identical (atomically).

    Parameters
    ----------
    frame : DataFrame
        Written without its index.
    path : path-like
    digits : int, optional
        Significant digits of every float.
    """
    with atomic_path(path) as temporary:
        frame.to_csv(temporary, index=False, float_format=f"%.{digits}g", lineterminator="\n")


def write_json(data: Any, path: "str | os.PathLike", digits: int = 8) -> None:
    """Write JSON with floats rounded to fixed significant digits and sorted keys (atomically).

    Parameters
    ----------
    data : dict, list or scalar
        numpy scalars and arrays are written as numbers and lists.
    path : path-like
    digits : int, optional
        Significant digits of every float.
    """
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

    write_text(json.dumps(clean(data), indent=2, sort_keys=True) + "\n", path)


def response_frame(f: ArrayLike, response: ArrayLike, psd: ArrayLike, systems: pd.DataFrame) -> pd.DataFrame:
    """Long table of frequency responses and PSDs, for plotting rules to read.

    Parameters
    ----------
    f : ndarray, shape (nf,)
    response : ndarray, shape (nsys, nf, 3), complex
    psd : ndarray, shape (nsys, nf, 3)
    systems : DataFrame, nsys rows
        Identifying columns of each system (for example group, no, label).

    Returns
    -------
    DataFrame
        One row per system and frequency: the identifying columns, ``f_hz``, then
        ``gain_<output>`` (|H|) and ``psd_<output>`` for the outputs ``acc``, ``dtl``, ``sws``.
    """
    names = ("acc", "dtl", "sws")
    nsys, nf = response.shape[:2]
    frame = systems.loc[systems.index.repeat(nf)].reset_index(drop=True)
    frame["f_hz"] = np.tile(f, nsys)
    for i, name in enumerate(names):
        frame[f"gain_{name}"] = np.abs(response[..., i]).ravel()
    for i, name in enumerate(names):
        frame[f"psd_{name}"] = psd[..., i].ravel()
    return frame


def response_arrays(frame: pd.DataFrame, by: "str | Sequence[str]") -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], list]:
    """Inverse of :func:`response_frame`: (f, |H| (nsys, nf, 3), psd (nsys, nf, 3), system keys).

    Keys are tuples for several ``by`` columns and plain values for one.

    Parameters
    ----------
    frame : DataFrame
        As :func:`response_frame` writes it.
    by : str or sequence of str
        The columns that name a system.

    Returns
    -------
    tuple
        (f, gain, psd, keys), in the order of the systems in ``frame``.
    """
    names = ("acc", "dtl", "sws")
    groups = list(frame.groupby(by, sort=False))
    f = groups[0][1]["f_hz"].to_numpy()
    gain = np.stack([g[[f"gain_{n}" for n in names]].to_numpy() for _, g in groups])
    psd = np.stack([g[[f"psd_{n}" for n in names]].to_numpy() for _, g in groups])
    keys = [key[0] if isinstance(key, tuple) and len(key) == 1 else key for key, _ in groups]
    return f, gain, psd, keys


def script_logger(log_file: "str | os.PathLike", name: str = "qsusp") -> logging.Logger:
    """A logger writing progress lines to a rule's log file (and nothing to stdout).

    Parameters
    ----------
    log_file : path-like
        The rule's ``log:`` file.
    name : str, optional
        Logger name.

    Returns
    -------
    logging.Logger
    """
    logger = logging.getLogger(name)
    logger.setLevel(logging.INFO)
    handler = logging.FileHandler(log_file, mode="w")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    logger.handlers[:] = [handler]
    return logger


def best_design_table(thesis: pd.DataFrame, outcomes: Sequence[DesignOutcome], notes: Sequence[str],
                      parameters: Sequence[str], fixed: Sequence[str] = (),
                      weight_family: pd.DataFrame | None = None) -> pd.DataFrame:
    """The best-designs table of a published table (``table_<t>_best.csv``).

    Parameters
    ----------
    thesis : DataFrame
        The published table (``group``, ``no``, ``sws_cm``, ``dtl_n``, ``rcp`` and the parameters).
    outcomes : sequence of qsusp.search.DesignOutcome
        One per row, in the table's order.
    notes : sequence of str
        Per row, the corrected target (empty if the printed one is used).
    parameters : sequence of str
        The design's parameter columns.
    fixed : sequence of str, optional
        Published columns held fixed in the design (e.g. ``ks``, ``cs`` of Table 7.1), copied.
    weight_family : DataFrame, optional
        The table's weight-family designs; their RCP where they met the targets is put beside
        (``rcp_weight_family``).

    Returns
    -------
    DataFrame
        ``group, no``, fixed columns, each parameter and ``rcp, dtl_n, sws_cm`` beside its
        ``_thesis``, then ``rcp_gain_pct`` = (thesis - best) / thesis x 100, ``targets_met``,
        ``on_bound``, ``evaluations``, ``seconds`` and the rest of the outcome.
    """
    rows = []
    for (_, row), outcome, note in zip(thesis.iterrows(), outcomes, notes):
        record = outcome.record()
        rows.append({"group": row["group"], "no": row["no"], **{c: row[c] for c in fixed},
                     **{c: record[c] for c in parameters}, "rcp": record["rcp"], "dtl_n": record["dtl_n"],
                     "sws_cm": record["sws_cm"], "targets_met": record["targets_met"], "on_bound": record["on_bound"],
                     "evaluations": record["evaluations"], "seconds": record["seconds"],
                     "target_note": note, "status": record["status"], "start": record["start"],
                     "reason": record["reason"], **outcome.details})
    frame = attach_thesis(pd.DataFrame(rows), thesis, ["group", "no"], list(parameters) + ["rcp", "dtl_n", "sws_cm"])
    position = frame.columns.get_loc("sws_cm_thesis") + 1
    frame.insert(position, "rcp_gain_pct", 100.0 * (frame["rcp_thesis"] - frame["rcp"]) / frame["rcp_thesis"])
    if weight_family is not None:
        met = weight_family[weight_family["targets_met"].astype(bool)][["group", "no", "rcp"]]
        frame = frame.merge(met.rename(columns={"rcp": "rcp_weight_family"}), on=["group", "no"], how="left")
    return frame
