# Chapter 4: passive two- and three-mass systems.

PASSIVE_TABLES = ["table_4_1", "table_4_2", "table_4_3"]


rule passive_map:
    output:
        out("tables/passive_map.csv"),
    benchmark:
        bench("passive_map"),
    log:
        log_path("passive_map"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        passive=pick("passive", "mass_ratios", "map_fn_hz", "map_gammas"),
        qsusp_code=library_code("passive_map.py"),
    script:
        f"{SCRIPTS}/passive_map.py"


rule passive_tables:
    input:
        table_4_1=f"{THESIS}/table_4_1.csv",
        table_4_2=f"{THESIS}/table_4_2.csv",
        table_4_3=f"{THESIS}/table_4_3.csv",
    output:
        table_4_1=out("tables/table_4_1.csv"),
        table_4_2=out("tables/table_4_2.csv"),
        table_4_3=out("tables/table_4_3.csv"),
        responses=out("passive/responses_two_mass.csv"),
    benchmark:
        bench("passive_tables"),
    log:
        log_path("passive_tables"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        passive=pick("passive", "mass_ratios", "fn_bracket_hz"),
        qsusp_code=library_code("passive_tables.py"),
    script:
        f"{SCRIPTS}/passive_tables.py"


rule passive_absorber:
    input:
        table_4_2=out("tables/table_4_2.csv"),
        thesis_gain=f"{THESIS}/absorber_gain.csv",
    output:
        optima=out("tables/absorber_optima.csv"),
        gain=out("tables/absorber_gain.csv"),
        responses=out("passive/responses_absorber.csv"),
    benchmark:
        bench("passive_absorber"),
    log:
        log_path("passive_absorber"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        passive=pick("passive", "mass_ratios", "absorber_ratios", "absorber_comparison"),
        qsusp_code=library_code("passive_absorber.py"),
    script:
        f"{SCRIPTS}/passive_absorber.py"


PASSIVE_FIGURES = [f"fig_4_{n}" for n in (2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 14, 15)]


rule passive_figures:
    input:
        passive_map=out("tables/passive_map.csv"),
        table_4_1=out("tables/table_4_1.csv"),
        table_4_2=out("tables/table_4_2.csv"),
        responses=out("passive/responses_two_mass.csv"),
        optima=out("tables/absorber_optima.csv"),
        absorber_responses=out("passive/responses_absorber.csv"),
    output:
        **figure_outputs("passive", PASSIVE_FIGURES),
    benchmark:
        bench("passive_figures"),
    log:
        log_path("passive_figures"),
    params:
        passive=pick("passive", "mass_ratios"),
        qsusp_code=library_code("passive_figures.py"),
    script:
        f"{SCRIPTS}/passive_figures.py"


rule passive_diagrams:
    input:
        absorber_gain=out("tables/absorber_gain.csv"),
    output:
        **figure_outputs("passive", ["fig_4_1", "fig_4_12"]),
    benchmark:
        bench("passive_diagrams"),
    log:
        log_path("passive_diagrams"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        passive=pick("passive", "mass_ratios", "absorber_comparison", "absorber_ratios"),
        qsusp_code=library_code("model_diagrams.py"),
    script:
        f"{SCRIPTS}/model_diagrams.py"


REPORT_INPUTS["passive"] = [
    out("tables/passive_map.csv"),
    *[out(f"tables/{name}.csv") for name in PASSIVE_TABLES],
    out("tables/absorber_optima.csv"),
    out("tables/absorber_gain.csv"),
    out("figures/fig_4_1.png"),
    out("figures/fig_4_12.png"),
    *[out(f"figures/{name}.png") for name in PASSIVE_FIGURES],
]


rule passive:
    input:
        REPORT_INPUTS["passive"],
