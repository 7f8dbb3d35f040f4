"""Assemble the reproduction report from result files and per-chapter section specifications.

Each chapter's ``report/sections/<chapter>.yaml`` names its tables, figures and
errata; this module reads only those result files (it never recomputes), sets
each reproduced value beside the published one with its deviation, and renders
one HTML document with Jinja2. (pandas and Jinja2 are imported where used: the Snakefile
reads the section files through :func:`read_section_spec` at parse time.)
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import json
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

if TYPE_CHECKING:
    from collections.abc import Callable, Sequence
    import pandas as pd

__all__ = ["ComparedTable", "Erratum", "errata_of", "compare_table", "read_section_spec", "load_section", "build_report",
           "write_pdf", "format_number", "format_scientific", "Finding", "FINDING_READERS", "finding_reader",
           "build_findings", "erratum_labels"]


def format_number(value: object) -> str:
    """Compact display of a table value (4 significant figures, integers for large magnitudes).

    Parameters
    ----------
    value : object
        A table cell: None or NaN (shown empty), a bool (``yes``/``no``), an integer, a float, or anything else
        (shown by ``str``).

    Returns
    -------
    str
    """
    if value is None or (isinstance(value, float) and np.isnan(value)):
        return ""
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        magnitude = abs(float(value))
        if magnitude >= 1e7:
            return f"{value:.4g}"
        if magnitude >= 1000:
            return f"{value:.0f}"
        if magnitude >= 1e-3 or magnitude == 0:
            return f"{value:.4g}"
        return f"{value:.3e}"
    return str(value)


@dataclass
class ComparedTable:
    """A thesis table with reproduced values, published values and deviations.

    Attributes
    ----------
    name, caption, file : str
    header : list of str
    rows : list of list of dict
        Cells ``{"text": ..., "cls": ...}``; ``cls`` marks deviations beyond tolerance.
    cells : int
        Number of compared cells.
    within : int
        Compared cells within tolerance.
    worst : float
        Largest relative (or absolute, for absolute tolerances) deviation.
    worst_label : str
        That deviation as the table prints it (``+1.23 %``, or ``+0.05`` for an absolute tolerance).
    compared : bool
        Whether the table is compared with published values (False: the reproduced values shown alone).
    notes : list of str
        Remarks on the table (empty unless its caller adds them).
    explained : int
        Compared cells beyond tolerance that an erratum of the section explains.
    errata : list of str
        The anchors of the errata that explain cells of this table.
    rerun : bool
        Whether the table is a thesis-method rerun (the thesis's method run again, with designs of its own),
        counted apart from the forward reproduction.
    """

    name: str
    caption: str
    file: str
    header: list
    rows: list
    cells: int = 0
    within: int = 0
    worst: float = 0.0
    worst_label: str = ""
    compared: bool = True
    notes: list = field(default_factory=list)
    explained: int = 0
    errata: list = field(default_factory=list)
    rerun: bool = False

    @property
    def unexplained(self):
        """Compared cells beyond tolerance that no erratum explains."""
        return self.cells - self.within - self.explained


@dataclass(frozen=True)
class Erratum:
    """An erratum of the thesis as a section file states it.

    Attributes
    ----------
    id : str
        Its anchor in the report's errata section (``erratum-<section>-<id>``).
    text : str
        The erratum (HTML).
    explains : tuple of dict
        The compared cells it explains: each ``{"table": name, "rows": [{key column: value, ...}, ...],
        "columns": [...]}`` (no ``rows`` or ``columns``: every row or column of the table).
    """

    id: str
    text: str
    explains: tuple = ()

    def __str__(self):
        return self.text

    def covers(self, table, record, key, column):
        """Whether this erratum explains the cell (``column`` of ``record``) of the compared table ``table``.

        Parameters
        ----------
        table : str
            The compared table's name.
        record : mapping
            The cell's row of the results file.
        key : sequence of str
            The table's key columns (a scope's ``rows`` name values of these).
        column : str
            The compared column.

        Returns
        -------
        bool
        """
        for scope in self.explains:
            if scope["table"] != table or column not in scope.get("columns", [column]):
                continue
            rows = scope.get("rows")
            if rows is None or any(all(c in key and format_number(record[c]) == format_number(v) for c, v in row.items())
                                   for row in rows):
                return True
        return False


def errata_of(spec: dict, section: str) -> list[Erratum]:
    """The errata of a section file as :class:`Erratum`: a plain string, or ``{id, text, explains}``.

    Parameters
    ----------
    spec : dict
        The parsed section file.
    section : str
        The section's key (its file's stem), which makes the anchors unique across sections.

    Returns
    -------
    list of Erratum
    """
    errata = []
    for n, entry in enumerate(spec.get("errata", []) or [], start=1):
        if isinstance(entry, str):
            errata.append(Erratum(f"erratum-{section}-{n}", entry))
            continue
        unknown = set(entry) - {"id", "text", "explains"}
        if unknown or "text" not in entry:
            raise ValueError(f"section {section}: erratum {n} needs 'text' (and optionally 'id', 'explains'), "
                             f"unknown keys {sorted(unknown)}")
        errata.append(Erratum(f"erratum-{section}-{entry.get('id', n)}", entry["text"],
                              tuple(entry.get("explains", []) or [])))
    return errata


def _shown_class(value):
    """Cell class of a plain (not compared) value: text left-aligned, booleans marked yes/no."""
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, str):
        return "text"
    return ""


def _tolerance(spec):
    if isinstance(spec, dict):
        return ("abs", float(spec["abs"]))
    return ("rel", float(spec))


def compare_table(frame: pd.DataFrame, spec: dict, errata: Sequence[Erratum] = ()) -> ComparedTable:
    """Lay out one table: key columns, then reproduced / thesis / deviation per compared column.

    Parameters
    ----------
    frame : DataFrame
        The result file, holding ``c`` and ``c_thesis`` for every compared column ``c``.
    spec : dict
        The table's entry of a section file (``name``, ``file``, ``key``, ``compare``, ``show``,
        optionally ``max_rows`` to show only the first rows, ``rerun: true`` for a thesis-method rerun).
    errata : sequence of Erratum, optional
        A cell beyond tolerance that one of them explains (:meth:`Erratum.covers`) is counted in ``explained``
        and the erratum's anchor listed in ``errata``.

    Returns
    -------
    ComparedTable
    """
    import pandas as pd

    key = list(spec.get("key", []))
    compare = dict(spec.get("compare", {}) or {})
    show = list(spec.get("show", []) or [])
    missing = [c for c in key + show + list(compare) + [f"{c}_thesis" for c in compare] if c not in frame.columns]
    if missing:
        raise KeyError(f"{spec['name']} ({spec['file']}): missing columns {missing}")
    if not compare and not key and not show:
        show = list(frame.columns)
    header = key + show
    for column in compare:
        header += [column, f"{column} (thesis)", "deviation"]
    table = ComparedTable(spec["name"], spec.get("caption", ""), spec["file"], header, [], compared=bool(compare),
                          rerun=bool(spec.get("rerun", False)))
    worst = -1.0
    shown = frame if spec.get("max_rows") is None else frame.head(int(spec["max_rows"]))
    for _, record in shown.iterrows():
        cells = [{"text": format_number(record[c]), "cls": "key"} for c in key]
        cells += [{"text": format_number(record[c]), "cls": _shown_class(record[c])} for c in show]
        for column, tol_spec in compare.items():
            value, published = record[column], record[f"{column}_thesis"]
            kind, tol = _tolerance(tol_spec)
            cells.append({"text": format_number(value), "cls": "repro"})
            cells.append({"text": format_number(published), "cls": "thesis"})
            if pd.isna(published) or pd.isna(value):
                cells.append({"text": "", "cls": ""})
                continue
            if kind == "abs":
                dev = float(value - published)
                text, size = f"{dev:+.2f}", abs(dev)
            else:
                dev = float((value - published) / abs(published)) if published != 0 else np.inf
                text, size = f"{100 * dev:+.2f} %", abs(dev)
            ok = size <= tol * (1 + 1e-9)
            table.cells += 1
            table.within += int(ok)
            if size > worst:
                worst = size
                table.worst_label = text
            why = None if ok else next((e for e in errata if e.covers(spec["name"], record, key, column)), None)
            if why is not None:
                table.explained += 1
                if why.id not in table.errata:
                    table.errata.append(why.id)
            cells.append({"text": text, "cls": "ok" if ok else "bad"})
        table.rows.append(cells)
    table.worst = max(worst, 0.0)
    return table


def _holds(column):
    """A claims table's ``holds`` column as booleans (accepts bools, 0/1 and true/yes strings)."""
    if column.dtype == bool:
        return column
    return column.astype(str).str.strip().str.lower().isin(["true", "yes", "1", "1.0"])


