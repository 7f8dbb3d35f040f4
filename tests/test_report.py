import numpy as np
import pandas as pd
import pytest

from pathlib import Path

import yaml

from conftest import HANG_GUARD_S
from qsusp.report import compare_table, format_number, format_scientific, load_section

ROOT = Path(__file__).resolve().parents[1]


def test_compare_table_marks_cells_beyond_tolerance():
    frame = pd.DataFrame({"group": ["a", "a"], "no": [1, 2], "rcp": [1.0, 1.05], "rcp_thesis": [1.005, 1.0],
                          "pct": [9.0, 7.0], "pct_thesis": [9.2, 9.0]})
    spec = {"name": "Table X", "file": "t.csv", "key": ["group", "no"],
            "compare": {"rcp": 0.01, "pct": {"abs": 0.5}}}
    table = compare_table(frame, spec)
    assert table.header == ["group", "no", "rcp", "rcp (thesis)", "deviation", "pct", "pct (thesis)", "deviation"]
    assert table.cells == 4 and table.within == 2
    classes = [[c["cls"] for c in row if c["cls"] in ("ok", "bad")] for row in table.rows]
    assert classes == [["ok", "ok"], ["bad", "bad"]]
    assert table.worst == pytest.approx(2.0)


def test_missing_thesis_column_is_an_error():
    with pytest.raises(KeyError, match="rcp_thesis"):
        compare_table(pd.DataFrame({"rcp": [1.0]}), {"name": "T", "file": "t.csv", "compare": {"rcp": 0.01}})


def test_format_number():
    assert [format_number(v) for v in (1.23456, 978.4, 30118.2, 3, True)] == ["1.235", "978.4", "30118", "3", "yes"]


def test_section_keeps_a_column_named_no(tmp_path):
    (tmp_path / "tables").mkdir()
    pd.DataFrame({"group": ["a"], "no": [1], "x": [1.0], "x_thesis": [1.0]}).to_csv(tmp_path / "tables/t.csv", index=False)
    section = tmp_path / "s.yaml"
    section.write_text("title: T\nmethod: '<p>{{ tables.T.x[0] }}</p>'\ntables:\n"
                       "  - {name: T, file: tables/t.csv, key: [group, no], compare: {x: 0.01}}\n")
    loaded = load_section(section, tmp_path)
    assert loaded["tables"][0].header[:2] == ["group", "no"]
    assert loaded["method"] == "<p>1.0</p>"


def _tiny_outdir(tmp_path):
    from PIL import Image

    (tmp_path / "tables").mkdir()
    (tmp_path / "figures").mkdir()
    (tmp_path / "report").mkdir()
    pd.DataFrame({"group": ["a", "b"], "no": [1, 1], "rcp": [1.0, 1.2], "rcp_thesis": [1.0, 1.0]}).to_csv(
        tmp_path / "tables/t.csv", index=False)
    pd.DataFrame({"claim": ["active beats passive", "semi-active is free"], "chapter": [8, 8],
                  "evidence": ["Table 8.1", "Table 8.2"], "value": [0.8, 1.1], "holds": [True, False]}).to_csv(
        tmp_path / "tables/claims.csv", index=False)
    Image.new("RGB", (300, 200), "white").save(tmp_path / "figures/fig_9_9.png")
    section = tmp_path / "compare.yaml"
    section.write_text(
        "order: 80\ntitle: 'Chapter 8: Comparison'\nmethod: '<p>m</p>'\ntables:\n"
        "  - {name: Table 8.1, file: tables/t.csv, key: [group, no], compare: {rcp: 0.01}}\n"
        "  - {name: Claims, file: tables/claims.csv, show: [claim, chapter, evidence, value, holds]}\n"
        "figures:\n  - {number: '9.9', file: figures/fig_9_9.png, caption: 'a figure', rule: r, script: s.py}\n"
        "errata:\n  - 'an erratum'\n")
    return section


def test_report_has_summary_claims_errata_and_provenance(tmp_path):
    from pathlib import Path

    from qsusp.provenance import collect
    from qsusp.report import build_report

    root = Path(__file__).resolve().parents[1]
    section = load_section(_tiny_outdir(tmp_path), tmp_path)
    claims = section["tables"][1]
    assert [row[-1]["cls"] for row in claims.rows] == ["yes", "no"]
    assert claims.rows[0][0]["cls"] == "text"
    provenance = collect(tmp_path, {"outdir": str(tmp_path)}, tmp_path / "benchmarks", rules=["r"], generated="T0")
    html = build_report([section], root / "report/templates/report.html.j2", root / "report/style.css",
                        extra={"provenance": provenance, "config_text": "outdir: <x>",
                               "config": {"vehicle": {"body_mass": 250.0, "wheel_mass": 50.0, "tyre_stiffness": 1.2e5},
                                          "road": {"roughness": 3.14e-6, "exponent": 2.5, "speed": 27.5},
                                          "band": {"f_min": 0.25, "f_max": 15.0, "df": 0.25}}})
    # one of two Table 8.1 cells within tolerance (the headline, its row and the total row), one of two claims holds
    assert html.count("1 / 2") == 4 and "1 tables" in html
    assert "<b>Forward reproduction</b> (the published designs recomputed): 1 / 2 cells" in html
    assert "an erratum" in html and "Fig. 9.9" in html and "../figures/fig_9_9.png" in html
    assert provenance.config_hash in html and "outdir: &lt;x&gt;" in html
    assert "numpy" in html and "T0" in html and "U = 27.5 m/s" in html


