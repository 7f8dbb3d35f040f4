"""Model diagrams (Figs 2.1, 4.1, 4.12, 7.1, A.1) and flowcharts (Figs 3.3, 3.4) drawn from small descriptions.

A quarter-car diagram is described, not hand-placed: a :class:`ModelDiagram` holds the masses (each at a
level above the road, with the symbol of its displacement) and the elements between them (spring, damper,
actuator, spring in series with an actuator, tyre spring and damper), each with its symbol in the equations and
the value the run used. :func:`draw_model` lays the masses out, spreads the elements joining two masses over the
width they share, and writes every symbol with its value beside it, so a variant car's figure shows its own
numbers. The builders (:func:`active_diagram`, :func:`passive_diagram`, :func:`absorber_diagram`,
:func:`slow_active_diagram`, :func:`appendix_diagram`) turn a :class:`qsusp.vehicle.QuarterCar` and the
configured values into descriptions.

The flowcharts are lists of steps (:func:`draw_flowchart`); :func:`layered_layout` places a directed graph
(the workflow's rule graph, from ``snakemake --rulegraph``) in layers for :func:`draw_graph`, without Graphviz.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Rectangle  # noqa: E402

from .plotting import apply_style  # noqa: E402

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from .linear import Band
    from .road import Road
    from .vehicle import QuarterCar

__all__ = [
    "Mass", "Element", "FilterBlock", "ModelDiagram", "draw_model", "diagram_labels",
    "active_diagram", "passive_diagram", "absorber_diagram", "slow_active_diagram", "appendix_diagram",
    "FlowStep", "draw_flowchart", "RuleGraph", "parse_rulegraph", "layered_layout", "draw_graph",
    "linear_analysis_steps", "nonlinear_analysis_steps", "analysis_figure", "ELEMENT_KINDS", "strut_diagrams",
]

ELEMENT_KINDS = ("spring", "damper", "actuator", "spring+actuator")
ROAD = "road"
_LEVEL = 2.2        # vertical distance between mass levels
_MASS_HEIGHT = 0.8
_UNIT = 1.6         # width of one mass column
_INK = "#222222"
_VALUE = "#1f4e79"


@dataclass(frozen=True)
class Mass:
    """One rigid mass of a diagram.

    Parameters
    ----------
    key : str
        Name the elements refer to (``"road"`` is reserved for the ground).
    symbol : str
        Its symbol in the equations (mathtext without dollars), e.g. ``"m_b"``.
    coordinate : str
        Symbol of its absolute displacement, e.g. ``"x_2"``.
    value : str
        The value shown beside it (e.g. ``"250 kg"``); empty to show the symbol alone.
    level : int
        1 for a mass on the tyre, 2 above it, ...
    column : float
        Left edge, in mass widths.
    width : float
        Its width in the same units.
    name : str
        A word printed after its label (``"body"``), or empty.
    """

    key: str
    symbol: str
    coordinate: str
    value: str = ""
    level: int = 1
    column: float = 0.0
    width: float = 1.0
    name: str = ""


@dataclass(frozen=True)
class Element:
    """A spring, damper or actuator between two masses (``lower`` may be ``"road"`` for the tyre).

    ``kind`` is one of :data:`ELEMENT_KINDS`; ``spring+actuator`` is a spring from the lower mass to an
    intermediate point (its displacement ``node``) and an actuator from there to the upper mass (Fig 7.1).
    For that kind ``symbol``/``value`` name the spring and ``actuator_symbol``/``actuator_value`` the actuator.

    Parameters
    ----------
    kind : str
        One of :data:`ELEMENT_KINDS`.
    lower, upper : str
        Keys of the masses it joins (``lower`` may be ``"road"``).
    symbol : str
        Its symbol (mathtext without dollars).
    value : str
        The value printed beside it, or empty.
    node : str
        Symbol of the intermediate point of a ``spring+actuator``.
    actuator_symbol, actuator_value : str
        The actuator of a ``spring+actuator``.
    """

    kind: str
    lower: str
    upper: str
    symbol: str
    value: str = ""
    node: str = ""
    actuator_symbol: str = ""
    actuator_value: str = ""

    def __post_init__(self):
        if self.kind not in ELEMENT_KINDS:
            raise ValueError(f"element {self.symbol!r}: kind must be one of {ELEMENT_KINDS}, got {self.kind!r}")


@dataclass(frozen=True)
class FilterBlock:
    """The band-limiting filter feeding an actuator (Fig 7.1): its transfer function and values.

    Parameters
    ----------
    actuator : str
        Symbol of the element it drives.
    text : str
        Transfer function (mathtext).
    value : str
        Its values, printed with the labels.
    signal_in, signal_out : str
        Symbols of the demand and of the filtered demand.
    """

    actuator: str          # symbol of the element it drives
    text: str              # transfer function (mathtext)
    value: str = ""
    signal_in: str = "u"
    signal_out: str = "u'"


@dataclass(frozen=True)
class ModelDiagram:
    """A quarter-car model to draw: masses, elements, an optional filter, and notes under it.

    Parameters
    ----------
    title : str
    masses : tuple of Mass
    elements : tuple of Element
        Each joins two of ``masses`` (or the road).
    road : str
        Symbol of the road displacement.
    road_value : str
        The road printed under it, or empty.
    filter : FilterBlock, optional
        Drives one of the actuators.
    notes : tuple of str
        Lines printed under the diagram.
    """

    title: str
    masses: tuple
    elements: tuple
    road: str = "x_0"
    road_value: str = ""
    filter: FilterBlock = None
    notes: tuple = field(default_factory=tuple)

    def __post_init__(self):
        keys = {m.key for m in self.masses}
        for element in self.elements:
            for end in (element.lower, element.upper):
                if end != ROAD and end not in keys:
                    raise ValueError(f"{self.title}: element {element.symbol!r} joins unknown mass {end!r}")
        if self.filter is not None and self.filter.actuator not in {
                e.actuator_symbol or e.symbol for e in self.elements if "actuator" in e.kind}:
            raise ValueError(f"{self.title}: the filter drives {self.filter.actuator!r}, which is no actuator")


def _m(symbol):
    return f"${symbol}$"


def _label(symbol, value):
    return f"{_m(symbol)} = {value}" if value else _m(symbol)


def diagram_labels(diagram: ModelDiagram) -> list[str]:
    """The 'symbol = value' lines listed beside a diagram (what :func:`draw_model` writes), in order.

    Parameters
    ----------
    diagram : ModelDiagram

    Returns
    -------
    list of str
    """
    lines = [_label(m.symbol, m.value) + (f"  ({m.name})" if m.name else "") for m in diagram.masses]
    for e in diagram.elements:
        lines.append(_label(e.symbol, e.value))
        if e.kind == "spring+actuator":
            lines.append(_label(e.actuator_symbol, e.actuator_value))
    if diagram.filter is not None and diagram.filter.value:
        lines.append(diagram.filter.value)
    if diagram.road_value:
        lines.append(f"road {_m(diagram.road)}: {diagram.road_value}")
    return lines


# ---------------------------------------------------------------------------------------------------- drawing


def _spring(ax, x, y0, y1, width=0.18, turns=5):
    lead = 0.15 * (y1 - y0)
    ys = np.linspace(y0 + lead, y1 - lead, 2 * turns + 1)
    xs = np.full_like(ys, x)
    xs[1:-1:2] += width
    xs[2:-1:2] -= width
    ax.plot([x, *xs, x], [y0, *ys, y1], color=_INK, lw=1.2, solid_joinstyle="miter")


def _damper(ax, x, y0, y1, width=0.16):
    mid = 0.5 * (y0 + y1)
    cup_bottom, cup_top = mid - 0.22 * (y1 - y0), mid + 0.2 * (y1 - y0)
    ax.plot([x, x], [y0, cup_bottom], color=_INK, lw=1.2)
    ax.plot([x - width, x - width, x + width, x + width], [cup_top, cup_bottom, cup_bottom, cup_top], color=_INK, lw=1.2)
    ax.plot([x - 0.75 * width, x + 0.75 * width], [mid, mid], color=_INK, lw=2.0)
    ax.plot([x, x], [mid, y1], color=_INK, lw=1.2)


def _actuator(ax, x, y0, y1, width=0.2):
    mid = 0.5 * (y0 + y1)
    half = 0.22 * (y1 - y0)
    ax.plot([x, x], [y0, mid - half], color=_INK, lw=1.2)
    ax.plot([x, x], [mid + half, y1], color=_INK, lw=1.2)
    ax.add_patch(Rectangle((x - width, mid - half), 2 * width, 2 * half, facecolor="#f3e5c8", edgecolor=_INK, lw=1.2))
    ax.annotate("", xy=(x, mid + 0.8 * half), xytext=(x, mid - 0.8 * half),
                arrowprops=dict(arrowstyle="<->", color=_INK, lw=0.9))


def _draw_element(ax, kind, x, y0, y1):
    {"spring": _spring, "damper": _damper, "actuator": _actuator}[kind](ax, x, y0, y1)


def _road(ax, x0, x1, y):
    xs = np.linspace(x0, x1, 200)
    ax.plot(xs, y + 0.06 * np.sin(2 * np.pi * (xs - x0) / 0.9) - 0.03 * np.cos(2 * np.pi * (xs - x0) / 0.37),
            color=_INK, lw=1.5)
    for xh in np.arange(x0, x1, 0.18):
        ax.plot([xh, xh - 0.12], [y - 0.1, y - 0.24], color="#888888", lw=0.7)


def _coordinate(ax, x, y, symbol):
    ax.annotate("", xy=(x + 0.45, y + 0.35), xytext=(x + 0.45, y - 0.05),
                arrowprops=dict(arrowstyle="-|>", color="#a33", lw=1.0))
    ax.plot([x + 0.05, x + 0.5], [y - 0.05, y - 0.05], color="#a33", lw=0.8)
    ax.text(x + 0.52, y + 0.18, _m(symbol), color="#a33", fontsize=10, va="center", ha="left")


def draw_model(diagram: ModelDiagram) -> "matplotlib.figure.Figure":
    """Draw a :class:`ModelDiagram`: masses as boxes on a road, the elements between them, every label.

    Parameters
    ----------
    diagram : ModelDiagram

    Returns
    -------
    matplotlib.figure.Figure
        The diagram left, the list of symbols and values right (the texts of :func:`diagram_labels`).
    """
    apply_style()
    masses = {m.key: m for m in diagram.masses}
    top_level = max(m.level for m in diagram.masses)
    width = max(m.column + m.width for m in diagram.masses) * _UNIT
    fig, (ax, side) = plt.subplots(1, 2, figsize=(8.6, 1.6 + 1.55 * top_level),
                                   gridspec_kw={"width_ratios": [1.0, 0.85]})
    for a in (ax, side):
        a.set_axis_off()
    road_y = 0.0

    def box(key):
        if key == ROAD:
            return (-0.2 * _UNIT, width + 0.2 * _UNIT, road_y, road_y)
        m = masses[key]
        left, y = m.column * _UNIT, m.level * _LEVEL
        return (left, left + m.width * _UNIT - 0.25, y - _MASS_HEIGHT / 2, y + _MASS_HEIGHT / 2)

    _road(ax, -0.3, width + 0.3, road_y)
    _coordinate(ax, width + 0.1, road_y + 0.1, diagram.road)
    for m in diagram.masses:
        left, right, bottom, top = box(m.key)
        ax.add_patch(Rectangle((left, bottom), right - left, top - bottom, facecolor="#dfe8f1", edgecolor=_INK, lw=1.4))
        text = _m(m.symbol) + (f"\n{m.value.split(' (')[0]}" if m.value else "")
        ax.text(0.5 * (left + right), 0.5 * (bottom + top), text, ha="center", va="center", fontsize=9, color=_INK)
        _coordinate(ax, right, 0.5 * (bottom + top), m.coordinate)

    pairs = {}
    for e in diagram.elements:
        pairs.setdefault((e.lower, e.upper), []).append(e)
    actuator_x = {}
    for (lower, upper), elements in pairs.items():
        l0, l1, _, l_top = box(lower)
        u0, u1, u_bottom, _ = box(upper)
        left, right = max(l0, u0), min(l1, u1)
        if right <= left:
            raise ValueError(f"{diagram.title}: masses {lower!r} and {upper!r} do not overlap horizontally")
        xs = left + (right - left) * (np.arange(len(elements)) + 0.5) / len(elements)
        for x, e in zip(xs, elements):
            side_x = x + 0.24
            if e.kind == "spring+actuator":
                node = l_top + 0.55 * (u_bottom - l_top)
                _spring(ax, x, l_top, node)
                ax.plot([x - 0.22, x + 0.22], [node, node], color=_INK, lw=1.6)
                _actuator(ax, x, node, u_bottom)
                ax.text(x - 0.28, node, _m(e.node), ha="right", va="center", fontsize=9, color="#a33")
                ax.text(side_x, 0.5 * (l_top + node), _m(e.symbol), ha="left", va="center", fontsize=9)
                ax.text(side_x, 0.5 * (node + u_bottom), _m(e.actuator_symbol), ha="left", va="center", fontsize=9)
                actuator_x[e.actuator_symbol] = (x, 0.5 * (node + u_bottom))
            else:
                _draw_element(ax, e.kind, x, l_top, u_bottom)
                ax.text(side_x, 0.5 * (l_top + u_bottom), _m(e.symbol), ha="left", va="center", fontsize=9)
                if e.kind == "actuator":
                    actuator_x[e.symbol] = (x, 0.5 * (l_top + u_bottom))

    if diagram.filter is not None:
        x, y = actuator_x[diagram.filter.actuator]
        fx = -0.35 * _UNIT
        ax.add_patch(FancyBboxPatch((fx - 1.05, y - 0.28), 1.1, 0.56, boxstyle="round,pad=0.02",
                                    facecolor="#eef5e9", edgecolor=_INK, lw=1.0))
        ax.text(fx - 0.5, y, "filter\n" + _m(diagram.filter.text), ha="center", va="center", fontsize=7)
        ax.annotate("", xy=(fx - 1.05, y), xytext=(fx - 1.55, y), arrowprops=dict(arrowstyle="-|>", lw=1.0))
        ax.text(fx - 1.55, y + 0.12, _m(diagram.filter.signal_in), fontsize=9, ha="left", va="bottom")
        ax.add_patch(FancyArrowPatch((fx + 0.05, y), (x - 0.2, y), arrowstyle="-|>", mutation_scale=8, lw=1.0,
                                     color=_INK))
        ax.text(0.5 * (fx + x), y + 0.1, _m(diagram.filter.signal_out), fontsize=9, ha="center", va="bottom")

    left_edge = -0.5 if diagram.filter is None else -0.35 * _UNIT - 1.7
    ax.set_xlim(left_edge, width + 1.1)
    ax.set_ylim(-0.4, top_level * _LEVEL + 0.7)
    ax.set_aspect("equal")

    side.text(0.0, 1.0, "\n".join(diagram_labels(diagram)), ha="left", va="top", fontsize=8.5, color=_VALUE, linespacing=1.6,
              transform=side.transAxes)
    if diagram.notes:
        side.text(0.0, 0.0, "\n".join(diagram.notes), ha="left", va="bottom", fontsize=7.5, color="#444444",
                  linespacing=1.4, transform=side.transAxes, wrap=True)
    fig.suptitle(diagram.title, fontsize=10)
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------------------------------------------- builders


def _num(value, digits=4):
    """A value as printed in a label: 4 significant figures, no exponent below 1e7."""
    value = float(value)
    if value != 0 and (abs(value) >= 1e7 or abs(value) < 1e-3):
        return f"{value:.{digits - 1}e}"
    text = f"{value:.{digits}g}"
    if "e" in text:
        text = f"{value:.0f}"
    return text


def _road_value(road):
    if road is None:
        return ""
    return f"$B_1$ = {_num(road.roughness, 3)}, $n_1$ = {_num(road.exponent, 3)}, $U$ = {_num(road.speed)} m/s"


def _wheel_body(vehicle, wheel_value=None, body_value=None, wheel_width=1.0, body_width=1.0):
    return (Mass("wheel", "m_w", "x_1", wheel_value or f"{_num(vehicle.wheel_mass)} kg", 1, 0.0, wheel_width, "wheel"),
            Mass("body", "m_b", "x_2", body_value or f"{_num(vehicle.body_mass)} kg", 2, 0.0, body_width, "body"))


def _tyre(vehicle, stiffness_value=None, damping_value=None):
    elements = [Element("spring", ROAD, "wheel", "K_t", stiffness_value or f"{_num(vehicle.tyre_stiffness)} N/m")]
    if vehicle.tyre_damping > 0 or damping_value:
        elements.append(Element("damper", ROAD, "wheel", "C_t", damping_value or f"{_num(vehicle.tyre_damping)} N s/m"))
    return elements


def active_diagram(vehicle: "QuarterCar", road: "Road | None" = None) -> ModelDiagram:
    """Fig 2.1: the quarter car with an ideal actuator force u between wheel and body (eq 2.23).

    Parameters
    ----------
    vehicle : QuarterCar
        Its masses and tyre are printed.
    road : Road, optional
        Printed under the road when given.

    Returns
    -------
    ModelDiagram
    """
    return ModelDiagram(
        "Quarter car active suspension system (eq 2.23)", _wheel_body(vehicle),
        (*_tyre(vehicle), Element("actuator", "wheel", "body", "u", "-K x (optimal state feedback), N")),
        road_value=_road_value(road),
        notes=("$m_w\\ddot{x}_1 = K_t(x_0 - x_1) - u$,  $m_b\\ddot{x}_2 = u$",
               f"$K_t/m_w$ = {_num(vehicle.tyre_stiffness / vehicle.wheel_mass)} s$^{{-2}}$"))


def passive_diagram(vehicle: "QuarterCar", mass_ratios: "Sequence[float]" = (), road: "Road | None" = None) -> ModelDiagram:
    """Fig 4.1: the two-mass passive system (eq 4.1), Ks and Cs varied over the chapter's maps.

    Parameters
    ----------
    vehicle : QuarterCar
        Its masses and tyre are printed.
    mass_ratios : sequence of float, optional
        Wheel-to-body mass ratios studied, listed in a note.
    road : Road, optional
        Printed under the road when given.

    Returns
    -------
    ModelDiagram
    """
    ratios = ", ".join(f"{_num(r * vehicle.body_mass)} kg ($m_w/m_b$ = {_num(r, 3)})" for r in mass_ratios)
    return ModelDiagram(
        "Quarter car passive suspension system (eq 4.1)", _wheel_body(vehicle, wheel_value=None),
        (*_tyre(vehicle), Element("spring", "wheel", "body", "K_s", "$m_b(2\\pi f_n)^2$, varied"),
         Element("damper", "wheel", "body", "C_s", "$2\\gamma\\sqrt{K_s m_b}$, varied")),
        road_value=_road_value(road),
        notes=(f"mass ratios studied: $m_w$ = {ratios}",) if ratios else ())


def absorber_diagram(vehicle: "QuarterCar", absorber_ratios: "Sequence[float]" = (), design: dict | None = None,
                     road: "Road | None" = None) -> ModelDiagram:
    """Fig 4.12: the three-mass system, a damped absorber ma on the wheel (eq 4.5).

    Parameters
    ----------
    vehicle : QuarterCar
        Its masses and tyre are printed.
    absorber_ratios : sequence of float, optional
        Absorber-to-wheel mass ratios studied, listed in a note.
    design : dict, optional
        ``absorber_ratio``, ``ks``, ``cs``, ``ka``, ``ca`` of one least-DTL design to print (the run's
        comparison system); without it the elements are labelled as searched.
    road : Road, optional
        Printed under the road when given.

    Returns
    -------
    ModelDiagram
    """
    if design is not None:
        ma = f"{_num(design['absorber_ratio'] * vehicle.wheel_mass)} kg ($m_a/m_w$ = {_num(design['absorber_ratio'], 3)})"
        values = {k: f"{_num(design[k])} {unit}" for k, unit in
                  (("ks", "N/m"), ("cs", "N s/m"), ("ka", "N/m"), ("ca", "N s/m"))}
    else:
        ma, values = "", {k: "searched" for k in ("ks", "cs", "ka", "ca")}
    masses = (Mass("wheel", "m_w", "x_1", f"{_num(vehicle.wheel_mass)} kg", 1, 0.0, 2.4, "wheel"),
              Mass("body", "m_b", "x_2", f"{_num(vehicle.body_mass)} kg", 2, 0.0, 1.0, "body"),
              Mass("absorber", "m_a", "x_3", ma, 2, 1.4, 1.0, "absorber"))
    notes = []
    if absorber_ratios:
        notes.append("$m_a/m_w$ studied: " + ", ".join(_num(r, 3) for r in absorber_ratios))
    notes.append("$K_s, C_s, K_a, C_a$: least DTL for the working space")
    return ModelDiagram(
        "Three mass passive suspension system (eq 4.5)", masses,
        (*_tyre(vehicle), Element("spring", "wheel", "body", "K_s", values["ks"]),
         Element("damper", "wheel", "body", "C_s", values["cs"]),
         Element("spring", "wheel", "absorber", "K_a", values["ka"]),
         Element("damper", "wheel", "absorber", "C_a", values["ca"])),
        road_value=_road_value(road), notes=tuple(notes))


def slow_active_diagram(vehicle: "QuarterCar", cutoff_hz: float, filter_damping: float, ks: float | None = None,
                        cs: float | None = None, road: "Road | None" = None) -> ModelDiagram:
    """Fig 7.1: the slow-active system, actuator in series with Ks, damper Cs, band-limiting filter (eq 7.1, 7.2).

    Parameters
    ----------
    vehicle : QuarterCar
        Its masses and tyre are printed.
    cutoff_hz : float
        The filter's cut-off fc, Hz.
    filter_damping : float
        The filter's damping ratio.
    ks, cs : float, optional
        The conventional spring and damper printed (else "varied").
    road : Road, optional
        Printed under the road when given.

    Returns
    -------
    ModelDiagram
    """
    spring = f"{_num(ks)} N/m" if ks is not None else "varied"
    damper = f"{_num(cs)} N s/m" if cs is not None else "varied"
    return ModelDiagram(
        "Quarter car slow-active suspension system (eq 7.1, 7.2)", _wheel_body(vehicle),
        (*_tyre(vehicle), Element("spring+actuator", "wheel", "body", "K_s", spring, node="x_3",
                                  actuator_symbol="C_m u'", actuator_value="$x_2 - x_3$ (displacement demand)"),
         Element("damper", "wheel", "body", "C_s", damper)),
        road_value=_road_value(road),
        filter=FilterBlock("C_m u'", "\\frac{\\omega_f^2}{s^2 + 2\\gamma\\omega_f s + \\omega_f^2}",
                           f"filter: $f_c$ = {_num(cutoff_hz)} Hz ($\\omega_f$ = {_num(2 * np.pi * cutoff_hz)} rad/s), "
                           f"$\\gamma$ = {_num(filter_damping)}"),
        notes=("$K_s$, $C_s$ printed: the conventional system the actuator is added to",))


def appendix_diagram(values: dict, std_errors: dict, configured: dict | None = None, band: dict | None = None,
                     ks_range: tuple[float, float] | None = None) -> ModelDiagram:
    """Fig A.1: the appendix quarter car (eq A.1, tyre damping Ct) with its identified values and standard errors.

    Parameters
    ----------
    values, std_errors : dict
        ``body_mass``, ``wheel_mass``, ``tyre_stiffness``, ``tyre_damping`` (the identification's output).
    configured : dict, optional
        The rounded values the run used (``adjustable.vehicle``), noted under the figure.
    band : dict, optional
        ``f_min``, ``f_max``, ``df`` of the selected analysis band.
    ks_range : (float, float), optional
        Range of the suspension stiffness the appendix maps cover.
    """
    def pm(key, unit, digits):
        return f"{values[key]:.{digits}f} $\\pm$ {std_errors[key]:.{digits}f} {unit}"

    masses = (Mass("wheel", "m_w", "x_1", pm("wheel_mass", "kg", 2), 1, 0.0, 1.3, "wheel"),
              Mass("body", "m_b", "x_2", pm("body_mass", "kg", 1), 2, 0.0, 1.3, "body"))
    elements = (Element("spring", ROAD, "wheel", "K_t", pm("tyre_stiffness", "N/m", 0)),
                Element("damper", ROAD, "wheel", "C_t", pm("tyre_damping", "N s/m", 1)),
                Element("spring", "wheel", "body", "K_s",
                        f"{_num(ks_range[0])}-{_num(ks_range[1])} N/m (maps)" if ks_range else "varied"),
                Element("damper", "wheel", "body", "C_s", "solved for 4 cm SWS"))
    notes = ["identified by weighted least squares from Table A.1 (values $\\pm$ standard errors)"]
    if configured is not None:
        notes.append("configured (rounded): " + ", ".join(
            f"${s}$ = {_num(configured[k])}" for s, k in (("m_b", "body_mass"), ("m_w", "wheel_mass"),
                                                          ("K_t", "tyre_stiffness"), ("C_t", "tyre_damping"))))
    if band is not None:
        notes.append(f"band: {_num(band['f_min'])}-{_num(band['f_max'])} Hz, lines every {_num(band['df'])} Hz")
    return ModelDiagram("Quarter car model with base parameter values (eq A.1)", masses, elements, notes=tuple(notes))


# ---------------------------------------------------------------------------------------------------- flowcharts


@dataclass(frozen=True)
class FlowStep:
    """One box of a flowchart: what is done, and where in qsusp (module, function or rule).

    Parameters
    ----------
    text : str
        What is done.
    where : str
        Where in qsusp, or empty.
    """

    text: str
    where: str = ""


def draw_flowchart(steps: Sequence[FlowStep], title: str,
                   ax: "matplotlib.axes.Axes | None" = None) -> "matplotlib.figure.Figure":
    """A vertical flowchart of :class:`FlowStep` boxes joined by arrows.

    Parameters
    ----------
    steps : sequence of FlowStep
    title : str
    ax : matplotlib Axes, optional
        Drawn into (a new figure otherwise).

    Returns
    -------
    matplotlib.figure.Figure
    """
    apply_style()
    if ax is None:
        fig, ax = plt.subplots(figsize=(4.0, 0.95 * len(steps) + 0.6))
    fig = ax.figure
    ax.set_axis_off()
    n = len(steps)
    ax.set_xlim(0, 1)
    ax.set_ylim(-0.6, n - 0.3)
    for i, step in enumerate(steps):
        y = n - 1 - i
        ax.add_patch(FancyBboxPatch((0.04, y - 0.34), 0.92, 0.68, boxstyle="round,pad=0.01,rounding_size=0.05",
                                    facecolor="#dfe8f1" if i not in (0, n - 1) else "#f3e5c8", edgecolor=_INK, lw=1.0))
        ax.text(0.5, y + (0.09 if step.where else 0.0), step.text, ha="center", va="center", fontsize=7.5, wrap=True)
        if step.where:
            ax.text(0.5, y - 0.2, step.where, ha="center", va="center", fontsize=6.5, family="monospace",
                    color=_VALUE)
        if i < n - 1:
            ax.annotate("", xy=(0.5, y - 0.66), xytext=(0.5, y - 0.34),
                        arrowprops=dict(arrowstyle="-|>", color=_INK, lw=1.0))
    ax.set_title(title, fontsize=9)
    return fig


@dataclass(frozen=True)
class RuleGraph:
    """The workflow's rules and the files passed between them (from ``snakemake --rulegraph`` and ``--filegraph``).

    Attributes
    ----------
    rules : tuple of str
    outputs : dict
        Rule -> tuple of the files it writes.
    edges : tuple of (str, str, tuple of str)
        (upstream rule, downstream rule, the files the downstream rule reads from the upstream one).
    """

    rules: tuple
    outputs: dict
    edges: tuple

    def subgraph(self, keep: "Iterable[str]") -> "RuleGraph":
        """The graph of the rules in ``keep`` only (aggregate targets such as ``all`` left out)."""
        keep = [r for r in self.rules if r in set(keep)]
        return RuleGraph(tuple(keep), {r: self.outputs[r] for r in keep},
                         tuple(e for e in self.edges if e[0] in keep and e[1] in keep))


_NODE = re.compile(r"^(\d+) \[ shape=none.*?<b><font point-size=\"18\">([^<]+)</font></b>(.*?)</table>>\]",
                   re.S | re.M)
_FILE = re.compile(r"<font face=\"monospace\">([^<]+)</font>")
_RULE_NODE = re.compile(r"^\s*(\d+)\s*\[label = \"([^\"]+)\"", re.M)
_RULE_EDGE = re.compile(r"^\s*(\d+)\s*->\s*(\d+)", re.M)
_WILDCARD = re.compile(r"\{([A-Za-z_]\w*)(?:,([^{}]*(?:\{[^{}]*\}[^{}]*)*))?\}")


def _pattern(path):
    """A file pattern of the file graph (``table_6_{n,[123]}.csv``) as a regular expression."""
    parts, last = [], 0
    for match in _WILDCARD.finditer(path):
        parts += [re.escape(path[last:match.start()]), f"(?:{match.group(2) or '.+'})"]
        last = match.end()
    return re.compile("".join(parts + [re.escape(path[last:])]) + "$")


def parse_rulegraph(rulegraph: str, filegraph: str | None = None) -> RuleGraph:
    """The :class:`RuleGraph` of ``snakemake --rulegraph`` output (Graphviz text; Graphviz itself not needed).

    Parameters
    ----------
    rulegraph : str
        ``snakemake --rulegraph`` output: the rules and which rule needs which.
    filegraph : str, optional
        ``snakemake --filegraph`` output of the same workflow: each rule's input and output files (patterns for
        rules with wildcards). With it every edge lists the files passed; an edge whose files come from an input
        function (which the file graph does not expand) has none.
    """
    names = dict(_RULE_NODE.findall(rulegraph))
    if not names:
        raise ValueError("no rules found (is it snakemake --rulegraph output?)")
    pairs = sorted({(names[a], names[b]) for a, b in _RULE_EDGE.findall(rulegraph)})
    order = tuple(sorted(set(names.values()), key=lambda n: int(next(k for k, v in names.items() if v == n))))
    inputs, outputs = {n: set() for n in order}, {n: set() for n in order}
    for _, name, body in _NODE.findall(filegraph or ""):
        head, _, tail = body.partition("output &rarr;")
        inputs.setdefault(name, set()).update(p for p in _FILE.findall(head) if not p.startswith("&lt;"))
        outputs.setdefault(name, set()).update(_FILE.findall(tail))
    edges = []
    for a, b in pairs:
        patterns = [_pattern(p) for p in outputs.get(a, ())]
        files = tuple(sorted(p for p in inputs.get(b, ()) if any(r.match(p) for r in patterns)))
        edges.append((a, b, files))
    return RuleGraph(order, {n: tuple(sorted(outputs.get(n, ()))) for n in order}, tuple(edges))


def layered_layout(nodes: Sequence[str], edges: Sequence[tuple[str, str]],
                   sweeps: int = 8) -> dict[str, tuple[int, int]]:
    """Layers and positions of a directed acyclic graph (longest-path layering, barycentre ordering).

    Parameters
    ----------
    nodes : sequence of str
    edges : sequence of (str, str)
    sweeps : int
        Down-and-up passes of the barycentre heuristic that reduce edge crossings.

    Returns
    -------
    dict
        Node -> (layer, position in layer), both integers from 0; every edge goes to a later layer.
    """
    nodes = list(nodes)
    parents = {n: [a for a, b in edges if b == n] for n in nodes}
    children = {n: [b for a, b in edges if a == n] for n in nodes}
    layer = {}

    def depth(n, stack=()):
        if n in stack:
            raise ValueError(f"the graph has a cycle through {n!r}")
        if n not in layer:
            layer[n] = 1 + max((depth(p, stack + (n,)) for p in parents[n]), default=-1)
        return layer[n]

    for n in nodes:
        depth(n)
    layers = [[n for n in nodes if layer[n] == k] for k in range(max(layer.values()) + 1)]
    position = {n: i for members in layers for i, n in enumerate(members)}
    for sweep in range(sweeps):
        order = range(1, len(layers)) if sweep % 2 == 0 else range(len(layers) - 2, -1, -1)
        for k in order:
            neighbours = parents if sweep % 2 == 0 else children

            def barycentre(n):
                linked = [position[m] for m in neighbours[n]]
                return (np.mean(linked) if linked else position[n], position[n])

            layers[k].sort(key=barycentre)
            position.update({n: i for i, n in enumerate(layers[k])})
    return {n: (layer[n], position[n]) for n in nodes}


def _chapter(rule):
    return rule.split("_", 1)[0]


_CHAPTER_COLOURS = {"road": "#8e44ad", "passive": "#2e8b57", "active": "#1f4e79", "semiactive": "#c0392b",
                    "slowactive": "#d35400", "adjustable": "#b8860b", "compare": "#17becf", "report": "#555555"}


def draw_graph(graph: "RuleGraph", highlight: "Sequence[str]" = (), ax: "matplotlib.axes.Axes | None" = None,
               title: str = "") -> "matplotlib.figure.Figure":
    """Draw a :class:`RuleGraph` left to right in layers; rules in ``highlight`` in their chapter's colour.

    Parameters
    ----------
    graph : RuleGraph
    highlight : sequence of str, optional
        Rule names drawn in colour.
    ax : matplotlib.axes.Axes, optional
        Where to draw (a new figure without it).
    title : str, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    apply_style()
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 7))
    fig = ax.figure
    ax.set_axis_off()
    pairs = [(a, b) for a, b, _ in graph.edges]
    place = layered_layout(graph.rules, pairs)
    sizes = {}
    for layer_, _ in place.values():
        sizes[layer_] = sizes.get(layer_, 0) + 1
    tallest = max(sizes.values())

    def xy(rule):
        layer_, index = place[rule]
        return layer_, (tallest - 1) / 2 - (index - (sizes[layer_] - 1) / 2)

    highlight = set(highlight)
    for a, b, files in graph.edges:
        (x0, y0), (x1, y1) = xy(a), xy(b)
        strong = a in highlight and b in highlight
        # an edge through an input function (no files resolved) is dotted and faint
        ax.annotate("", xy=(x1 - 0.45, y1), xytext=(x0 + 0.45, y0),
                    arrowprops=dict(arrowstyle="-|>", lw=0.5 + 0.15 * min(len(files), 6),
                                    linestyle="-" if files else ":",
                                    color="#444444" if strong else "#bbbbbb",
                                    alpha=(0.9 if strong else 0.5) if files else 0.3, shrinkA=0, shrinkB=0))
    for rule in graph.rules:
        x, y = xy(rule)
        colour = _CHAPTER_COLOURS.get(_chapter(rule), "#555555")
        on = rule in highlight
        ax.add_patch(FancyBboxPatch((x - 0.45, y - 0.3), 0.9, 0.6, boxstyle="round,pad=0.01,rounding_size=0.1",
                                    facecolor=colour if on else "#f2f2f2", edgecolor=colour, lw=1.0))
        ax.text(x, y + 0.06, rule, ha="center", va="center", fontsize=4.8, color="white" if on else "#333333")
        ax.text(x, y - 0.17, f"{len(graph.outputs[rule])} output{'s' if len(graph.outputs[rule]) != 1 else ''}", ha="center", va="center", fontsize=4.2,
                color="white" if on else "#777777")
    chapters = [c for c in _CHAPTER_COLOURS if any(_chapter(r) == c for r in graph.rules)]
    ax.legend(handles=[Rectangle((0, 0), 1, 1, facecolor=_CHAPTER_COLOURS[c]) for c in chapters], labels=chapters,
              loc="lower right", fontsize=6, ncol=len(chapters), frameon=False, handlelength=1.0,
              bbox_to_anchor=(1.0, -0.04))
    ax.set_xlim(-0.5, max(sizes) + 0.5)
    ax.set_ylim(-0.6, tallest - 0.4)
    if title:
        ax.set_title(title, fontsize=9)
    return fig


