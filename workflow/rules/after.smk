# After the thesis: inerter struts and road-preview control, compared with the thesis's systems at equal working
# space and tyre load (qsusp.inerter, qsusp.preview, qsusp.systems).

AFTER_TABLES = {
    "inerter": out("tables/inerter_best.csv"),
    "inerter_active": out("tables/inerter_active.csv"),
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


REPORT_INPUTS["after"] = list(AFTER_TABLES.values())


rule after:
    input:
        REPORT_INPUTS["after"],