@pytest.mark.slow
def test_pdf_is_rendered_with_the_figure(tmp_path):
    from pathlib import Path

    from qsusp.report import build_report, write_pdf

    root = Path(__file__).resolve().parents[1]
    section = load_section(_tiny_outdir(tmp_path), tmp_path)
    html_path = tmp_path / "report/report.html"
    html_path.write_text(build_report([section], root / "report/templates/report.html.j2", root / "report/style.css"))
    pages = write_pdf(html_path, tmp_path / "report/report.pdf")
    data = (tmp_path / "report/report.pdf").read_bytes()
    assert data.startswith(b"%PDF") and pages >= 3  # title page, summary, chapter (page breaks in print)
    assert b"/Subtype /Image" in data or b"/Subtype/Image" in data


@pytest.mark.workflow
def test_slurm_profile_plans_every_job(tmp_path):
    """A dry run with the SLURM profile plans the report jobs with the profile's resources."""
    import subprocess
    import sys
    from pathlib import Path

    import yaml

    root = Path(__file__).resolve().parents[1]
    config = yaml.safe_load((root / "config.yaml").read_text())
    config["outdir"] = str(tmp_path / "results")
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(config))
    result = subprocess.run([sys.executable, "-m", "snakemake", "--profile", "workflow/profiles/slurm", "-n",
                             "--nolock", "report", "semiactive", "--configfile", str(tmp_path / "c.yaml")],
                            cwd=root, capture_output=True, text=True, timeout=HANG_GUARD_S)
    text = result.stdout + result.stderr
    assert result.returncode == 0, text[-3000:]
    for rule in ("road_profiles", "passive_map", "report_html", "report_pdf"):
        assert f"rule {rule}:" in text
    assert "benchmark: " in text and "mem_mb=4000" in text  # benchmarks set centrally; report_pdf's resources
    assert "threads: 2" in text  # the semi-active rules' two CPUs are not capped


def test_a_broken_method_text_names_its_section(tmp_path):
    section = tmp_path / "broken.yaml"
    section.write_text("title: T\nmethod: '<p>{{ tables.Missing.x[0] }}</p>'\n")
    with pytest.raises(ValueError, match="broken.yaml: the method text does not render"):
        load_section(section, tmp_path)


def _best_and_envelope(tmp_path):
    pd.DataFrame({"group": ["a", "a", "b"], "no": [1, 2, 1], "rcp": [0.95, 1.10, 0.90], "rcp_thesis": [1.0, 1.0, 1.0],
                  "rcp_gain_pct": [5.0, -10.0, 10.0], "targets_met": [True, True, False]}).to_csv(
        tmp_path / "tables/table_5_1_best.csv", index=False)
    pd.DataFrame({"system": ["passive", "passive", "active", "active"], "road": ["A", "B", "A", "B"],
                  "speed_ms": [20.0, 20.0, 20.0, 20.0], "tuning": ["t"] * 4, "rcp": [1.0, 2.0, 0.8, 1.6],
                  "aw_wk_ms2": [0.5, 1.0, 0.4, 0.8], "comfort": ["fair", "poor", "good", "fair"],
                  "dtl_n": [800.0, 1600.0, 700.0, 1400.0], "dtl_ratio": [0.3, 0.6, 0.25, 0.55],
                  "sws_cm": [2.0, 4.0, 1.8, 3.6], "p_travel": [0.01, 0.2, 0.005, 0.15]}).to_csv(
        tmp_path / "tables/envelope.csv", index=False)
    return [tmp_path / "tables/t.csv", tmp_path / "tables/table_5_1_best.csv", tmp_path / "tables/envelope.csv"]