def linear_analysis_steps(road: "Road", band: "Band") -> tuple[FlowStep, ...]:
    """The steps of the linear analysis (Fig 3.3) as qsusp does them, with the run's road and band.

    Parameters
    ----------
    road : Road
    band : Band
        Their values are printed in the steps.

    Returns
    -------
    tuple of FlowStep
    """
    lines = int(round((band.f_max - band.f_min) / band.df)) + 1
    return (
        FlowStep("vehicle, road and band from the configuration", "config.yaml -> qsusp.config"),
        FlowStep("state space of the model (eq 4.1, 4.5, A.1)\nor of a closed control loop (eq 2.24, 7.1)",
                 "qsusp.models / optimal / slowactive"),
        FlowStep(f"road spectrum D(f) = B1 U^(n1-1) / f^n1 (eq 3.2)\nB1 = {_num(road.roughness, 3)}, "
                 f"n1 = {_num(road.exponent, 3)}, U = {_num(road.speed)} m/s", "qsusp.road.Road.psd"),
        FlowStep(f"frequency responses H(j\u03c9) on {lines} lines,\n{_num(band.f_min)} to {_num(band.f_max)} Hz "
                 f"every {_num(band.df)} Hz (eq 3.9, 4.3, 4.4)", "qsusp.linear.frequency_response"),
        FlowStep("output PSDs |H|\u00b2 D(f); comfort weighting W2 (Fig 3.2)", "qsusp.linear.output_psd"),
        FlowStep("trapezoidal integration (eq 3.13):\nRCP, DTL, SWS (r.m.s.)", "qsusp.linear.evaluate"),
        FlowStep("tables and figures beside the thesis's; report", "rules <chapter>_tables, _figures, report_html"),
    )


