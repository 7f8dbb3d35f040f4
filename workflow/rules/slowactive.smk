# Chapter 7: slow-active suspensions (band-limited actuator in series with the spring).

SLOWACTIVE_FIGURES = [f"fig_7_{n}" for n in range(2, 12)]
SLOWACTIVE_PARAMS = dict(vehicle=config["vehicle"], road=config["road"], band=config["band"])
LAW_KEYS = ("filter_damping", "road_alpha", "control_weight", "law_form", "gtol", "gain_scale")  # qsusp.slowactive.law_settings


rule slowactive_check:
    input:
        table_7_1=f"{THESIS}/table_7_1.csv",
    output:
        check=out("tables/table_7_1_check.csv"),
        responses=out("slowactive/responses_table_7_1.csv"),
        filters=out("slowactive/filter_responses.csv"),
    benchmark:
        bench("slowactive_check"),
    log:
        log_path("slowactive_check"),
    params:
        **SLOWACTIVE_PARAMS,
        slowactive=pick("slowactive", "design_cutoff_hz", "filter_cutoffs_hz", "filter_damping"),
        qsusp_code=library_code("slowactive_check.py"),
    script:
        f"{SCRIPTS}/slowactive_check.py"


rule slowactive_designs:
    input:
        table_7_1=f"{THESIS}/table_7_1.csv",
    output:
        out("tables/table_7_1.csv"),
    benchmark:
        bench("slowactive_designs"),
    log:
        log_path("slowactive_designs"),
    params:
        **SLOWACTIVE_PARAMS,
        slowactive=pick("slowactive", *LAW_KEYS, "body_force_weight", "design_cutoff_hz", "log_q1_lines",
                        "log_q2_scan", "design_rtol", "design_diff_step"),
        qsusp_code=library_code("slowactive_designs.py"),
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/slowactive_designs.py"


rule slowactive_comparison:
    input:
        section_7_3=f"{THESIS}/section_7_3.csv",
    output:
        comparison=out("tables/slowactive_comparison.csv"),
        responses=out("slowactive/responses_comparison.csv"),
    benchmark:
        bench("slowactive_comparison"),
    log:
        log_path("slowactive_comparison"),
    params:
        **SLOWACTIVE_PARAMS,
        slowactive=pick("slowactive", *LAW_KEYS, "body_force_weight", "design_cutoff_hz", "log_q1_lines",
                        "log_q2_scan", "design_rtol", "design_diff_step", "comparison"),
        qsusp_code=library_code("slowactive_comparison.py"),
    script:
        f"{SCRIPTS}/slowactive_comparison.py"


rule slowactive_bandwidth:
    input:
        comparison=out("tables/slowactive_comparison.csv"),
    output:
        out("tables/slowactive_bandwidth.csv"),
    benchmark:
        bench("slowactive_bandwidth"),
    log:
        log_path("slowactive_bandwidth"),
    params:
        **SLOWACTIVE_PARAMS,
        slowactive=pick("slowactive", *LAW_KEYS, "bandwidth"),
        qsusp_code=library_code("slowactive_bandwidth.py"),
    script:
        f"{SCRIPTS}/slowactive_bandwidth.py"


rule slowactive_sweep:
    input:
        table_7_1=f"{THESIS}/table_7_1.csv",
    output:
        out("slowactive/sweep_4hz.csv"),
    benchmark:
        bench("slowactive_sweep"),
    log:
        log_path("slowactive_sweep"),
    params:
        **SLOWACTIVE_PARAMS,
        slowactive=pick("slowactive", *LAW_KEYS, "body_force_weight", "design_cutoff_hz", "sweep_log_q"),
        qsusp_code=library_code("slowactive_sweep.py"),
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/slowactive_sweep.py"


rule slowactive_figures:
    input:
        check=out("tables/table_7_1_check.csv"),
        designs=out("tables/table_7_1.csv"),
        comparison=out("tables/slowactive_comparison.csv"),
        bandwidth=out("tables/slowactive_bandwidth.csv"),
        sweep=out("slowactive/sweep_4hz.csv"),
        responses=out("slowactive/responses_table_7_1.csv"),
        comparison_responses=out("slowactive/responses_comparison.csv"),
        filters=out("slowactive/filter_responses.csv"),
    output:
        **figure_outputs("slowactive", SLOWACTIVE_FIGURES),
    benchmark:
        bench("slowactive_figures"),
    log:
        log_path("slowactive_figures"),
    params:
        slowactive=pick("slowactive", "bandwidth.stiffnesses", "filter_damping"),  # the other grids: in its input
        qsusp_code=library_code("slowactive_figures.py"),
    script:
        f"{SCRIPTS}/slowactive_figures.py"


rule slowactive_diagrams:
    output:
        **figure_outputs("slowactive", ["fig_7_1"]),
    benchmark:
        bench("slowactive_diagrams"),
    log:
        log_path("slowactive_diagrams"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        slowactive=pick("slowactive", "design_cutoff_hz", "filter_damping", "comparison"),
        qsusp_code=library_code("model_diagrams.py"),
    script:
        f"{SCRIPTS}/model_diagrams.py"


REPORT_INPUTS["slowactive"] = [
    out("tables/table_7_1_check.csv"),
    out("tables/table_7_1.csv"),
    out("tables/slowactive_comparison.csv"),
    out("tables/slowactive_bandwidth.csv"),
    out("figures/fig_7_1.png"),
    *[out(f"figures/{name}.png") for name in SLOWACTIVE_FIGURES],
]


rule slowactive:
    input:
        REPORT_INPUTS["slowactive"],
