# After the thesis: inerter struts and road-preview control, compared with the thesis's systems at equal working
# space and tyre load (qsusp.inerter, qsusp.preview, qsusp.systems).

AFTER_TABLES = {
    "inerter": out("tables/inerter_best.csv"),
    "inerter_active": out("tables/inerter_active.csv"),
    "inerter_stiffness": out("tables/inerter_stiffness.csv"),
    "preview": out("tables/preview.csv"),
    "preview_kernels": out("tables/preview_kernels.csv"),
    "preview_best": out("tables/preview_best.csv"),
    "claims": out("tables/after_claims.csv"),
    "layouts": out("tables/inerter_layouts.csv"),
    "gaps": out("tables/inerter_gap.csv"),
    "saturation": out("tables/preview_saturation.csv"),
}
AFTER_FIGURES = figure_outputs("after", ["fig_after_1", "fig_after_2", "fig_after_3"])


rule after_inerter:
    input:
        thesis=f"{THESIS}/table_5_1.csv",
    output:
        table=AFTER_TABLES["inerter"],
        active=AFTER_TABLES["inerter_active"],
        stiffness=AFTER_TABLES["inerter_stiffness"],
    benchmark:
        bench("after_inerter"),
    log:
        log_path("after_inerter"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        best=pick("best", "linear", "sws_rtol", "dtl_rtol", "corrected_targets", "bounds.active"),
        inerter=config["inerter"],
        qsusp_code=library_code("after_inerter.py"),
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/after_inerter.py"


rule after_preview:
    input:
        thesis=f"{THESIS}/table_5_1.csv",
        table_5_1=out("tables/table_5_1.csv"),
    output:
        sweep=AFTER_TABLES["preview"],
        kernels=AFTER_TABLES["preview_kernels"],
        best=AFTER_TABLES["preview_best"],
    benchmark:
        bench("after_preview"),
    log:
        log_path("after_preview"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        best=pick("best", "linear", "sws_rtol", "dtl_rtol", "corrected_targets"),
        preview=pick("preview", "previews_s", "best_previews_s", "kernel_points", "log_weight_bounds", "search"),
        qsusp_code=library_code("after_preview.py"),
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/after_preview.py"


rule after_claims:
    input:
        inerter=AFTER_TABLES["inerter"],
        inerter_active=AFTER_TABLES["inerter_active"],
        preview=AFTER_TABLES["preview"],
        preview_best=AFTER_TABLES["preview_best"],
    output:
        claims=AFTER_TABLES["claims"],
        layouts=AFTER_TABLES["layouts"],
        gaps=AFTER_TABLES["gaps"],
        saturation=AFTER_TABLES["saturation"],
    benchmark:
        bench("after_claims"),
    log:
        log_path("after_claims"),
    params:
        preview=pick("preview", "claim_preview_s", "claim_step_s", "claim_gain_pct"),
        qsusp_code=library_code("after_claims.py"),
    script:
        f"{SCRIPTS}/after_claims.py"


rule after_figures:
    input:
        # the chapters' tables of chapter 8 (compare.smk is read after this file: looked up when the plan is built)
        unpack(lambda wildcards: {name: path for name, path in COMPARE_TABLES.items() if name.startswith("table_")}),
        inerter=AFTER_TABLES["inerter"],
        inerter_active=AFTER_TABLES["inerter_active"],
        preview=AFTER_TABLES["preview"],
        preview_best=AFTER_TABLES["preview_best"],
    output:
        **AFTER_FIGURES,
    benchmark:
        bench("after_figures"),
    log:
        log_path("after_figures"),
    params:
        layouts=config["inerter"]["layouts"],
        sws_tol=config["compare"]["claims"]["sws_tol"],
        group="c",
        qsusp_code=library_code("after_figures.py"),
    script:
        f"{SCRIPTS}/after_figures.py"


REPORT_INPUTS["after"] = list(AFTER_TABLES.values()) + list(AFTER_FIGURES.values())


rule after:
    input:
        REPORT_INPUTS["after"],
