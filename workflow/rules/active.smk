# Chapters 2 and 5: optimal full- and limited-state active suspensions.

ACTIVE_TABLES = ["table_5_1", "table_5_2"]
ACTIVE_FIGURES = [f"fig_5_{n}" for n in range(1, 11)]
ACTIVE_PARAMS = dict(vehicle=config["vehicle"], road=config["road"], band=config["band"])


rule active_ch2:
    input:
        thesis=f"{THESIS}/ch2_examples.yaml",
    output:
        out("tables/ch2_examples.json"),
    benchmark:
        bench("active_ch2"),
    log:
        log_path("active_ch2"),
    params:
        **ACTIVE_PARAMS,
        active=pick("active", "example_weights", "example_road", "thesis_pi", "alpha", "gtol"),
        qsusp_code=library_code("active_ch2.py"),
    script:
        f"{SCRIPTS}/active_ch2.py"


rule active_check:
    input:
        table_5_1=f"{THESIS}/table_5_1.csv",
        table_5_2=f"{THESIS}/table_5_2.csv",
    output:
        table_5_1=out("tables/table_5_1_check.csv"),
        table_5_2=out("tables/table_5_2_check.csv"),
        stationarity=out("tables/table_5_2_stationarity.csv"),
    benchmark:
        bench("active_check"),
    log:
        log_path("active_check"),
    params:
        **ACTIVE_PARAMS,
        active=pick("active", "alpha", "limited_form", "stationarity_alphas"),
        qsusp_code=library_code("active_check.py"),
    script:
        f"{SCRIPTS}/active_check.py"


rule active_sweep:
    output:
        full=out("active/sweep_full.csv"),
        limited=out("active/sweep_limited.csv"),
    benchmark:
        bench("active_sweep"),
    log:
        log_path("active_sweep"),
    params:
        **ACTIVE_PARAMS,
        active=pick("active", "alpha", "limited_form", "sweep", "noise_intensity", "gtol"),
        qsusp_code=library_code("active_sweep.py"),
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/active_sweep.py"


rule active_designs:
    input:
        table_5_1=f"{THESIS}/table_5_1.csv",
        table_5_2=f"{THESIS}/table_5_2.csv",
        sweep_full=out("active/sweep_full.csv"),
        sweep_limited=out("active/sweep_limited.csv"),
    output:
        table_5_1=out("tables/table_5_1.csv"),
        table_5_2=out("tables/table_5_2.csv"),
        notes=out("tables/active_notes.json"),
    benchmark:
        bench("active_designs"),
    log:
        log_path("active_designs"),
    params:
        **ACTIVE_PARAMS,
        active=pick("active", "alpha", "limited_form", "design_tolerance", "design_diff_step", "q_bounds",
                    "noise_intensity", "gtol"),
        corrected_targets=config["best"]["corrected_targets"],
        qsusp_code=library_code("active_designs.py"),
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/active_designs.py"


rule active_responses:
    input:
        table_5_1=out("tables/table_5_1.csv"),
        table_5_2=out("tables/table_5_2.csv"),
    output:
        out("active/responses.csv"),
    benchmark:
        bench("active_responses"),
    log:
        log_path("active_responses"),
    params:
        **ACTIVE_PARAMS,
        qsusp_code=library_code("active_responses.py"),
    script:
        f"{SCRIPTS}/active_responses.py"


rule active_figures:
    input:
        sweep_full=out("active/sweep_full.csv"),
        sweep_limited=out("active/sweep_limited.csv"),
        table_5_1_designs=out("tables/table_5_1.csv"),
        table_5_2_designs=out("tables/table_5_2.csv"),
        table_5_1_check=out("tables/table_5_1_check.csv"),
        table_5_2_check=out("tables/table_5_2_check.csv"),
        responses=out("active/responses.csv"),
    output:
        **figure_outputs("active", ACTIVE_FIGURES),
    benchmark:
        bench("active_figures"),
    log:
        log_path("active_figures"),
    params:
        qsusp_code=library_code("active_figures.py"),
    script:
        f"{SCRIPTS}/active_figures.py"


rule active_diagrams:
    output:
        **figure_outputs("active", ["fig_2_1"]),
    benchmark:
        bench("active_diagrams"),
    log:
        log_path("active_diagrams"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        qsusp_code=library_code("model_diagrams.py"),
    script:
        f"{SCRIPTS}/model_diagrams.py"


REPORT_INPUTS["active"] = [
    out("tables/ch2_examples.json"),
    out("tables/active_notes.json"),
    *[out(f"tables/{name}{suffix}.csv") for name in ACTIVE_TABLES for suffix in ("", "_check")],
    out("tables/table_5_2_stationarity.csv"),
    out("figures/fig_2_1.png"),
    *[out(f"figures/{name}.png") for name in ACTIVE_FIGURES],
]


rule active:
    input:
        REPORT_INPUTS["active"],
