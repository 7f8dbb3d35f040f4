# After the thesis: inerter struts and road-preview control, compared with the thesis's systems at equal working
# space and tyre load (qsusp.inerter, qsusp.preview, qsusp.systems).

AFTER_TABLES = {
    "inerter": out("tables/inerter_best.csv"),
    "inerter_active": out("tables/inerter_active.csv"),
    "preview": out("tables/preview.csv"),
    "preview_kernels": out("tables/preview_kernels.csv"),
    "preview_best": out("tables/preview_best.csv"),
}


rule after_inerter:
    input:
        thesis=f"{THESIS}/table_5_1.csv",
    output:
        table=AFTER_TABLES["inerter"],
        active=AFTER_TABLES["inerter_active"],
    benchmark:
        bench("after_inerter"),
    log:
        log_path("after_inerter"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        best=pick("best", "linear", "sws_rtol", "dtl_rtol", "corrected_targets", "bounds"),
        inerter=config["inerter"],
        qsusp_code=library_code("after_inerter.py"),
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
        preview=config["preview"],
        qsusp_code=library_code("after_preview.py"),
    script:
        f"{SCRIPTS}/after_preview.py"


REPORT_INPUTS["after"] = list(AFTER_TABLES.values())


rule after:
    input:
        REPORT_INPUTS["after"],
