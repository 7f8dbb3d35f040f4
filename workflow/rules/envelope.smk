# Beyond the thesis: every system over ISO 8608 road classes and speeds, with ISO 2631-1 comfort, fixed against adaptive.

ENVELOPE_THESIS = {name: f"{THESIS}/{name}.csv" for name in
                   ("table_4_1", "table_4_2", "table_5_1", "table_5_2", "table_6_1", "table_6_2", "table_6_3",
                    "table_7_1")}
# Best designs of the best-designs chapter (when its rules define BEST_TABLES): their (c)2 rows join the study.
ENVELOPE_BEST = {f"best_{t}": path for t, path in BEST_TABLES.items()} if "BEST_TABLES" in globals() else {}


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
    script:
        f"{SCRIPTS}/envelope_standards.py"


rule envelope_study:
    input:
        **ENVELOPE_THESIS,
        **ENVELOPE_BEST,
        sweep_full=out("active/sweep_full.csv"),
        sweep_limited=out("active/sweep_limited.csv"),
        semiactive_sweep=out("semiactive/sweep.csv"),
        slowactive_sweep=out("slowactive/sweep_4hz.csv"),
        absorber=out("tables/absorber_gain.csv"),
        appendix=out("tables/adjustable_summary.json"),
    output:
        envelope=out("tables/envelope.csv"),
        choices=out("envelope/adaptive_choices.csv"),
        summary=out("tables/envelope_summary.json"),
        systems=out("tables/envelope_systems.csv"),
        gains=out("tables/envelope_gains.csv"),
    benchmark:
        bench("envelope_study"),
    log:
        log_path("envelope_study"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        profiles=config["road_profiles"],
        semiactive=config["semiactive"],
        slowactive=config["slowactive"],
        passive=config["passive"],
        adjustable=config["adjustable"],
        envelope=config["envelope"],
    script:
        f"{SCRIPTS}/envelope_study.py"


ENVELOPE_FIGURES = [f"fig_env_{n}" for n in range(1, 6)]


rule envelope_figures:
    input:
        envelope=out("tables/envelope.csv"),
        weightings=out("tables/weightings.csv"),
        road_classes=out("tables/road_classes.csv"),
    output:
        **{name: out(f"figures/{name}.png") for name in ENVELOPE_FIGURES},
    benchmark:
        bench("envelope_figures"),
    log:
        log_path("envelope_figures"),
    params:
        road=config["road"],
        envelope=config["envelope"],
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
    *[out(f"figures/{name}.png") for name in ENVELOPE_FIGURES],
]


rule envelope:
    input:
        REPORT_INPUTS["envelope"],