def nonlinear_analysis_steps(road: "Road", profiles: dict, transient_s: float) -> tuple[FlowStep, ...]:
    """The steps of the non-linear (semi-active) analysis (Fig 3.4) as qsusp does them, with the run's values.

    Parameters
    ----------
    road : qsusp.road.Road
    profiles : dict
        ``n_profiles``, ``duration`` (s), ``sample_rate`` (Hz), ``seed`` (the ``road_profiles`` section).
    transient_s : float
        Seconds dropped before the analysis.
    """
    analysed = profiles["duration"] - transient_s
    return (
        FlowStep("vehicle, road, profiles and law from the configuration", "config.yaml -> qsusp.config"),
        FlowStep(f"{profiles['n_profiles']} road profiles: sums of sines, random phases (eq 3.3)\n"
                 f"{_num(profiles['duration'])} s at {_num(profiles['sample_rate'])} Hz, seed {profiles['seed']}, "
                 f"U = {_num(road.speed)} m/s", "qsusp.road.sine_sum_profiles"),
        FlowStep("control law split into passive part and\nsemi-active force, delivered when (x1'-x2') S.A.F. > 0",
                 "qsusp.semiactive.semiactive_law"),
        FlowStep("fixed-step Runge-Kutta integration of eq 3.14,\nevery law x profile in one batch, switching lag",
                 "qsusp.semiactive.simulate"),
        FlowStep(f"drop the first {_num(transient_s)} s; FFT of the last {_num(analysed)} s\n"
                 "to one-sided PSDs on the band's lines", "qsusp.semiactive.one_sided_psd"),
        FlowStep("W2 weighting, trapezoidal integration; RCP, DTL, SWS\naveraged over the profiles",
                 "qsusp.linear.metrics_from_psd"),
        FlowStep("tables and figures beside the thesis's; report", "rules semiactive_*, report_html"),
    )


