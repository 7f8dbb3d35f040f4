"""The system-type registry: one entry per kind of suspension, looked up by name (as ``scipy.signal`` windows are).

A :class:`SystemType` declares what the rest of qsusp needs to know of a kind of suspension:
its parameters (names and units), where its physical bounds sit in the config, how a batch of
its designs becomes a :class:`qsusp.linear.LinearModel` (or, for the simulated semi-active
systems, which simulator law family it is), the chapter table its designs are read from, its
report name and its plot style. The chapter 8 comparison labels its systems from here
(:func:`table_labels`), the best designs and the `after` chapter build their structures from
here (:func:`structure`), and :func:`fixed_designs` gives any study (the operating envelope)
the published or best designs of a type as plain parameter dicts.

Adding a system type: write its model builder (a function ``(vehicle, **parameters) ->
LinearModel`` broadcasting over arrays), :func:`register` a :class:`SystemType` naming its
parameters, bounds and table, and list it where a study takes its systems from.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from dataclasses import dataclass, field

import numpy as np

from .linear import reshape_batch

if TYPE_CHECKING:
    from collections.abc import Callable, Mapping, Sequence
    import pandas as pd
    from .linear import Band, LinearModel, Metrics
    from .road import Road
    from .search.problems import Bounds
    from .vehicle import QuarterCar

__all__ = ["SystemType", "SYSTEM_TYPES", "THESIS_TYPES", "register", "get_system", "table_labels", "build_model", "structure",
           "bounds_for", "fixed_designs", "best_design_types", "plot_style", "comparison_systems"]


@dataclass(frozen=True)
class SystemType:
    """One kind of suspension.

    Attributes
    ----------
    name : str
        Registry key.
    label : str
        Report name (the type label of Figs 8.1-8.3 and of the `after` chapter).
    parameters : tuple of (str, str)
        Parameter names and units, in the order of a design vector.
    build : callable or None
        ``(vehicle, **parameters) -> LinearModel`` (parameters broadcast as arrays); None for the
        simulated types, which name their simulator law family in ``law_family`` instead.
    table : str or None
        The result table (``<outdir>/tables/<table>.csv``) its designs are read from.
    bounds : tuple of str
        Config path to the section of the parameters' bounds (``{name: {min, max}}``), if any.
    style : dict
        Matplotlib keyword arguments of its curves and markers.
    law_family : str
        ``qsusp.semiactive`` law family of a simulated type.
    adjustable : callable or None
        ``(vehicle, design, grids) -> (candidates, adapts)``: the tunings an adjustable version of a design can
        take (a dict of parameter arrays broadcasting to a batch, the design's own values where they are fixed)
        and what it retunes, in words; ``grids`` holds the envelope's candidate grids (``gamma``: damping
        ratios; ``q1``, ``q2``: the full-state sweep's weights). None: the type has no adjustable version.
    preview : str
        The parameter that is a preview time (s) set by a road sensor a fixed distance ahead of the wheel
        (tau = d / U, so it changes with the speed); empty for types without preview.
    """

    name: str
    label: str
    parameters: tuple
    build: object = None
    table: str = None
    bounds: tuple = ()
    style: dict = field(default_factory=dict)
    law_family: str = ""
    adjustable: object = None
    preview: str = ""

    @property
    def parameter_names(self):
        return tuple(name for name, _ in self.parameters)


#: name -> SystemType, in the order of the thesis's chapters, then the types beyond it.
SYSTEM_TYPES = {}

#: The thesis's types, in chapter 8's order.
THESIS_TYPES = ("passive", "passive_light_wheel", "active_full", "active_limited", "semiactive_full",
                "semiactive_limited", "semiactive_damper", "slowactive")


def register(system_type: SystemType) -> SystemType:
    """Add a type to :data:`SYSTEM_TYPES` (a name may be registered once).

    Parameters
    ----------
    system_type : SystemType
        The entry; its name must not be registered yet.
    """
    if system_type.name in SYSTEM_TYPES:
        raise ValueError(f"system type {system_type.name!r} is registered already")
    SYSTEM_TYPES[system_type.name] = system_type
    return system_type


def get_system(name: str) -> SystemType:
    """The registered type of a name (``ValueError`` naming the known ones otherwise).

    Parameters
    ----------
    name : str
        A registered system type.
    """
    if name not in SYSTEM_TYPES:
        raise ValueError(f"unknown system type {name!r}; known: {', '.join(SYSTEM_TYPES)}")
    return SYSTEM_TYPES[name]


def table_labels(names: Sequence[str] | None = None) -> dict[str, str]:
    """Result table -> report label of the registered types that read a table (chapter 8's ``SYSTEM_TABLES``).

    Parameters
    ----------
    names : sequence of str, optional
        Types to include (default: every type with a table).
    """
    chosen = SYSTEM_TYPES.values() if names is None else [get_system(n) for n in names]
    return {t.table: t.label for t in chosen if t.table}


def build_model(name: str, vehicle: QuarterCar, **parameters: float | np.ndarray) -> LinearModel:
    """A LinearModel batch of designs of a type.

    Parameters
    ----------
    name : str
        A registered system type.
    vehicle : QuarterCar
    **parameters : float or array
        The type's parameters by name (arrays broadcast to a batch).
    """
    t = get_system(name)
    if t.build is None:
        raise ValueError(f"system type {name!r} has no registered linear model"
                         + (f" (it is simulated: law family {t.law_family})" if t.law_family else ""))
    return t.build(vehicle, **parameters)


def structure(name: str, vehicle: QuarterCar, road: Road, band: Band) -> Callable[[np.ndarray], Metrics]:
    """X (n, p) -> Metrics of a linear type's designs, for :func:`qsusp.search.best_designs`.

    Parameters
    ----------
    name : str
        A registered system type.
    vehicle : QuarterCar
    road : Road
    band : Band
    """
    from .search import linear_structure

    names = get_system(name).parameter_names
    return linear_structure(lambda X: build_model(name, vehicle, **{p: X[:, k] for k, p in enumerate(names)}),
                            road, band)


def bounds_for(name: str, config: Mapping) -> Bounds:
    """The :class:`qsusp.search.Bounds` of a type's parameters from the config section it names.

    Parameters
    ----------
    name : str
        A registered system type.
    config : mapping
        The validated configuration holding the type's bounds section.
    """
    from .search import Bounds

    t = get_system(name)
    if not t.bounds:
        raise ValueError(f"system type {name!r} declares no bounds section")
    section = config
    for key in t.bounds:
        section = section[key]
    names = t.parameter_names
    return Bounds(names, np.array([section[p]["min"] for p in names], dtype=float),
                  np.array([section[p]["max"] for p in names], dtype=float))


def fixed_designs(name: str, frame: pd.DataFrame,
                  rows: Sequence[tuple[str, int]] | None = None) -> list[tuple[str, dict]]:
    """The designs of a type in a result table, as (label, parameter dict) pairs (e.g. for the envelope).

    Parameters
    ----------
    name : str
    frame : DataFrame
        The type's result table (:attr:`SystemType.table`), with ``group``, ``no`` and the parameter columns;
        for the inerter table, rows of other layouts are left out.
    rows : sequence of (group, no), optional
        Only these rows.

    Returns
    -------
    list of (str, dict)
    """
    t = get_system(name)
    if "layout" in frame.columns:
        frame = frame[frame["layout"] == t.name.removeprefix("inerter_")]
    if "targets_met" in frame.columns:
        frame = frame[frame["targets_met"].astype(bool)]
    chosen = None if rows is None else {(g, int(n)) for g, n in rows}
    out = []
    for _, r in frame.iterrows():
        if chosen is None or (r["group"], int(r["no"])) in chosen:
            out.append((f"{t.label} ({r['group']}){int(r['no'])}", {p: float(r[p]) for p in t.parameter_names}))
    return out


def best_design_types() -> list[SystemType]:
    """The thesis's types whose designs are the four gains k1..k4 of an active law (chapters 5-7): those with a
    best-design table (``table_<t>_best.csv``), in chapter 8's order.

    Returns
    -------
    list of SystemType
    """
    gains = tuple(name for name, _ in _GAINS)
    return [SYSTEM_TYPES[n] for n in THESIS_TYPES if SYSTEM_TYPES[n].parameter_names == gains and SYSTEM_TYPES[n].table]


def plot_style(name: str) -> dict:
    """Matplotlib keyword arguments of a type's curves.

    Parameters
    ----------
    name : str
        A registered system type.
    """
    return dict(get_system(name).style)


def _passive(vehicle, ks, cs):
    from .models import two_mass

    return two_mass(vehicle, ks, cs, name="passive quarter car")


def _full_state(vehicle, k1, k2, k3, k4):
    from .models import two_mass

    return two_mass(vehicle, gains=np.stack(np.broadcast_arrays(k1, k2, k3, k4), axis=-1), road_relative=True,
                    name="full-state active quarter car")


def _limited_state(vehicle, k1, k2, k3, k4):
    from .models import two_mass

    return two_mass(vehicle, gains=np.stack(np.broadcast_arrays(k1, k2, k3, k4), axis=-1),
                    name="limited-state active quarter car")


def _strut(layout):
    def build(vehicle, **parameters):
        from .inerter import strut_model

        return strut_model(vehicle, layout, **parameters)

    return build


def _preview(vehicle, q1, q2, preview_s):
    from .preview import PreviewLaws, preview_model

    q1, q2, tau = np.broadcast_arrays(*(np.atleast_1d(np.asarray(v, dtype=float)) for v in (q1, q2, preview_s)))
    law_of = PreviewLaws(vehicle)  # the feedback does not depend on the preview: one solution per pair of weights
    flat = preview_model(vehicle, [law_of(a, b, t) for a, b, t in zip(q1.ravel(), q2.ravel(), tau.ravel())])
    return reshape_batch(flat, q1.shape)


def _strut_candidates(vehicle, design, grids):
    """An adjustable damper in the strut: the damping ratios of the grid on the strut's main spring ks."""
    from .vehicle import damping_coefficient

    others = ", ".join(p for p in design if p not in ("cs",))
    return (design | {"cs": np.concatenate([[design["cs"]], damping_coefficient(grids["gamma"], design["ks"],
                                                                                  vehicle.body_mass)])},
            f"damping ({others} fixed)")


def _preview_candidates(vehicle, design, grids):
    """The preview law's weights retuned: the design's own, then the full-state sweep's weights."""
    return (design | {"q1": np.concatenate([[design["q1"]], grids["q1"]]),
                      "q2": np.concatenate([[design["q2"]], grids["q2"]])},
            "weights of the optimal preview law (the sensor's distance fixed)")


_GAINS = (("k1", "N/m"), ("k2", "N/m"), ("k3", "N s/m"), ("k4", "N s/m"))

# The thesis's systems (chapters 4-7), in chapter 8's order and with its labels.
register(SystemType("passive", "passive, mw/mb = 0.2", (("ks", "N/m"), ("cs", "N s/m")), _passive, "table_4_1",
                    ("inerter", "bounds"), {"color": "k", "marker": "o"}))
register(SystemType("passive_light_wheel", "passive, mw/mb = 0.125", (("ks", "N/m"), ("cs", "N s/m")), _passive,
                    "table_4_2", ("inerter", "bounds"), {"color": "0.5", "marker": "o"}))
register(SystemType("active_full", "active, full state", _GAINS, _full_state, "table_5_1", (),
                    {"color": "tab:red", "marker": "s"}))
register(SystemType("active_limited", "active, limited state", _GAINS, _limited_state, "table_5_2", (),
                    {"color": "tab:orange", "marker": "s"}))
register(SystemType("semiactive_full", "semi-active, full state", _GAINS, None, "table_6_1", (),
                    {"color": "tab:blue", "marker": "^"}, law_family="full_state"))
register(SystemType("semiactive_limited", "semi-active, limited state", _GAINS, None, "table_6_2", (),
                    {"color": "tab:cyan", "marker": "^"}, law_family="limited_state"))
register(SystemType("semiactive_damper", "semi-active, limited state + damper", _GAINS, None, "table_6_3", (),
                    {"color": "tab:purple", "marker": "^"}, law_family="limited_state_damper"))
# (the slow-active law acts through each row's own printed spring and damper: qsusp.slowactive.slow_active builds it)
register(SystemType("slowactive", "slow-active (4 Hz)", _GAINS, None, "table_7_1", (),
                    {"color": "tab:green", "marker": "D"}))


def _register_inerters():
    from .inerter import LAYOUTS

    units = {"ks": "N/m", "cs": "N s/m", "b_kg": "kg", "k2": "N/m"}
    markers = {"parallel": "v", "series": "<", "damper_series_k2b": ">", "spring_series_cb": "P"}
    for layout in LAYOUTS.values():
        if layout.name == "conventional":
            continue
        register(SystemType(f"inerter_{layout.name}", f"inerter strut {layout.network}",
                            tuple((p, units[p]) for p in layout.parameters), _strut(layout.name), "inerter_best",
                            ("inerter", "bounds"), {"color": "tab:brown", "marker": markers.get(layout.name, "x"),
                                                    "linestyle": "--"}, adjustable=_strut_candidates))


_register_inerters()
register(SystemType("preview", "active, full state with preview",
                    (("q1", "-"), ("q2", "-"), ("preview_s", "s")), _preview, "preview_best", (),
                    {"color": "tab:pink", "marker": "*"}, adjustable=_preview_candidates, preview="preview_s"))


def comparison_systems(tables: dict, inerter: pd.DataFrame | None = None, preview_best: pd.DataFrame | None = None,
                       tolerance: float | None = None) -> pd.DataFrame:
    """Every system of the registered types in one long table, for an RCP-DTL comparison as Figs 8.1-8.3.

    Parameters
    ----------
    tables : dict
        Result table name (a registered type's :attr:`SystemType.table`) -> DataFrame with ``group, no, rcp,
        dtl_n, sws_cm`` (the chapters' tables).
    inerter : DataFrame, optional
        ``inerter_best.csv``: each layout's rows with targets met become systems of its ``inerter_<layout>`` type.
    preview_best : DataFrame, optional
        ``preview_best.csv``: rows with targets met become ``preview`` systems, labelled with their preview.
    tolerance : float, optional
        Keep only systems within this relative tolerance of their group's working space (``compare.on_target``).

    Returns
    -------
    DataFrame
        ``type, label, group, no, rcp, dtl_n, sws_cm`` in the registry's order.
    """
    import pandas as pd

    from .compare import on_target

    by_table = {t.table: t for t in SYSTEM_TYPES.values() if t.table}
    frames = []
    for table, frame in tables.items():
        t = by_table[table]
        frames.append(frame[["group", "no", "rcp", "dtl_n", "sws_cm"]].assign(type=t.name, label=t.label))
    if inerter is not None:
        met = inerter[inerter["targets_met"].astype(bool) & (inerter["layout"] != "conventional")]
        for layout, part in met.groupby("layout", sort=False):
            t = get_system(f"inerter_{layout}")
            frames.append(part[["group", "no", "rcp", "dtl_n", "sws_cm"]].assign(type=t.name, label=t.label))
    if preview_best is not None:
        met = preview_best[preview_best["targets_met"].astype(bool)]
        t = get_system("preview")
        for tau, part in met.groupby("preview_s", sort=True):
            frames.append(part[["group", "no", "rcp", "dtl_n", "sws_cm"]].assign(
                type=t.name, label=f"{t.label} {tau:g} s"))
    out = pd.concat(frames, ignore_index=True)[["type", "label", "group", "no", "rcp", "dtl_n", "sws_cm"]]
    if tolerance is not None:
        out = out[on_target(out, tolerance)].reset_index(drop=True)
    return out