class _SectionLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """YAML 1.1 without yes/no/on/off booleans: section files name a column ``no``. (libyaml's parser where
    installed: the Snakefile reads every section file at parse time.)"""


_SectionLoader.yaml_implicit_resolvers = {
    first: [(tag, regex) for tag, regex in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_SectionLoader.add_implicit_resolver("tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                                     list("tTfF"))


def read_section_spec(path: str | Path) -> dict:
    """The parsed section file alone (no result files read); ``no`` stays a column name, not False.

    Parameters
    ----------
    path : str or Path
        A report section file (``report/sections/*.yaml``).

    Returns
    -------
    dict
        The section's specification, as written.
    """
    return yaml.load(Path(path).read_text(), Loader=_SectionLoader)


def format_scientific(value: float) -> str:
    """HTML of a number in scientific notation, as the method texts print road constants: 3.14&times;10<sup>-6</sup>.

    Parameters
    ----------
    value : float
        Shown to 3 significant figures.

    Returns
    -------
    str
        HTML; a number that ``.3g`` prints without an exponent is returned as that text.
    """
    text = f"{float(value):.3g}"
    if "e" not in text:
        return text
    mantissa, exponent = text.split("e")
    power = f"10<sup>{int(exponent)}</sup>"
    return power if mantissa == "1" else f"{mantissa}&times;{power}"


_COUNT_WORDS = dict(enumerate(["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"]))


def _method_environment():
    import jinja2

    env = jinja2.Environment()
    env.filters["sci"] = format_scientific
    env.filters["g"] = lambda value: f"{float(value):g}"
    env.filters["words"] = lambda n: _COUNT_WORDS.get(int(n), str(int(n)))
    return env


def _run_values(config):
    """Derived values of the run's configuration that the method texts print (band lines, profile samples)."""
    if not config:
        return {}
    band, profiles = config["band"], config["road_profiles"]
    rate = profiles["sample_rate"]
    return {"lines": int(round((band["f_max"] - band["f_min"]) / band["df"])) + 1,
            "samples": int(round(profiles["duration"] * rate)),
            "analysed_samples": int(round((profiles["duration"] - config["semiactive"]["transient"]) * rate))}


def section_table_contract(spec: dict) -> dict:
    """What a section's table must hold, from its entry in the section file: the columns the report shows, a value
    in every key cell (and every verdict of a claims table), a finite number in every compared (reproduced) cell,
    and, for a thesis design table (``tables/table_*.csv`` keyed by ``group, no``: Tables 4.1-7.1, A.1 and their
    check and best-design tables), the design rows a, b, c numbered 1..n (the arguments of
    :func:`qsusp.io.read_results_table`; a file cut short is refused whatever its contract).

    Compared cells of a row whose ``status`` says it found no design (``infeasible``) may be empty: that is its
    outcome, not damage. The published (``_thesis``) columns may be empty (the thesis prints no value there).
    """
    from .io import DESIGN_KEYS

    key = list(spec.get("key", []) or [])
    compare = list(spec.get("compare", {}) or {})
    show = list(spec.get("show", []) or [])
    # a claims table's verdicts: an empty one would count as "does not hold" (build_findings)
    verdicts = [column for column in ("claim", "holds") if column in show] if "holds" in show else []
    return {"columns": key + show + compare + [f"{column}_thesis" for column in compare],
            "complete": key + verdicts, "finite": compare,
            "design_rows": key == list(DESIGN_KEYS) and Path(spec["file"]).name.startswith("table_")}


def read_section_table(path: str | Path, spec: dict) -> pd.DataFrame:
    """A table a report section shows, read against its contract (:func:`section_table_contract`).

    Raises
    ------
    qsusp.io.ResultsTableError
        Naming the file, when it is damaged (cut short, a row or column missing, a value not finite).
    """
    from .io import read_results_table

    return read_results_table(path, **section_table_contract(spec))


def _read_json(path: str | Path):
    """A JSON result file; a damaged one stops the report naming the file."""
    from .io import ResultsTableError

    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError) as error:
        raise ResultsTableError(str(path), f"not a readable JSON file ({type(error).__name__}: {error}); rerun the "
                                           f"rule that writes it (delete the file first)") from None


def load_section(path: str | Path, outdir: str | Path, config: dict | None = None) -> dict:
    """Read a section file and the result files it names.

    Parameters
    ----------
    path, outdir : str or Path
        The section file and the run's output directory.
    config : dict, optional
        The run's configuration: the method text prints its road, band and profile settings
        (as ``config`` and the derived ``run.lines``, ``run.samples``, ``run.analysed_samples``).

    Returns
    -------
    dict
        The section with ``tables`` as :class:`ComparedTable`, ``frames`` (name -> DataFrame),
        ``data`` (name -> parsed JSON), ``errata`` as :class:`Erratum` and rendered ``method`` HTML.
    """
    spec = read_section_spec(path)
    outdir = Path(outdir)
    frames = {t["name"]: read_section_table(outdir / t["file"], t) for t in spec.get("tables", [])}
    data = {d["name"]: _read_json(outdir / d["file"]) for d in spec.get("data", [])}
    errata = errata_of(spec, Path(path).stem)
    tables = [compare_table(frames[t["name"]], t, errata) for t in spec.get("tables", [])]
    try:
        method = _method_environment().from_string(spec.get("method", "")).render(
            tables=frames, data=data, np=np, config=config or {}, run=_run_values(config))
    except Exception as error:  # a template error names the section whose method text failed
        raise ValueError(f"{path}: the method text does not render: {type(error).__name__}: {error}") from error
    for figure in spec.get("figures", []):
        if not (outdir / figure["file"]).exists():
            raise FileNotFoundError(f"{path}: figure {figure['file']} is not in {outdir}")
    return {**spec, "key": Path(path).stem, "method": method, "tables": tables, "frames": frames, "data": data,
            "errata": errata}


@dataclass(frozen=True)
class Finding:
    """One line of the report's findings page.

    Attributes
    ----------
    topic : str
        The group it is listed under ("Tables reproduced", "Errata", ...).
    text : str
        The line (HTML), every number in it read from a results file.
    source : str
        The results file (relative to the output directory) or section it was read from.
    bad : bool
        Marks a deviation, a claim that does not hold, and so on.
    """

    topic: str
    text: str
    source: str = ""
    bad: bool = False


# Results files that add findings when they are among the report's inputs: regular expression on the path
# relative to the output directory -> function(frame, match, path) returning a list of Finding. A chapter adds a
# finding by writing its file and registering a reader with @finding_reader, with the contract of the file.
FINDING_READERS = {}
#: regular expression (as in FINDING_READERS) -> the contract its files are read against (read_results_table)
FINDING_CONTRACTS = {}


def finding_reader(pattern: str, **contract: object) -> Callable[[Callable], Callable]:
    """Register ``function(frame, match, path) -> list of Finding`` for the results files matching ``pattern``.

    ``contract`` (``columns``, ``finite``, ``complete``, ``design_rows``) is what every such file must hold: it is
    read through :func:`qsusp.io.read_results_table`, so a damaged one stops the report naming the file.

    Parameters
    ----------
    pattern : str
        A regular expression searched in a results file's path (relative to the outdir); its groups reach the
        function as ``match``.
    **contract
        Keyword arguments of :func:`qsusp.io.read_results_table`.

    Returns
    -------
    callable
        A decorator that registers the function in :data:`FINDING_READERS` and returns it unchanged.
    """
    def register(function):
        FINDING_READERS[re.compile(pattern)] = function
        FINDING_CONTRACTS[re.compile(pattern)] = contract
        return function
    return register


def _pct(value):
    return f"{value:+.1f} %"


@finding_reader(r"(?:^|/)tables/table_(?P<table>\w+?)_best\.csv$", columns=["targets_met", "rcp_gain_pct"],
                complete=["targets_met"], finite=["rcp_gain_pct"])  # (its rows: as a table of the best section)
def _best_design_findings(frame, match, path):
    """Own best designs of one thesis table: rows meeting their targets and beating the published RCP."""
    name = "Table " + match.group("table").replace("_", ".")
    line, = best_design_lines({name: frame})
    text = f"{name}: the best designs meet their targets in {line.met} of {line.rows} rows"
    if line.beat:
        row = f", row {line.largest_gain_row}" if line.largest_gain_row else ""
        text += (f"; {line.beat} of them beat the published RCP, by {line.beat_mean_pct:.1f} % on average "
                 f"(at most {line.largest_gain_pct:.1f} %{row})")
    else:
        text += "; none beats the published RCP"
    if line.met:
        text += f"; mean RCP gain over the rows meeting their targets {line.mean_gain_pct:.1f} %"
    return [Finding("Best designs", text + ".", path, bad=not line.beat)]


@finding_reader(r"(?:^|/)tables/envelope\.csv$", complete=["system", "road", "comfort"], finite=["speed_ms"])
def _envelope_findings(frame, match, path):
    """The operating envelope: how many cases, the comfort verdicts, the worst tyre load and travel."""
    cases = (f"{len(frame)} cases ({frame['system'].nunique()} systems, {frame['road'].nunique()} roads, "
             f"{frame['speed_ms'].nunique()} speeds)")
    verdicts = frame["comfort"].astype(str).value_counts()
    text = f"Envelope: {cases}; comfort " + ", ".join(f"{v}: {n}" for v, n in verdicts.items())
    for column, what, fmt in (("dtl_ratio", "largest DTL ratio", "{:.3g}"), ("p_travel", "largest travel probability",
                                                                              "{:.3g}")):
        if column in frame.columns and frame[column].notna().any():
            worst = frame.loc[frame[column].idxmax()]
            text += (f"; {what} {fmt.format(worst[column])} ({worst['system']}, {worst['road']}, "
                     f"{format_number(worst['speed_ms'])} m/s)")
    if "contact_ok" in frame.columns:  # rows where the tyre leaves the road: the linear models do not hold there
        lost = int((~_holds(frame["contact_ok"])).sum())
        text += f"; the tyre loses contact in {lost} of {len(frame)} cases"
    return [Finding("Envelope", text + ".", path)]


_ABBREVIATIONS = ("Fig", "Figs", "eq", "eqs", "Eq", "e.g", "i.e", "vs", "approx", "No", "cf", "al", "r.m.s", "m.p.h")


def _first_sentence(text, limit=260):
    """The first sentence of an erratum (HTML kept); past ``limit`` characters the plain text is cut at a word."""
    end = len(text)
    for match in re.finditer(r"[.;](?=\s+[A-Z(<'\"])", text):
        before = re.search(r"(&?[\w.#]+)$", text[:match.start()])
        if before and (before.group(1) in _ABBREVIATIONS or before.group(1).startswith("&")):
            continue  # an abbreviation, or the ';' of an HTML entity
        end = match.start() + 1
        break
    sentence = text[:end].strip()
    if len(re.sub(r"<[^>]+>", "", sentence)) > limit:
        plain = re.sub(r"<[^>]+>", "", sentence)
        sentence = plain[:limit].rsplit(" ", 1)[0] + " &hellip;"
    return sentence


def _claim_margin(evidence):
    """'the deciding number, holds if ...' from a claims table's evidence text."""
    match = re.search(r"value = (?P<what>[^;]+?); holds if (?P<rule>.+?)(?: \(left out|$)", str(evidence))
    if match:
        return match.group("what"), match.group("rule")
    match = re.search(r"holds if (?P<rule>.+?)(?: \(left out|$)", str(evidence))
    return ("value", match.group("rule")) if match else (None, None)


def build_findings(sections: list[dict], files: Sequence[str | Path] = (),
                   outdir: str | Path | None = None) -> list[Finding]:
    """The findings page: what the reproduction found, every number read from results files.

    Parameters
    ----------
    sections : list of dict
        As returned by :func:`load_section` (their compared tables, errata and claims tables).
    files : sequence of path, optional
        The report's input files; each one a reader of :data:`FINDING_READERS` matches adds its findings
        (read from ``outdir``).
    outdir : path, optional
        The output directory the relative paths are under (default: paths as given).

    Returns
    -------
    list of Finding
        Tables reproduced and the worst deviations, the claims that do not hold and by how much, one line per
        erratum, then the findings of the matched files, in that order.
    """
    from .io import read_results_table

    sections = sorted(sections, key=lambda s: s.get("order", 0))
    findings = []
    tables = [(s["title"], t) for s in sections for t in s["tables"] if t.compared]
    if tables:
        forward = [t for _, t in tables if not is_method_rerun(t)]
        exact = sum(t.within == t.cells for t in forward)
        within, cells = sum(t.within for t in forward), sum(t.cells for t in forward)
        explained = sum(t.explained for t in forward)
        findings.append(Finding("Tables reproduced", (
            f"{len(forward)} tables compared with the thesis: {exact} entirely within tolerance; {within} of {cells} "
            f"compared cells ({100 * within / cells:.1f} %) within tolerance, {explained} explained by an erratum, "
            f"{cells - within - explained} unexplained." if cells else
            f"{len(forward)} tables compared."), "summary"))
        reruns = [t for _, t in tables if is_method_rerun(t)]
        rerun_cells = sum(t.cells for t in reruns)
        if rerun_cells:  # the thesis's method run again, reported apart from the published designs' reproduction
            rerun_within = sum(t.within for t in reruns)
            findings.append(Finding("Tables reproduced", (
                f"Thesis-method reruns (own designs), apart: {len(reruns)} tables, {rerun_within} of {rerun_cells} "
                f"compared cells ({100 * rerun_within / rerun_cells:.1f} %) within tolerance."), "summary"))
        off = sorted((t for _, t in tables if t.within < t.cells), key=lambda t: (t.within - t.cells, -t.worst))
        for t in off:
            why = (f" ({t.explained} explained by " + ", ".join(f"<a href=\"#{e}\">{e}</a>" for e in t.errata) + ")"
                   if t.explained else "")
            findings.append(Finding("Tables reproduced", (
                f"<a href=\"#{t.name.replace(' ', '-')}\">{t.name}</a>: {t.cells - t.within} of {t.cells} cells beyond "
                f"tolerance{why}, worst deviation {t.worst_label}."), t.file, bad=t.unexplained > 0))
    for s in sections:
        for name, frame in s.get("frames", {}).items():
            if "holds" not in frame.columns:
                continue
            holds = _holds(frame["holds"])
            spec = next((t for t in s.get("tables", []) if t.name == name), None)
            findings.append(Finding("Claims", f"{name}: {int(holds.sum())} of {len(frame)} claims hold.",
                                    spec.file if spec else name))
            for _, row in frame[~holds].iterrows():
                what, rule = _claim_margin(row.get("evidence", ""))
                text = f"Does not hold: {str(row['claim']).rstrip('.')}"
                if what is not None:
                    text += f" ({what} = {format_number(row['value'])}; holds if {rule})."
                elif "value" in frame.columns:
                    text += f" (value {format_number(row['value'])})."
                findings.append(Finding("Claims", text, spec.file if spec else name, bad=True))
    for s in sections:
        for erratum in s.get("errata", []) or []:
            findings.append(Finding("Errata", _first_sentence(str(erratum)),
                                    f"report/sections/{s['key']}.yaml" if "key" in s else s["title"]))
    root = Path(outdir) if outdir is not None else None
    relative = {}
    for path in sorted({str(p) for p in files}):
        inside = root is not None and Path(path).is_relative_to(root)
        relative[str(Path(path).relative_to(root)) if inside else path] = path
    for pattern, reader in FINDING_READERS.items():  # in the order the readers were registered
        for name, path in relative.items():
            match = pattern.search(name)
            if match:
                contract = FINDING_CONTRACTS[pattern]
                findings.extend(reader(read_results_table(path, **contract), match, name))
    return findings


@dataclass
class BestDesignLine:
    """Summary of one best-designs table: rows met and at least as good as the published row, mean improvement.

    ``beat`` counts the rows met and strictly better than published, ``beat_mean_pct`` is their mean gain, and
    ``largest_gain_pct`` / ``largest_gain_row`` the largest gain among them (NaN / "" when there is none).
    ``judged`` counts the rows judged against the published law as evaluated here (a ``dominates_published``
    column), ``dominating`` those whose best design dominates it.
    """

    name: str
    rows: int
    met: int
    as_good: int
    beat_1pct: int
    mean_gain_pct: float
    on_bound: int
    beat: int = 0
    beat_mean_pct: float = float("nan")
    largest_gain_pct: float = float("nan")
    largest_gain_row: str = ""
    judged: int = 0
    dominating: int = 0


def best_design_lines(frames):
    """A :class:`BestDesignLine` per best-designs table among ``frames`` (name -> DataFrame).

    A best-designs table is one with ``targets_met`` and ``rcp_gain_pct`` (= (published - best)
    / published x 100); a row counts as at least as good when it meets its targets and its gain
    is not negative. The mean improvement is over the rows that meet their targets.
    """
    lines = []
    for name, frame in frames.items():
        if not {"targets_met", "rcp_gain_pct"} <= set(frame.columns):
            continue
        met = _holds(frame["targets_met"])
        gain = frame["rcp_gain_pct"].where(met)
        bound = frame["on_bound"].fillna("").astype(str).str.strip() if "on_bound" in frame.columns else None
        beat = gain[gain > 0]
        top = frame.loc[beat.idxmax()] if len(beat) else None
        row = "".join(str(top[c]) for c in ("group", "no") if c in frame.columns) if top is not None else ""
        judged = "dominates_published" in frame.columns
        lines.append(BestDesignLine(name, len(frame), int(met.sum()), int((gain >= 0).sum()), int((gain > 1).sum()),
                                    float(gain.mean()) if met.any() else float("nan"),
                                    int((bound != "").sum()) if bound is not None else 0, len(beat),
                                    float(beat.mean()) if len(beat) else float("nan"),
                                    float(beat.max()) if len(beat) else float("nan"), row,
                                    len(frame) if judged else 0,
                                    int(_holds(frame["dominates_published"]).sum()) if judged else 0))
    return lines


def erratum_labels(sections: list[dict]) -> dict:
    """The errata's short labels by anchor, ``E1``, ``E2``, ... in the order the report lists them.

    Parameters
    ----------
    sections : list of dict
        As returned by :func:`load_section` (their ``errata`` as :class:`Erratum`).

    Returns
    -------
    dict
        Anchor -> label.
    """
    sections = sorted(sections, key=lambda s: s.get("order", 0))
    anchors = [getattr(e, "id", None) for s in sections for e in s.get("errata", []) or []]
    return {anchor: f"E{n}" for n, anchor in enumerate(anchors, start=1) if anchor}


def is_method_rerun(table):
    """True for a compared table of the thesis's method rerun ("own designs": designs found again by the thesis's
    search), as against the forward reproduction of the published designs: named "(own designs)", or marked
    ``rerun: true`` in its section file."""
    return table.rerun or "(own designs)" in table.name


def build_report(sections: list[dict], template_path: str | Path, stylesheet_path: str | Path,
                 extra: dict | None = None, findings: list[Finding] | None = None,
                 part: str | Sequence[str] | None = None,
                 figure_prefix: str = "..") -> str:
    """Render the report HTML, or one part of it for the PDF rendered per part.

    Parameters
    ----------
    sections : list of dict
        As returned by :func:`load_section`.
    template_path, stylesheet_path : path
    extra : dict, optional
        Further template variables (provenance and so on).
    findings : list of Finding, optional
        The findings page (default: :func:`build_findings` of the sections alone).
    part : str or sequence of str, optional
        None for the whole report; ``"front"`` for everything but the chapters (title page, summary, findings,
        errata, provenance); a section's key, or several, for those chapters alone, in the report's order (the same
        document head and stylesheet, so their pages are laid out as in the whole report).
    figure_prefix : str
        The results folder relative to the HTML file (figures are ``<prefix>/figures/...``): ``..`` for
        ``<outdir>/report/report.html``.

    Returns
    -------
    str
        HTML.
    """
    import jinja2

    sections = sorted(sections, key=lambda s: s.get("order", 0))
    keys = None if part is None else [part] if isinstance(part, str) else list(part)
    if part != "front" and keys is not None:
        missing = [key for key in keys if key not in [s["key"] for s in sections]]
        if missing or not keys:
            raise ValueError(f"no section {missing or keys!r} among {[s['key'] for s in sections]}")
    shown_sections = [s for s in sections if keys is None or s["key"] in keys]
    compared = [(s["title"], t) for s in sections for t in s["tables"] if t.compared]
    # the forward reproduction (published designs recomputed) apart from the thesis-method reruns (own designs)
    summary = [(c, t) for c, t in compared if not is_method_rerun(t)]
    reruns = [(c, t) for c, t in compared if is_method_rerun(t)]
    errata = [(s["title"], e) for s in sections for e in s.get("errata", []) or []]
    labels = erratum_labels(sections)
    claims = [(s["title"], name, int(_holds(frame["holds"]).sum()), len(frame))
              for s in sections for name, frame in s.get("frames", {}).items() if "holds" in frame.columns]
    grouped = {}
    for finding in (build_findings(sections) if findings is None else findings):
        grouped.setdefault(finding.topic, []).append(finding)
    # the best designs of the thesis's design rows (table_<t>_best.csv), against their published laws; the new system
    # types' best designs (inerter_best.csv, preview_best.csv) have no published law and are reported in their chapter
    best = [(s["title"], line) for s in sections for line in best_design_lines(
        {t.name: s["frames"][t.name] for t in s["tables"]
         if Path(t.file).name.startswith("table_") and t.file.endswith("_best.csv")})]
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(Path(template_path).parent)),
                             autoescape=False, undefined=jinja2.StrictUndefined)
    template = env.get_template(Path(template_path).name)
    return template.render(sections=sections, summary=summary, reruns=reruns, errata=errata, claims=claims, best=best,
                           erratum_labels=labels,
                           findings=list(grouped.items()),
                           figure_prefix=str(figure_prefix), fmt=format_number, front=part in (None, "front"),
                           shown_sections=shown_sections,
                           stylesheet=Path(stylesheet_path).read_text(), **(extra or {}))


