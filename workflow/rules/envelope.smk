# Beyond the thesis: every system over ISO 8608 road classes and speeds, with ISO 2631-1 comfort, fixed against adaptive.

ENVELOPE_THESIS = {name: f"{THESIS}/{name}.csv" for name in
                   ("table_4_1", "table_4_2", "table_5_1", "table_5_2", "table_6_1", "table_6_2", "table_6_3",
                    "table_7_1")}
# Best designs of the best-designs chapter (when its rules define BEST_TABLES and envelope.best_designs is on):
# their (c)2 rows join the study.
ENVELOPE_BEST = ({f"best_{t}": path for t, path in BEST_TABLES.items()}
                 if "BEST_TABLES" in globals() and config["envelope"]["best_designs"] else {})
# The registered system types with an adjustable version (qsusp.systems: the inerter struts, the preview law), when
# envelope.registry_designs is on: their result tables (written by the `after` chapter) are inputs.
from qsusp.systems import SYSTEM_TYPES as _SYSTEM_TYPES

ENVELOPE_REGISTRY = ({f"registry_{t.table}": out(f"tables/{t.table}.csv") for t in _SYSTEM_TYPES.values()
                      if t.adjustable is not None and t.table}
                     if config["envelope"]["registry_designs"] else {})


rule envelope_standards:
    input:
        tabulated="workflow/resources/standards/weighting_values.csv",
    output:
        weightings=out("tables/weightings.csv"),
        check=out("tables/weighting_check.csv"),
        road_classes=out("tables/road_classes.csv"),
    benchmark:
        bench("envelope_standards"),
    log:
        log_path("envelope_standards"),
    params:
        road=config["road"],
        band=config["band"],
        waviness=config["envelope"]["waviness"],
        qsusp_code=library_code("envelope_standards.py"),
    script:
        f"{SCRIPTS}/envelope_standards.py"


# The other chapters' outputs the configured system types need (candidate laws, the absorber, the appendix car).
_ENVELOPE_TYPES = {system["type"] for system in config["envelope"]["systems"]}
_ENVELOPE_NEEDS = {
    "sweep_full": ({"active_full"}, out("active/sweep_full.csv")),
    "sweep_limited": ({"active_limited"}, out("active/sweep_limited.csv")),
    "semiactive_sweep": ({"semiactive"}, out("semiactive/sweep.csv")),
    "slowactive_sweep": ({"slowactive"}, out("slowactive/sweep_4hz.csv")),
    "absorber": ({"absorber"}, out("tables/absorber_gain.csv")),
    "appendix": ({"standard", "switched"}, out("tables/adjustable_summary.json")),
}
_BEST_NEEDS = {"5_1": "sweep_full", "5_2": "sweep_limited", "6_1": "semiactive_sweep", "6_2": "semiactive_sweep",
               "6_3": "semiactive_sweep", "7_1": "slowactive_sweep"}
# (the registered types' candidates: the struts' damping grid, the preview law's weights of the full-state sweep)
ENVELOPE_INPUTS = {name: path for name, (types, path) in _ENVELOPE_NEEDS.items()
                   if types & _ENVELOPE_TYPES or any(_BEST_NEEDS[key[len("best_"):]] == name for key in ENVELOPE_BEST)
                   or (name == "sweep_full" and ENVELOPE_REGISTRY)}


rule envelope_study:
    input:
        kernel=SIMULATOR_KERNEL,
        **ENVELOPE_THESIS,
        **ENVELOPE_BEST,
        **ENVELOPE_INPUTS,
        **ENVELOPE_REGISTRY,
    output:
        envelope=out("tables/envelope.csv"),
        choices=out("envelope/adaptive_choices.csv"),
        summary=out("tables/envelope_summary.json"),
        systems=out("tables/envelope_systems.csv"),
        gains=out("tables/envelope_gains.csv"),
        bands=out("tables/envelope_bands.csv"),
    benchmark:
        bench("envelope_study"),
    log:
        log_path("envelope_study"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        profiles=pick("road_profiles", "n_profiles", "duration", "sample_rate", "seed"),
        semiactive=pick("semiactive", "lag", "time_constant", "substeps", "transient"),
        slowactive=pick("slowactive", "design_cutoff_hz", "filter_damping"),
        passive=pick("passive", "absorber_comparison", "mass_ratios"),
        adjustable=pick("adjustable", "switch_stiffnesses", "vehicle"),
        # best_designs and registry_designs choose inputs (the best and registered types' tables), not values the
        # script reads
        envelope=pick("envelope", "adapt_comfort", "band", "candidates", "classes", "contact_max_p_lift", "hold_dtl",
                      "linear_points", "speeds", "statistics", "sws_limit_cm", "systems", "thesis_road",
                      "travel_limit_cm", "waviness", "registry_row", "preview_distance_m"),
        qsusp_code=library_code("envelope_study.py"),
    threads: NUMBA_THREADS
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/envelope_study.py"


ENVELOPE_FIGURES = [f"fig_env_{n}" for n in range(1, 6)]


rule envelope_figures:
    input:
        envelope=out("tables/envelope.csv"),
        weightings=out("tables/weightings.csv"),
        road_classes=out("tables/road_classes.csv"),
    output:
        **figure_outputs("envelope", ENVELOPE_FIGURES),
    benchmark:
        bench("envelope_figures"),
    log:
        log_path("envelope_figures"),
    params:
        road=config["road"],
        envelope=pick("envelope", "travel_limit_cm"),
        qsusp_code=library_code("envelope_figures.py"),
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/envelope_figures.py"


REPORT_INPUTS["envelope"] = [
    out("tables/weightings.csv"),
    out("tables/weighting_check.csv"),
    out("tables/road_classes.csv"),
    out("tables/envelope.csv"),
    out("tables/envelope_gains.csv"),
    out("tables/envelope_summary.json"),
    out("tables/envelope_systems.csv"),
    out("tables/envelope_bands.csv"),
    *[out(f"figures/{name}.png") for name in ENVELOPE_FIGURES],
]


rule envelope:
    input:
        REPORT_INPUTS["envelope"],
