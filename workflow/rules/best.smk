# Best designs: for every design row of Tables 5.1-7.1, the least-RCP law of the row's structure that meets the
# row's SWS and DTL, by constrained optimisation within physical bounds (beyond the thesis's weight families).

# The tables come from the system-type registry (qsusp.systems.best_design_types: the thesis's gain-law types, in
# chapter 8's order): the linear laws (5_1, 5_2, 7_1) and the semi-active families (6_1, 6_2, 6_3).
from qsusp.systems import best_design_types as _best_design_types

BEST_LINEAR = [t.table.removeprefix("table_") for t in _best_design_types() if not t.law_family]
BEST_SEMIACTIVE = [t.table.removeprefix("table_6_") for t in _best_design_types() if t.law_family]
#: table id -> its best-designs table (read by the envelope and compare chapters)
BEST_TABLES = {t.table.removeprefix("table_"): out(f"tables/{t.table}_best.csv") for t in _best_design_types()}


rule best_linear:
    input:
        thesis=f"{THESIS}/table_{{t}}.csv",
        weight_family=out("tables/table_{t}.csv"),
    output:
        out("tables/table_{t}_best.csv"),
    wildcard_constraints:
        t="|".join(BEST_LINEAR),
    benchmark:
        bench("best_linear", ["t"]),
    log:
        log_path("best_linear_{t}"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        best=pick("best", "linear", "bounds.active", "bounds.slowactive", "sws_rtol", "dtl_rtol", "corrected_targets",
                  "starts", "dominance_rtol"),
        filter=pick("slowactive", "design_cutoff_hz", "filter_damping"),
        qsusp_code=library_code("best_linear.py"),
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/best_linear.py"


rule best_semiactive:
    input:
        kernel=SIMULATOR_KERNEL,
        profiles=out("road/profiles.csv"),
        thesis=f"{THESIS}/table_6_{{n}}.csv",
        weight_family=out("tables/table_6_{n}.csv"),
    output:
        out("tables/table_6_{n}_best.csv"),
    wildcard_constraints:
        n="|".join(BEST_SEMIACTIVE),
    benchmark:
        bench("best_semiactive", ["n"]),
    log:
        log_path("best_semiactive_{n}"),
    params:
        vehicle=config["vehicle"],
        band=config["band"],
        best=pick("best", "semiactive", "bounds.active", "sws_rtol", "dtl_rtol", "corrected_targets", "starts",
                  "confidence", "dominance_rtol"),
        simulation=pick("semiactive", "lag", "time_constant", "substeps", "transient"),
        qsusp_code=library_code("best_semiactive.py"),
    threads: NUMBA_THREADS
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/best_semiactive.py"


rule best_bounds:
    output:
        out("tables/best_bounds.csv"),
    benchmark:
        bench("best_bounds"),
    log:
        log_path("best_bounds"),
    params:
        bounds=config["best"]["bounds"],
        qsusp_code=library_code("best_bounds.py"),
    script:
        f"{SCRIPTS}/best_bounds.py"


REPORT_INPUTS["best"] = list(BEST_TABLES.values()) + [out("tables/best_bounds.csv"), out("tables/table_6_3_check.csv")]


rule best:
    input:
        REPORT_INPUTS["best"],
