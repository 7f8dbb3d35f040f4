# Chapter 8 (comparison of all systems) and the quantitative claims of chapters 8 and 9.
# Reads the other chapters' output tables (their file and column contracts); recomputes none of their systems.

# The thesis's system types' tables, from the registry (qsusp.systems, chapter 8's order), and the absorber comparison.
from qsusp.systems import SYSTEM_TYPES as _TYPES, THESIS_TYPES as _THESIS_TYPES

COMPARE_TABLES = {
    **{_TYPES[name].table: out(f"tables/{_TYPES[name].table}.csv") for name in _THESIS_TYPES},
    "absorber_gain": out("tables/absorber_gain.csv"),
}
#: The same systems with qsusp's best designs (best chapter) in place of the chapters' weight-family designs.
COMPARE_BEST_TABLES = {**COMPARE_TABLES, **{f"table_{t}": path for t, path in BEST_TABLES.items()}}


rule compare_ratios:
    input:
        thesis=f"{THESIS}/ch8_ratios.csv",
        table_4_1=out("tables/table_4_1.csv"),
    output:
        ratios=out("tables/ch8_ratios.csv"),
        scaling=out("tables/ch8_scaling.csv"),
    benchmark:
        bench("compare_ratios"),
    log:
        log_path("compare_ratios"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        factor=config["compare"]["scaling_factor"],
        qsusp_code=library_code("compare_ratios.py"),
    script:
        f"{SCRIPTS}/compare_ratios.py"


rule compare_claims:
    input:
        **COMPARE_TABLES,
        table_4_3=out("tables/table_4_3.csv"),
        slowactive_bandwidth=out("tables/slowactive_bandwidth.csv"),
        slowactive_comparison=out("tables/slowactive_comparison.csv"),
        ch8_ratios=out("tables/ch8_ratios.csv"),
        ch8_scaling=out("tables/ch8_scaling.csv"),
        adjustable_strategy=out("tables/adjustable_strategy.csv"),
    output:
        out("tables/claims.csv"),
    benchmark:
        bench("compare_claims"),
    log:
        log_path("compare_claims"),
    params:
        claims=config["compare"]["claims"],
        vehicle=config["vehicle"],
        met_only=[],
        qsusp_code=library_code("compare_claims.py"),
    script:
        f"{SCRIPTS}/compare_claims.py"


# The same claims decided on qsusp's best designs (rows that meet their targets) in place of the weight-family ones.
use rule compare_claims as compare_claims_best with:
    input:
        **COMPARE_BEST_TABLES,
        table_4_3=out("tables/table_4_3.csv"),
        slowactive_bandwidth=out("tables/slowactive_bandwidth.csv"),
        slowactive_comparison=out("tables/slowactive_comparison.csv"),
        ch8_ratios=out("tables/ch8_ratios.csv"),
        ch8_scaling=out("tables/ch8_scaling.csv"),
        adjustable_strategy=out("tables/adjustable_strategy.csv"),
    output:
        out("tables/claims_best.csv"),
    benchmark:
        bench("compare_claims_best")
    log:
        log_path("compare_claims_best"),
    params:
        claims=config["compare"]["claims"],
        vehicle=config["vehicle"],
        met_only=[f"table_{t}" for t in BEST_TABLES],
        qsusp_code=library_code("compare_claims.py"),


rule compare_systems:
    input:
        **COMPARE_TABLES,
    output:
        out("tables/ch8_systems.csv"),
    benchmark:
        bench("compare_systems"),
    log:
        log_path("compare_systems"),
    params:
        sws_tol=config["compare"]["claims"]["sws_tol"],
        met_only=[],
        qsusp_code=library_code("compare_systems.py"),
    script:
        f"{SCRIPTS}/compare_systems.py"


use rule compare_systems as compare_systems_best with:
    input:
        **COMPARE_BEST_TABLES,
    output:
        out("tables/ch8_systems_best.csv"),
    benchmark:
        bench("compare_systems_best")
    log:
        log_path("compare_systems_best"),
    params:
        sws_tol=config["compare"]["claims"]["sws_tol"],
        met_only=[f"table_{t}" for t in BEST_TABLES],
        qsusp_code=library_code("compare_systems.py"),


COMPARE_FIGURES = ["fig_8_1", "fig_8_2", "fig_8_3"]


rule compare_figures:
    input:
        systems=out("tables/ch8_systems.csv"),
        systems_best=out("tables/ch8_systems_best.csv"),
        absorber_gain=out("tables/absorber_gain.csv"),
    output:
        **figure_outputs("compare", COMPARE_FIGURES),
    benchmark:
        bench("compare_figures"),
    log:
        log_path("compare_figures"),
    params:
        qsusp_code=library_code("compare_figures.py"),
    script:
        f"{SCRIPTS}/compare_figures.py"


REPORT_INPUTS["compare"] = [
    out("tables/ch8_systems.csv"),
    out("tables/ch8_systems_best.csv"),
    out("tables/ch8_ratios.csv"),
    out("tables/ch8_scaling.csv"),
    out("tables/claims.csv"),
    out("tables/claims_best.csv"),
] + [out(f"figures/{name}.png") for name in COMPARE_FIGURES]


rule compare:
    input:
        REPORT_INPUTS["compare"],