def write_pdf(html_path: str | Path, pdf_path: str | Path) -> int:
    """Render the report HTML to PDF with WeasyPrint (figures resolve relative to the HTML file).

    Parameters
    ----------
    html_path : str or Path
        The report's HTML.
    pdf_path : str or Path
        The PDF written (atomically).

    Returns
    -------
    int
        Number of pages.
    """
    import weasyprint

    from .io import atomic_path  # (qsusp.io imports pandas; the Snakefile reads section files through this module)

    html_path = Path(html_path)
    document = weasyprint.HTML(filename=str(html_path), base_url=str(html_path.parent)).render()
    with atomic_path(pdf_path) as temporary:  # no reader sees a half-written PDF
        _write_document(document, temporary, _identifier(html_path))
    return len(document.pages)


# The PDF rendered in parts. Every chapter starts a page (`.chapter { break-before: page }` in report/style.css), so
# a few chapters' pages are rendered without the rest, as soon as their results exist (rule report_part), and laid
# out exactly as in the whole report; the merge (rule report_pdf) renders only the front matter, puts the pages in
# the report's order and redoes what needs the whole document: the page footers, the contents' page numbers, the
# links and named destinations between parts, the outline.

#: WeasyPrint lays pages out in CSS pixels (96 per inch) and writes PDF points (72 per inch)
PX_TO_PT = 0.75
#: every piece is rendered without its footer: the merge stamps "page N of M" with the global numbers
_NO_FOOTER_CSS = "@page { @bottom-center { content: none !important } }"
#: the front matter as two pieces: the title page (its contents list needs every other page's number) and the rest
_TITLE_PAGE_ONLY_CSS = "body > :not(.title-page) { display: none !important }"
_WITHOUT_TITLE_PAGE_CSS = "body > .title-page { display: none !important }"
#: the id of the first front-matter section that follows the chapters in report/templates/report.html.j2 (it starts
#: a page): the front matter's pages from its page on go after the chapters
FRONT_TAIL_ANCHOR = "errata"
#: name of the footer's form XObject in each page's resources
_FOOTER_XOBJECT = "/qsuspFooter"


