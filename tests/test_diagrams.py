import pytest

from qsusp import QuarterCar, Road
from qsusp.diagrams import (ROAD, Element, Mass, ModelDiagram, absorber_diagram, active_diagram,
                            appendix_diagram, diagram_labels, draw_model, layered_layout, parse_rulegraph,
                            passive_diagram, slow_active_diagram)


def _texts(fig):
    return " | ".join(t.get_text() for ax in fig.axes for t in ax.texts) + " | " + fig._suptitle.get_text()


def test_a_variant_car_shows_its_own_values():
    car, road = QuarterCar(312.5, 41.0, 175000.0), Road(5.0e-6, 2.5, 27.5)
    for diagram in (active_diagram(car, road), passive_diagram(car, (0.2,), road),
                    slow_active_diagram(car, 3.0, 0.707, 16000.0, 1200.0, road)):
        text = _texts(draw_model(diagram))
        for value in ("$m_b$ = 312.5 kg", "$m_w$ = 41 kg", "$K_t$ = 175000 N/m", "$U$ = 27.5 m/s", "5.00e-06"):
            assert value in text, (diagram.title, value)
        assert "250 kg" not in text and "120000" not in text
    slow = _texts(draw_model(slow_active_diagram(car, 3.0, 0.707, 16000.0, 1200.0, road)))
    # f_c = 3 Hz -> omega_f = 2 pi 3 = 18.85 rad/s; the actuator in series with Ks has its node x3
    assert "$f_c$ = 3 Hz ($\\omega_f$ = 18.85 rad/s)" in slow and "$x_3$" in slow and "$K_s$ = 16000 N/m" in slow
    assert "mass ratios studied: $m_w$ = 62.5 kg" in _texts(draw_model(passive_diagram(car, (0.2,), road)))


def test_absorber_and_appendix_diagrams_print_their_design_and_uncertainties():
    car = QuarterCar(250.0, 31.25, 120000.0)
    design = {"absorber_ratio": 0.2, "ks": 4881.6, "cs": 1142.4, "ka": 7361.9, "ca": 74.63}
    labels = diagram_labels(absorber_diagram(car, (0.1, 0.2), design))
    assert "$m_a$ = 6.25 kg ($m_a/m_w$ = 0.2)  (absorber)" in labels
    assert {"$K_a$ = 7362 N/m", "$C_a$ = 74.63 N s/m", "$K_s$ = 4882 N/m"} <= set(labels)
    values = {"body_mass": 340.71, "wheel_mass": 44.866, "tyre_stiffness": 192512.0, "tyre_damping": 99.6}
    errors = {"body_mass": 1.23, "wheel_mass": 0.3, "tyre_stiffness": 901.0, "tyre_damping": 8.04}
    diagram = appendix_diagram(values, errors, band={"f_min": 0.25, "f_max": 15.0, "df": 0.025})
    text = _texts(draw_model(diagram))
    assert "340.7 $\\pm$ 1.2 kg" in text and "192512 $\\pm$ 901 N/m" in text and "99.6 $\\pm$ 8.0 N s/m" in text
    assert [e.symbol for e in diagram.elements if e.lower == ROAD] == ["K_t", "C_t"]  # eq A.1: tyre damping
    assert "lines every 0.025 Hz" in text


def test_a_diagram_rejects_an_unknown_mass_and_kind():
    with pytest.raises(ValueError, match="unknown mass 'cab'"):
        ModelDiagram("x", (Mass("wheel", "m_w", "x_1"),), (Element("spring", "wheel", "cab", "K"),))
    with pytest.raises(ValueError, match="kind must be one of"):
        Element("inerter", ROAD, "wheel", "b")


RULEGRAPH = """digraph snakemake_dag {
    0[label = "all", color = "0.1 0.6 0.85", style="rounded"];
    1[label = "road_profiles", color = "0.2 0.6 0.85", style="rounded"];
    2[label = "semiactive_designs", color = "0.3 0.6 0.85", style="rounded"];
    3[label = "report_html", color = "0.4 0.6 0.85", style="rounded"];
    1 -> 2
    2 -> 3
    1 -> 3
    3 -> 0
}"""

FILEGRAPH = """digraph snakemake_dag {
1 [ shape=none, margin=0, label=<<table border="2" color="#57D96D" cellspacing="3" cellborder="0">
<tr><td>
<b><font point-size="18">road_profiles</font></b>
</td></tr>
<hr/>
<tr><td align="right"> <b><font point-size="14">output &rarr;</font></b> </td> </tr>
<tr>
<td align="left"><font face="monospace">results/road/profiles.csv</font></td></tr>
</table>>]
2 [ shape=none, margin=0, label=<<table border="2" color="#57D9D3" cellspacing="3" cellborder="0">
<tr><td>
<b><font point-size="18">semiactive_designs</font></b>
</td></tr>
<hr/>
<tr><td align="left"> <b><font point-size="14">&#8618; input</font></b> </td></tr>
<tr>
<td align="left"><font face="monospace">results/road/profiles.csv</font></td>
</tr>
<hr/>
<tr><td align="right"> <b><font point-size="14">output &rarr;</font></b> </td> </tr>
<tr>
<td align="left"><font face="monospace">results/tables/table_6_{n,[123]}.csv</font></td></tr>
</table>>]
3 [ shape=none, margin=0, label=<<table border="2" color="#57D9D3" cellspacing="3" cellborder="0">
<tr><td>
<b><font point-size="18">report_html</font></b>
</td></tr>
<hr/>
<tr><td align="left"> <b><font point-size="14">&#8618; input</font></b> </td></tr>
<tr>
<td align="left"><font face="monospace">&lt;input function&gt;</font></td>
</tr>
<tr>
<td align="left"><font face="monospace">results/tables/table_6_2.csv</font></td>
</tr>
</table>>]
}"""


def test_rulegraph_parsed_with_the_files_between_rules():
    graph = parse_rulegraph(RULEGRAPH, FILEGRAPH)
    assert graph.rules == ("all", "road_profiles", "semiactive_designs", "report_html")
    edges = {(a, b): files for a, b, files in graph.edges}
    assert edges[("road_profiles", "semiactive_designs")] == ("results/road/profiles.csv",)
    # a wildcard output pattern matches the concrete file read downstream
    assert edges[("semiactive_designs", "report_html")] == ("results/tables/table_6_2.csv",)
    assert edges[("road_profiles", "report_html")] == ()  # through an input function
    sub = graph.subgraph(["road_profiles", "semiactive_designs", "report_html"])
    assert "all" not in sub.rules and all("all" not in e[:2] for e in sub.edges)
    with pytest.raises(ValueError, match="no rules"):
        parse_rulegraph("digraph {}")


def test_layered_layout_puts_every_edge_forward():
    edges = [("a", "c"), ("b", "c"), ("c", "d"), ("a", "d"), ("b", "e")]
    place = layered_layout("abcde", edges)
    assert {n: layer for n, (layer, _) in place.items()} == {"a": 0, "b": 0, "c": 1, "e": 1, "d": 2}
    positions = {}
    for n, (layer, index) in place.items():
        positions.setdefault(layer, []).append(index)
    assert all(sorted(p) == list(range(len(p))) for p in positions.values())
    with pytest.raises(ValueError, match="cycle"):
        layered_layout("ab", [("a", "b"), ("b", "a")])