def test_findings_read_tables_claims_errata_and_dropped_in_files(tmp_path):
    from qsusp.report import build_findings

    section = load_section(_tiny_outdir(tmp_path), tmp_path)
    plain = build_findings([section])
    topics = [f.topic for f in plain]
    assert topics == ["Tables reproduced", "Tables reproduced", "Claims", "Claims", "Errata"]
    assert "1 tables compared with the thesis: 0 entirely within tolerance; 1 of 2 compared cells" in plain[0].text
    assert "1 of 2 cells beyond tolerance, worst deviation +20.00 %" in plain[1].text and plain[1].bad
    assert plain[3].text == "Does not hold: semi-active is free (value 1.1)." and plain[3].bad
    assert plain[4].text == "an erratum" and plain[4].source == "report/sections/compare.yaml"

    files = _best_and_envelope(tmp_path)
    found = build_findings([section], files, tmp_path)
    best = [f for f in found if f.topic == "Best designs"]
    # rows a1, a2 meet the targets, a1 also beats the published RCP (by 5 %); b1 is better but misses its targets
    assert [f.text for f in best] == ["Table 5.1: the best designs meet their targets in 2 of 3 rows; 1 of them beat "
                                      "the published RCP, by 5.0 % on average (at most 5.0 %, row a1); mean RCP gain "
                                      "over the rows meeting their targets -2.5 %."]
    assert best[0].source == "tables/table_5_1_best.csv"
    envelope = [f.text for f in found if f.topic == "Envelope"]
    assert envelope == ["Envelope: 4 cases (2 systems, 2 roads, 1 speeds); comfort fair: 2, poor: 1, good: 1; "
                        "largest DTL ratio 0.6 (passive, B, 20 m/s); largest travel probability 0.2 (passive, B, 20 m/s)."]
    assert [f.topic for f in found][-2:] == ["Best designs", "Envelope"]


def test_findings_page_follows_the_summary(tmp_path):
    from pathlib import Path

    from qsusp.report import build_findings, build_report

    root = Path(__file__).resolve().parents[1]
    section = load_section(_tiny_outdir(tmp_path), tmp_path)
    html = build_report([section], root / "report/templates/report.html.j2", root / "report/style.css",
                        findings=build_findings([section], _best_and_envelope(tmp_path), tmp_path))
    assert html.index('id="summary"') < html.index('id="findings"') < html.index('class="chapter"')
    assert 'href="#findings"' in html and "beat the published RCP" in html and "Envelope: 4 cases" in html


def test_an_erratum_is_listed_by_its_first_sentence():
    from qsusp.report import _first_sentence

    assert _first_sentence("Fig. 4.2 and eq. 3.1: the r.m.s. SWS is 2.4 cm, not 2.5 cm. The DTL agrees.") == \
        "Fig. 4.2 and eq. 3.1: the r.m.s. SWS is 2.4 cm, not 2.5 cm."
    assert _first_sentence("with &pi; rounded; The rest.") == "with &pi; rounded;"
    assert _first_sentence("x " * 200).endswith("&hellip;")

def test_best_design_lines_count_rows_met_and_as_good():
    from qsusp.report import best_design_lines

    frame = pd.DataFrame({"group": ["a", "a", "b", "b"], "no": [1, 2, 1, 2], "targets_met": [True, True, False, True],
                          "rcp_gain_pct": [2.5, -0.5, 4.0, 0.0], "on_bound": [np.nan, "k4", np.nan, np.nan]})
    line, = best_design_lines({"Table X (best)": frame, "other": pd.DataFrame({"x": [1]})})
    assert (line.rows, line.met, line.as_good, line.beat_1pct, line.on_bound) == (4, 3, 2, 1, 1)
    assert line.mean_gain_pct == pytest.approx((2.5 - 0.5 + 0.0) / 3)


def test_format_scientific():
    assert format_scientific(3.14e-6) == "3.14&times;10<sup>-6</sup>"
    assert format_scientific(1e-6) == "10<sup>-6</sup>"
    assert format_scientific(0.005) == "0.005"


def _paragraphs_with(section, word):
    method = yaml.safe_load((ROOT / "report/sections" / section).read_text())["method"]
    return "".join(p + "</p>" for p in method.split("</p>") if word in p)


def test_method_texts_print_the_run_s_road_and_profiles(tmp_path):
    # a 30 m/s run on 0.5 Hz lines with 8 s profiles says so, not the thesis's 20 m/s, 60 lines and 6 s
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["road"]["speed"], config["road_profiles"]["duration"] = 30.0, 8.0
    config["band"].update(f_min=0.5, df=0.5)
    section = tmp_path / "s.yaml"
    section.write_text(yaml.safe_dump({"title": "T", "method": _paragraphs_with("road.yaml", "run.samples")
                                       + _paragraphs_with("slowactive.yaml", "config.road.speed")}))
    method = load_section(section, tmp_path, config)["method"]
    assert "8 s at 512 Hz (4096 samples)" in method and "with the 30 lines" in method
    assert "U = 30 m/s" in method and "3.14&times;10<sup>-6</sup>" in method
    assert "U = 20" not in method and "60 lines" not in method