def analysis_figure(steps: "Sequence[FlowStep]", title: str, graph: "RuleGraph", highlight: "Sequence[str]",
                    graph_title: str) -> "matplotlib.figure.Figure":
    """A flowchart (left) beside the workflow's rule graph with the rules doing that analysis highlighted (right).

    Parameters
    ----------
    steps : sequence of FlowStep
        The flowchart's boxes, top to bottom.
    title : str
        The flowchart's title.
    graph : RuleGraph
    highlight : sequence of str
        Rules drawn in colour.
    graph_title : str

    Returns
    -------
    matplotlib.figure.Figure
    """
    apply_style()
    fig, (left, right) = plt.subplots(1, 2, figsize=(11.5, 6.6), gridspec_kw={"width_ratios": [0.9, 2.1]})
    draw_flowchart(steps, title, ax=left)
    draw_graph(graph, highlight, ax=right, title=graph_title)
    fig.tight_layout()
    return fig


# ---------------------------------------------------------------------------------------------------- inerter struts


def _inerter(ax, x, y0, y1, width=0.16):
    """The inerter's symbol: a rod into a flywheel housing (two plates and a disc between them)."""
    mid = 0.5 * (y0 + y1)
    half = 0.2 * (y1 - y0)
    ax.plot([x, x], [y0, mid - half], color=_INK, lw=1.2)
    ax.plot([x, x], [mid + half, y1], color=_INK, lw=1.2)
    for y in (mid - half, mid + half):
        ax.plot([x - width, x + width], [y, y], color=_INK, lw=1.6)
    ax.add_patch(Rectangle((x - 0.7 * width, mid - 0.35 * half), 1.4 * width, 0.7 * half, facecolor="#cfd8e3",
                           edgecolor=_INK, lw=1.0))