def _page_size(page):
    """[width, height] of a rendered WeasyPrint page in PDF points."""
    return [page.width * PX_TO_PT, page.height * PX_TO_PT]


def _identifier(path):
    """The PDF identifier of a document made from ``path``: the file's hash (the same input, the same bytes)."""
    import hashlib

    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:32].encode()


def _fixed_epoch():
    """The PDF's date: SOURCE_DATE_EPOCH (the reproducible-builds convention) or 1970-01-01, as a datetime."""
    import datetime
    import os

    return datetime.datetime.fromtimestamp(int(os.environ.get("SOURCE_DATE_EPOCH", "0")), datetime.timezone.utc)


def _is_link_leaving_a_piece(record):
    """False for WeasyPrint's error on a link whose anchor is not in the document: a piece's links to other pieces
    (the merge re-creates them, and warns about any target the whole report lacks)."""
    return not str(record.msg).startswith("No anchor #")


def _write_document(document, target, identifier, piece=False):
    """Write a rendered WeasyPrint document byte-identically from the same input.

    Fixed dates (:func:`_fixed_epoch`) in the PDF's metadata and in the embedded font subsets (fontTools stamps them
    with the clock unless SOURCE_DATE_EPOCH is set), and the given identifier.

    Parameters
    ----------
    document : weasyprint.Document
    target : path or binary file object
    identifier : bytes
    piece : bool
        A piece of the report for the merge (:func:`write_pdf_part`, :func:`merge_pdf_parts`): its links to other
        pieces are not errors.
    """
    import logging
    import os

    epoch = _fixed_epoch()
    document.metadata.created = document.metadata.modified = epoch.strftime("%Y-%m-%dT%H:%M:%SZ")
    previous = os.environ.get("SOURCE_DATE_EPOCH")
    os.environ["SOURCE_DATE_EPOCH"] = str(int(epoch.timestamp()))
    weasyprint_log = logging.getLogger("weasyprint")
    if piece:
        weasyprint_log.addFilter(_is_link_leaving_a_piece)
    try:
        document.write_pdf(target if hasattr(target, "write") else str(target), pdf_identifier=identifier)
    finally:
        weasyprint_log.removeFilter(_is_link_leaving_a_piece)
        if previous is None:
            del os.environ["SOURCE_DATE_EPOCH"]


