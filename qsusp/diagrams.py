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

import re
from dataclasses import dataclass, field

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Rectangle  # noqa: E402

from .plotting import apply_style  # noqa: E402

__all__ = [
    "Mass", "Element", "FilterBlock", "ModelDiagram", "draw_model", "diagram_labels",
    "active_diagram", "passive_diagram", "absorber_diagram", "slow_active_diagram", "appendix_diagram",
    "ELEMENT_KINDS",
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
        Left edge, in mass widths; ``width`` is its width in the same units.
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
    """The band-limiting filter feeding an actuator (Fig 7.1): its transfer function and values."""

    actuator: str          # symbol of the element it drives
    text: str              # transfer function (mathtext)
    value: str = ""
    signal_in: str = "u"
    signal_out: str = "u'"


@dataclass(frozen=True)
class ModelDiagram:
    """A quarter-car model to draw: masses, elements, an optional filter, and notes under it."""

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


def diagram_labels(diagram):
    """Every 'symbol = value' label a diagram shows (what :func:`draw_model` writes), in drawing order."""
    labels = [_label(m.symbol, m.value) for m in diagram.masses]
    for e in diagram.elements:
        labels.append(_label(e.symbol, e.value))
        if e.kind == "spring+actuator":
            labels.append(_label(e.actuator_symbol, e.actuator_value))
    if diagram.filter is not None:
        labels.append(diagram.filter.value)
    return [label for label in labels if label]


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


def draw_model(diagram):
    """Draw a :class:`ModelDiagram`: masses as boxes on a road, the elements between them, every label.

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

    lines = [_label(m.symbol, m.value) + (f"  ({m.name})" if m.name else "") for m in diagram.masses]
    for e in diagram.elements:
        lines.append(_label(e.symbol, e.value))
        if e.kind == "spring+actuator":
            lines.append(_label(e.actuator_symbol, e.actuator_value))
    if diagram.filter is not None and diagram.filter.value:
        lines.append(diagram.filter.value)
    if diagram.road_value:
        lines.append(f"road {_m(diagram.road)}: {diagram.road_value}")
    side.text(0.0, 1.0, "\n".join(lines), ha="left", va="top", fontsize=8.5, color=_VALUE, linespacing=1.6,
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


def active_diagram(vehicle, road=None):
    """Fig 2.1: the quarter car with an ideal actuator force u between wheel and body (eq 2.23)."""
    return ModelDiagram(
        "Quarter car active suspension system (eq 2.23)", _wheel_body(vehicle),
        (*_tyre(vehicle), Element("actuator", "wheel", "body", "u", "-K x (optimal state feedback), N")),
        road_value=_road_value(road),
        notes=("$m_w\\ddot{x}_1 = K_t(x_0 - x_1) - u$,  $m_b\\ddot{x}_2 = u$",
               f"$K_t/m_w$ = {_num(vehicle.tyre_stiffness / vehicle.wheel_mass)} s$^{{-2}}$"))


def passive_diagram(vehicle, mass_ratios=(), road=None):
    """Fig 4.1: the two-mass passive system (eq 4.1), Ks and Cs varied over the chapter's maps."""
    ratios = ", ".join(f"{_num(r * vehicle.body_mass)} kg ($m_w/m_b$ = {_num(r, 3)})" for r in mass_ratios)
    return ModelDiagram(
        "Quarter car passive suspension system (eq 4.1)", _wheel_body(vehicle, wheel_value=None),
        (*_tyre(vehicle), Element("spring", "wheel", "body", "K_s", "$m_b(2\\pi f_n)^2$, varied"),
         Element("damper", "wheel", "body", "C_s", "$2\\gamma\\sqrt{K_s m_b}$, varied")),
        road_value=_road_value(road),
        notes=(f"mass ratios studied: $m_w$ = {ratios}",) if ratios else ())


def absorber_diagram(vehicle, absorber_ratios=(), design=None, road=None):
    """Fig 4.12: the three-mass system, a damped absorber ma on the wheel (eq 4.5).

    Parameters
    ----------
    design : dict, optional
        ``absorber_ratio``, ``ks``, ``cs``, ``ka``, ``ca`` of one least-DTL design to print (the run's
        comparison system); without it the elements are labelled as searched.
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


def slow_active_diagram(vehicle, cutoff_hz, filter_damping, ks=None, cs=None, road=None):
    """Fig 7.1: the slow-active system, actuator in series with Ks, damper Cs, band-limiting filter (eq 7.1, 7.2)."""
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


def appendix_diagram(values, std_errors, configured=None, band=None, ks_range=None):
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