_STRUT_ELEMENTS = {"ks": ("spring", "k_s"), "k2": ("spring", "k_2"), "cs": ("damper", "c_s"), "b": ("inerter", "b")}


def _network_size(node):
    if isinstance(node, str):
        return 1.0, 1.0
    kind, children = node
    sizes = [_network_size(c) for c in children]
    if kind == "par":
        return sum(w for w, _ in sizes), max(h for _, h in sizes)
    return max(w for w, _ in sizes), sum(h for _, h in sizes)


def _draw_network(ax, node, x0, y0, y1):
    """Draw a network in the column [x0, x0 + width] between heights y0 (wheel side) and y1 (body side)."""
    width, _ = _network_size(node)
    if isinstance(node, str):
        kind, symbol = _STRUT_ELEMENTS[node]
        x = x0 + 0.5 * width
        {"spring": _spring, "damper": _damper, "inerter": _inerter}[kind](ax, x, y0, y1)
        ax.text(x + 0.22, 0.5 * (y0 + y1), _m(symbol), fontsize=10, va="center", ha="left")
        return x
    kind, children = node
    if kind == "par":  # side by side, joined by bars at both ends over the children's terminals
        xs, x = [], x0
        for child in children:
            xs.append(_draw_network(ax, child, x, y0, y1))
            x += _network_size(child)[0]
        for y in (y0, y1):
            ax.plot([min(xs), max(xs)], [y, y], color=_INK, lw=1.2)
        return 0.5 * (min(xs) + max(xs))
    heights = [_network_size(c)[1] for c in children]  # in series, stacked, heights in proportion
    total, y, x = sum(heights), y0, x0 + 0.5 * width
    for child, h in zip(children, heights):
        top = y + (y1 - y0) * h / total
        cx = _draw_network(ax, child, x0 + 0.5 * (width - _network_size(child)[0]), y, top)
        if abs(cx - x) > 1e-9:
            for yy in (y, top):
                ax.plot([cx, x], [yy, yy], color=_INK, lw=1.2)
        y = top
    return x