def pdf_layout(document) -> dict:
    """Where a rendered document's anchors, links leaving it and bookmarks are, in PDF points.

    Parameters
    ----------
    document : weasyprint.Document

    Returns
    -------
    dict
        ``pages``: [width, height] of each page; ``anchors``: name -> [page, x, y] (the first of a name, as
        WeasyPrint resolves them); ``links``: [page, target, [x1, y1, x2, y2]] of each internal link whose target
        is not in the document (WeasyPrint drops those; the merge re-creates them); ``bookmarks``:
        [level, label, page, x, y, state] in document order. Pages count from 0, points from the bottom left.
    """
    pages, anchors, links, bookmarks = [], {}, [], []
    for index, page in enumerate(document.pages):
        size = _page_size(page)

        def point(x, y):
            return [x * PX_TO_PT, size[1] - y * PX_TO_PT]

        pages.append(size)
        for name, (x, y, *_) in page.anchors.items():
            anchors.setdefault(name, [index, *point(x, y)])
        links += [[index, target, point(*rectangle[:2]) + point(*rectangle[2:])]
                  for kind, target, rectangle, _ in page.links if kind == "internal"]
        bookmarks += [[level, label, index, *point(x, y), state] for level, label, (x, y), state in page.bookmarks]
    return {"pages": pages, "anchors": anchors, "links": [link for link in links if link[1] not in anchors],
            "bookmarks": bookmarks}


