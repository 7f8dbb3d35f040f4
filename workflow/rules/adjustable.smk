# Appendix: adjustable passive systems of a production car (identified vehicle, Tables A.1-A.2, Figs A.2-A.8).


SETUP_KEYS = ("vehicle", "band", "exponent", "conditions", "sws_limit_cm", "cs_bracket", "damping_interval")  # qsusp.adjustable.appendix_setup


rule adjustable_identify:
    input:
        table_a_1=f"{THESIS}/table_a_1.csv",
    output:
        candidates=out("tables/adjustable_identification.csv"),
        residuals=out("tables/adjustable_fit_residuals.csv"),
        vehicle=out("tables/adjustable_vehicle.json"),
    benchmark:
        bench("adjustable_identify"),
    log:
        log_path("adjustable_identify"),
    params:
        # the fit reads the setup but its root-find bracket and damping interval (qsusp.identification)
        adjustable=pick("adjustable", "vehicle", "band", "exponent", "conditions", "sws_limit_cm", "identification"),
        qsusp_code=library_code("adjustable_identify.py"),
    priority: LONG_JOB
    script:
        f"{SCRIPTS}/adjustable_identify.py"


rule adjustable_tables:
    input:
        table_a_1=f"{THESIS}/table_a_1.csv",
        table_a_2=f"{THESIS}/table_a_2.csv",
        best_damping=f"{THESIS}/appendix_best_damping.csv",
        strategy=f"{THESIS}/appendix_strategy.csv",
    output:
        table_a_1=out("tables/table_a_1.csv"),
        table_a_2=out("tables/table_a_2.csv"),
        best_damping=out("tables/adjustable_best_damping.csv"),
        strategy=out("tables/adjustable_strategy.csv"),
        summary=out("tables/adjustable_summary.json"),
    benchmark:
        bench("adjustable_tables"),
    log:
        log_path("adjustable_tables"),
    params:
        adjustable=pick("adjustable", *SETUP_KEYS, "standard", "systems", "switch_stiffnesses",
                        "wide_stiffnesses"),
        qsusp_code=library_code("adjustable_tables.py"),
    script:
        f"{SCRIPTS}/adjustable_tables.py"


rule adjustable_maps:
    output:
        map=out("tables/adjustable_map.csv"),
        sws_limit=out("tables/adjustable_sws_limit.csv"),
        fig_a_8=out("tables/adjustable_fig_a_8.csv"),
    benchmark:
        bench("adjustable_maps"),
    log:
        log_path("adjustable_maps"),
    params:
        adjustable=pick("adjustable", *SETUP_KEYS, "damping_range", "map_gammas", "map_ks",
                        "switch_stiffnesses"),
        qsusp_code=library_code("adjustable_maps.py"),
    script:
        f"{SCRIPTS}/adjustable_maps.py"


ADJUSTABLE_FIGURES = [f"fig_a_{n}" for n in range(2, 9)]


rule adjustable_figures:
    input:
        map=out("tables/adjustable_map.csv"),
        sws_limit=out("tables/adjustable_sws_limit.csv"),
        fig_a_8=out("tables/adjustable_fig_a_8.csv"),
        table_a_1=out("tables/table_a_1.csv"),
        best_damping=out("tables/adjustable_best_damping.csv"),
    output:
        **figure_outputs("adjustable", ADJUSTABLE_FIGURES),
    benchmark:
        bench("adjustable_figures"),
    log:
        log_path("adjustable_figures"),
    params:
        sws_limit_cm=config["adjustable"]["sws_limit_cm"],
        qsusp_code=library_code("adjustable_figures.py"),
    script:
        f"{SCRIPTS}/adjustable_figures.py"


rule adjustable_diagrams:
    input:
        vehicle=out("tables/adjustable_vehicle.json"),
    output:
        **figure_outputs("adjustable", ["fig_a_1"]),
    benchmark:
        bench("adjustable_diagrams"),
    log:
        log_path("adjustable_diagrams"),
    params:
        adjustable=pick("adjustable", "map_ks.min", "map_ks.max"),  # Fig A.1 shows the stiffness range
        qsusp_code=library_code("model_diagrams.py"),
    script:
        f"{SCRIPTS}/model_diagrams.py"


REPORT_INPUTS["adjustable"] = [
    out("tables/adjustable_identification.csv"),
    out("tables/adjustable_fit_residuals.csv"),
    out("tables/adjustable_vehicle.json"),
    out("tables/table_a_1.csv"),
    out("tables/table_a_2.csv"),
    out("tables/adjustable_best_damping.csv"),
    out("tables/adjustable_strategy.csv"),
    out("tables/adjustable_summary.json"),
    out("figures/fig_a_1.png"),
] + [out(f"figures/{name}.png") for name in ADJUSTABLE_FIGURES]


rule adjustable:
    input:
        REPORT_INPUTS["adjustable"],