def strut_diagrams(networks: Sequence, titles: Sequence[str]) -> Figure:
    """One figure of strut networks between wheel (below) and body (above), side by side.

    Parameters
    ----------
    networks : sequence
        Network trees (``qsusp.inerter.NETWORKS`` values).
    titles : sequence of str

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(1, len(networks), figsize=(2.2 * len(networks), 3.4))
    for ax, network, title in zip(np.atleast_1d(axes), networks, titles):
        width, height = _network_size(network)
        y0, y1 = 0.0, 1.2 * height
        ax.add_patch(Rectangle((-0.2, y1), width + 0.4, 0.3, facecolor="#e8e8e8", edgecolor=_INK, lw=1.2))
        ax.add_patch(Rectangle((-0.2, y0 - 0.3), width + 0.4, 0.3, facecolor="#e8e8e8", edgecolor=_INK, lw=1.2))
        ax.text(0.5 * width, y1 + 0.15, "body", ha="center", va="center", fontsize=9)
        ax.text(0.5 * width, y0 - 0.15, "wheel", ha="center", va="center", fontsize=9)
        x = _draw_network(ax, network, 0.0, y0 + 0.1, y1 - 0.1)
        for y, yy in ((y0, y0 + 0.1), (y1 - 0.1, y1)):
            ax.plot([x, x], [y, yy], color=_INK, lw=1.2)
        ax.set_title(title, fontsize=9)
        ax.set_xlim(-0.4, width + 0.6)
        ax.set_ylim(y0 - 0.5, y1 + 0.5)
        ax.set_aspect("equal")
        ax.axis("off")
    fig.tight_layout()
    return fig