def _render_piece(html, base_url, *css, font_config=None):
    """Lay out an HTML text with WeasyPrint, without page footers, with further user stylesheets ``css`` (pieces
    laid out with one ``font_config`` can be written as one document, with one subset of each font)."""
    import weasyprint

    stylesheets = [weasyprint.CSS(string=text, font_config=font_config) for text in (_NO_FOOTER_CSS, *css)]
    return weasyprint.HTML(string=html, base_url=str(base_url)).render(stylesheets=stylesheets,
                                                                       font_config=font_config)


def write_pdf_part(html_path: str | Path, pdf_path: str | Path, layout_path: str | Path,
                   chapters: Sequence[tuple[str, float]], extra: dict | None = None) -> int:
    """Render one part of the report (one or more chapters, from ``build_report(..., part=keys)``) for the merge.

    Parameters
    ----------
    html_path : str or Path
        The part's HTML (figures resolve relative to it).
    pdf_path : str or Path
        The part's PDF, without page footers (written atomically).
    layout_path : str or Path
        Its :func:`pdf_layout` as JSON (written atomically), with ``chapters`` (each chapter's key, order, first
        page and end page in the part) and ``extra`` added.
    chapters : sequence of (str, float)
        The part's chapters: each section's key (the id of its first element, where its first page starts) and its
        order in the report.
    extra : dict, optional
        Further entries of the layout file (the part's name).

    Returns
    -------
    int
        Number of pages.
    """
    from .io import atomic_path, write_json

    html_path = Path(html_path)
    document = _render_piece(html_path.read_text(), html_path.parent)
    layout = pdf_layout(document)
    layout = {**layout, "chapters": _chapter_pages(layout, chapters, html_path), **(extra or {})}
    with atomic_path(pdf_path) as temporary:
        _write_document(document, temporary, _identifier(html_path), piece=True)
    write_json(layout, layout_path)
    return len(document.pages)


