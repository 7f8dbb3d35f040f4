"""Assemble the reproduction report from result files and per-chapter section specifications.

Each chapter's ``report/sections/<chapter>.yaml`` names its tables, figures and
errata; this module reads only those result files (it never recomputes), sets
each reproduced value beside the published one with its deviation, and renders
one HTML document with Jinja2. (pandas and Jinja2 are imported where used: the Snakefile
reads the section files through :func:`read_section_spec` at parse time.)
"""

import json
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

__all__ = ["ComparedTable", "compare_table", "read_section_spec", "load_section", "build_report", "write_pdf",
           "format_number", "format_scientific"]


def format_number(value):
    """Compact display of a table value (4 significant figures, integers for large magnitudes)."""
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


def compare_table(frame, spec):
    """Lay out one table: key columns, then reproduced / thesis / deviation per compared column.

    Parameters
    ----------
    frame : DataFrame
        The result file, holding ``c`` and ``c_thesis`` for every compared column ``c``.
    spec : dict
        The table's entry of a section file (``name``, ``file``, ``key``, ``compare``, ``show``,
        optionally ``max_rows`` to show only the first rows).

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
    table = ComparedTable(spec["name"], spec.get("caption", ""), spec["file"], header, [], compared=bool(compare))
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


def read_section_spec(path):
    """The parsed section file alone (no result files read); ``no`` stays a column name, not False."""
    return yaml.load(Path(path).read_text(), Loader=_SectionLoader)


def format_scientific(value):
    """HTML of a number in scientific notation, as the method texts print road constants: 3.14&times;10<sup>-6</sup>."""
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


def load_section(path, outdir, config=None):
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
        ``data`` (name -> parsed JSON) and rendered ``method`` HTML.
    """
    import pandas as pd

    spec = read_section_spec(path)
    outdir = Path(outdir)
    frames = {t["name"]: pd.read_csv(outdir / t["file"]) for t in spec.get("tables", [])}
    data = {d["name"]: json.loads((outdir / d["file"]).read_text()) for d in spec.get("data", [])}
    tables = [compare_table(frames[t["name"]], t) for t in spec.get("tables", [])]
    try:
        method = _method_environment().from_string(spec.get("method", "")).render(
            tables=frames, data=data, np=np, config=config or {}, run=_run_values(config))
    except Exception as error:  # a template error names the section whose method text failed
        raise ValueError(f"{path}: the method text does not render: {type(error).__name__}: {error}") from error
    for figure in spec.get("figures", []):
        if not (outdir / figure["file"]).exists():
            raise FileNotFoundError(f"{path}: figure {figure['file']} is not in {outdir}")
    return {**spec, "key": Path(path).stem, "method": method, "tables": tables, "frames": frames, "data": data}


def build_report(sections, template_path, stylesheet_path, extra=None):
    """Render the report HTML.

    Parameters
    ----------
    sections : list of dict
        As returned by :func:`load_section`.
    template_path, stylesheet_path : path
    extra : dict, optional
        Further template variables (provenance and so on).

    Returns
    -------
    str
        HTML.
    """
    import jinja2

    sections = sorted(sections, key=lambda s: s.get("order", 0))
    # result paths are relative to outdir and the report sits in <outdir>/report
    prefix = Path("..")
    summary = [(s["title"], t) for s in sections for t in s["tables"] if t.compared]
    errata = [(s["title"], e) for s in sections for e in s.get("errata", []) or []]
    claims = [(s["title"], name, int(_holds(frame["holds"]).sum()), len(frame))
              for s in sections for name, frame in s.get("frames", {}).items() if "holds" in frame.columns]
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(Path(template_path).parent)),
                             autoescape=False, undefined=jinja2.StrictUndefined)
    template = env.get_template(Path(template_path).name)
    return template.render(sections=sections, summary=summary, errata=errata, claims=claims,
                           figure_prefix=str(prefix), fmt=format_number,
                           stylesheet=Path(stylesheet_path).read_text(), **(extra or {}))


def write_pdf(html_path, pdf_path):
    """Render the report HTML to PDF with WeasyPrint (figures resolve relative to the HTML file).

    Returns
    -------
    int
        Number of pages.
    """
    import weasyprint

    html_path = Path(html_path)
    document = weasyprint.HTML(filename=str(html_path), base_url=str(html_path.parent)).render()
    document.write_pdf(str(pdf_path))
    return len(document.pages)