def _chapter_pages(layout, chapters, source):
    """[key, order, first page, end page] of each chapter of a part, in the report's order: a chapter runs from its
    anchor's page (every chapter starts a page) to the next chapter's."""
    chapters = sorted(chapters, key=lambda chapter: chapter[1])
    missing = [key for key, _ in chapters if key not in layout["anchors"]]
    if missing:
        raise ValueError(f"{source}: no chapter anchor #{', #'.join(missing)} in the part")
    firsts = [layout["anchors"][key][0] for key, _ in chapters]
    if firsts != sorted(firsts) or (firsts and firsts[0] != 0):
        raise ValueError(f"{source}: the chapters do not start the part in the report's order (pages {firsts})")
    ends = firsts[1:] + [len(layout["pages"])]
    return [[key, order, first, end] for (key, order), first, end in zip(chapters, firsts, ends)]


def _css_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _contents_css(anchors):
    """The contents list's page numbers as CSS: report/style.css's ``.toc a::after`` rule (a leader and the
    ``target-counter`` of the link's target) with each target's global page number written out."""
    return "\n".join(f'.toc a[href={_css_string("#" + name)}]::after {{ content: leader(".") "{page + 1}" !important }}'
                     for name, (page, _, _) in anchors.items())


def _footer_pages(stylesheet, sizes, font_config):
    """Blank pages of the given sizes carrying only report/style.css's page footers, numbered 1 to len(sizes)."""
    import weasyprint

    pages = "".join(f'<div class="{"landscape" if width > height else ""}" style="height: 1px;'
                    f'{" break-before: page;" if index else ""}"></div>' for index, (width, height) in enumerate(sizes))
    document = weasyprint.HTML(string=f"<!DOCTYPE html><html><head><style>{stylesheet}</style></head>"
                                      f"<body>{pages}</body></html>").render(font_config=font_config)
    rendered = [_page_size(page) for page in document.pages]
    if len(rendered) != len(sizes) or not np.allclose(rendered, sizes, atol=0.01):
        raise ValueError(f"the footer pages ({len(rendered)}) do not have the report's page sizes ({len(sizes)})")
    return document.pages


def _stamp(writer, page, footer_page, wrap):
    """Draw ``footer_page`` over ``page`` as a form XObject, the page's own drawing wrapped in q/Q (WeasyPrint's
    page content starts by changing the coordinate system without saving the graphics state)."""
    from pypdf.generic import ArrayObject, DecodedStreamObject, DictionaryObject, FloatObject, NameObject

    form = DecodedStreamObject()
    form.set_data(footer_page.get_contents().get_data())
    form = form.flate_encode()
    form.update({NameObject("/Type"): NameObject("/XObject"), NameObject("/Subtype"): NameObject("/Form"),
                 NameObject("/BBox"): ArrayObject(FloatObject(v) for v in footer_page.mediabox),
                 NameObject("/Resources"): footer_page["/Resources"].get_object().clone(writer)})
    resources = DictionaryObject(page["/Resources"].get_object())  # pages of a piece share one: copied
    xobjects = DictionaryObject(resources.get("/XObject", DictionaryObject()).get_object())
    xobjects[NameObject(_FOOTER_XOBJECT)] = writer._add_object(form)
    resources[NameObject("/XObject")] = xobjects
    page[NameObject("/Resources")] = resources
    contents = page["/Contents"]
    contents = list(contents.get_object()) if isinstance(contents.get_object(), ArrayObject) else [contents]
    page[NameObject("/Contents")] = ArrayObject([wrap[0], *contents, wrap[1]])


def _global_pages(segments, layouts):
    """Each (piece, page)'s page in the merged document, and every anchor's global [page, x, y] (the first of a name
    in the document's order wins, as in WeasyPrint)."""
    offsets = {}
    for piece, first, end in segments:
        for page in range(first, end):
            offsets[piece, page] = len(offsets)
    anchors = {}
    for piece, first, end in segments:
        for name, (page, x, y) in sorted(layouts[piece]["anchors"].items(), key=lambda item: item[1][0]):
            if first <= page < end:
                anchors.setdefault(name, [offsets[piece, page], x, y])
    return offsets, anchors


def merge_pdf_parts(front_html: str | Path, parts: Sequence[tuple[str | Path, dict]], stylesheet_path: str | Path,
                    pdf_path: str | Path, identifier_path: str | Path) -> int:
    """The report's PDF from its front matter and its chapters' parts.

    Renders the front matter (``build_report(..., part="front")``: title page, summary, findings, errata,
    provenance), puts the pages in the report's order (title page, summary and findings, the parts, errata and
    provenance) and makes what needs the whole document: the footer "page N of M" on every page but the first
    (report/style.css's ``@page`` rules, rendered on blank pages and drawn over the merged ones), the contents'
    page numbers (the title page is rendered last, with them written out), the named destinations of every anchor
    and the links between pieces (WeasyPrint's links within a piece name their destination, resolved in the merged
    document), the outline. Byte-identical for identical inputs.

    Parameters
    ----------
    front_html : str or Path
        The front matter's HTML.
    parts : sequence of (path, dict)
        Each part's PDF and its layout (:func:`write_pdf_part`), in any order: the chapters are put in the
        report's order by their layouts' ``chapters``.
    stylesheet_path : str or Path
        report/style.css (its page footer).
    pdf_path : str or Path
        The PDF written (atomically).
    identifier_path : str or Path
        The file whose hash is the PDF's identifier (the whole report's HTML, as :func:`write_pdf` has it).

    Returns
    -------
    int
        Number of pages.
    """
    import io
    import logging

    from pypdf import PdfReader, PdfWriter
    from pypdf.generic import (ArrayObject, ByteStringObject, DecodedStreamObject, DictionaryObject, Fit,
                               FloatObject, NameObject, NumberObject, TextStringObject)

    from weasyprint.text.fonts import FontConfiguration

    from .io import atomic_path

    log = logging.getLogger("qsusp.report")
    # a missing or broken part stops the merge before anything is rendered
    readers = {k: PdfReader(Path(path)) for k, (path, _) in enumerate(parts, start=1)}
    front_html = Path(front_html)
    html = front_html.read_text()
    font_config = FontConfiguration()
    rest = _render_piece(html, front_html.parent, _WITHOUT_TITLE_PAGE_CSS, font_config=font_config)
    rest_layout = pdf_layout(rest)
    if FRONT_TAIL_ANCHOR not in rest_layout["anchors"]:
        raise ValueError(f"{front_html}: no #{FRONT_TAIL_ANCHOR}, where the front matter continues after the chapters")
    split = rest_layout["anchors"][FRONT_TAIL_ANCHOR][0]
    n_rest = len(rest.pages)
    # every chapter's pages, from whichever part rendered it, in the report's order
    chapters = [(k, first, end) for _, k, first, end in sorted(
        (order, k, first, end) for k, (_, layout) in enumerate(parts, start=1)
        for _, order, first, end in layout["chapters"])]
    title_pages = 1
    for _ in range(4):  # the title page's own length moves every number; it is laid out until it stays the same
        # the front matter is written as one document (title page, the rest, the footers): piece 0, with the pages
        # of the title page first; the parts are pieces 1, 2, ...
        segments = [(0, 0, title_pages), (0, title_pages, title_pages + split), *chapters,
                    (0, title_pages + split, title_pages + n_rest)]
        layouts = {0: {**rest_layout, "anchors": {name: [page + title_pages, x, y] for name, (page, x, y)
                                                  in rest_layout["anchors"].items()}},
                   **{k: layout for k, (_, layout) in enumerate(parts, start=1)}}
        offsets, anchors = _global_pages(segments, layouts)
        title = _render_piece(html, front_html.parent, _TITLE_PAGE_ONLY_CSS, _contents_css(anchors),
                              font_config=font_config)
        if len(title.pages) == title_pages:
            break
        title_pages = len(title.pages)
    else:
        raise ValueError(f"{front_html}: the title page's length does not settle")
    sizes = [_page_size(page) for page in title.pages + rest.pages]
    sizes = [sizes[page] if piece == 0 else layouts[piece]["pages"][page]
             for piece, first, end in segments for page in range(first, end)]
    footer_pages = _footer_pages(Path(stylesheet_path).read_text(), sizes, font_config)
    front = rest.copy([*title.pages, *rest.pages, *footer_pages])
    layouts[0] = pdf_layout(front)
    offsets, anchors = _global_pages(segments, layouts)
    written = io.BytesIO()
    _write_document(front, written, b"front", piece=True)
    readers[0] = PdfReader(written)
    first_footer = title_pages + n_rest

    writer = PdfWriter()
    writer.pdf_header = readers[0].pdf_header
    pages = [writer.add_page(readers[piece].pages[page]) for piece, first, end in segments for page in range(first, end)]
    wrap = []
    for data in (b"q\n", b"Q\nq " + _FOOTER_XOBJECT.encode() + b" Do Q\n"):
        stream = DecodedStreamObject()
        stream.set_data(data)
        wrap.append(writer._add_object(stream))
    for index, page in enumerate(pages):
        _stamp(writer, page, readers[0].pages[first_footer + index], wrap)
    for name in sorted(anchors):
        page, x, y = anchors[name]
        writer.add_named_destination_array(TextStringObject(name), ArrayObject(
            [pages[page].indirect_reference, NameObject("/XYZ"), FloatObject(x), FloatObject(y), NumberObject(0)]))
    for piece, first, end in segments:
        for page, target, rectangle in layouts[piece]["links"]:
            if not first <= page < end:
                continue
            if target not in anchors:
                log.warning("no anchor #%s for an internal link", target)  # as WeasyPrint: the link is dropped
                continue
            annotation = DictionaryObject({
                NameObject("/Type"): NameObject("/Annot"), NameObject("/Subtype"): NameObject("/Link"),
                NameObject("/Rect"): ArrayObject(FloatObject(v) for v in rectangle),
                NameObject("/BS"): DictionaryObject({NameObject("/W"): NumberObject(0)}),
                NameObject("/Dest"): TextStringObject(target)})
            page_object = pages[offsets[piece, page]]
            if "/Annots" not in page_object:
                page_object[NameObject("/Annots")] = ArrayObject()
            page_object["/Annots"].get_object().append(writer._add_object(annotation))
    # the outline: each bookmark under the last one of a lower level before it (WeasyPrint's tree of h1-h6)
    parents = [(0, None)]
    for piece, first, end in segments:
        for level, label, page, x, y, state in layouts[piece]["bookmarks"]:
            if not first <= page < end:
                continue
            while parents[-1][0] >= level:
                parents.pop()
            item = writer.add_outline_item(title=label, page_number=offsets[piece, page], parent=parents[-1][1],
                                           fit=Fit.xyz(x, y, 0), is_open=state != "closed")
            parents.append((level, item))
    info = readers[0].metadata or {}
    stamp = _fixed_epoch().strftime("D:%Y%m%d%H%M%SZ")
    writer.add_metadata({"/Title": info.get("/Title", ""), "/Producer": f"{info.get('/Producer', '')} and pypdf",
                         "/CreationDate": stamp, "/ModDate": stamp})
    lang = readers[0].trailer["/Root"].get("/Lang")
    if lang is not None:
        writer._root_object[NameObject("/Lang")] = TextStringObject(lang)
    identifier = ByteStringObject(_identifier(identifier_path))
    writer._file_identifiers = ArrayObject([identifier, identifier])  # (pypdf's own are random)
    with atomic_path(pdf_path) as temporary:  # no reader sees a half-written PDF
        writer.write(temporary)
    return len(pages)
