# Chapter 3: road input.


rule road_profiles:
    output:
        out("road/profiles.csv"),
    benchmark:
        bench("road_profiles"),
    log:
        log_path("road_profiles"),
    params:
        road=config["road"],
        band=config["band"],
        profiles=pick("road_profiles", "n_profiles", "duration", "sample_rate", "seed"),
        qsusp_code=library_code("road_profiles.py"),
    script:
        f"{SCRIPTS}/road_profiles.py"


rule road_figures:
    input:
        profiles=out("road/profiles.csv"),
    output:
        **figure_outputs("road", ["fig_3_1", "fig_3_2"]),
    benchmark:
        bench("road_figures"),
    log:
        log_path("road_figures"),
    params:
        band=config["band"],
        plot_duration=config["road_profiles"]["plot_duration"],
        qsusp_code=library_code("road_figures.py"),
    script:
        f"{SCRIPTS}/road_figures.py"


def _rule_modules(wildcards):
    """The qsusp modules each rule's script uses (directly or through other modules), by rule name."""
    import qsusp as _qsusp
    from qsusp.provenance import library_module_names

    package, cache, modules = Path(_qsusp.__file__).parent, _PARSED_MODULES, {}
    for rule_ in workflow.rules:
        if rule_.script:
            script = Path(rule_.basedir.get_path_or_uri(secret_free=True), rule_.script)
            if script.exists():
                modules[rule_.name] = sorted(name.split(".", 1)[1] for name in library_module_names(script, package, cache, _IMPORT_MEMO)
                                              if "." in name)
    return modules


# The workflow's own rule graph (snakemake --rulegraph/--filegraph, read-only and without the lock): reruns when
# a rule file changes, so Figs 3.3 and 3.4 never show a stale pipeline.
rule road_rulegraph:
    input:
        snakefile="Snakefile",
        rules=sorted(str(path) for path in Path("workflow/rules").glob("*.smk")),
    output:
        rules=out("road/rules.csv"),
        edges=out("road/rule_edges.csv"),
    benchmark:
        bench("road_rulegraph"),
    log:
        log_path("road_rulegraph"),
    params:
        rules=lambda wildcards: BENCHMARKED_RULES,
        modules=_rule_modules,
        graph=pick("envelope", "best_designs"),  # the one key that changes the graph (envelope_study's inputs)
        qsusp_code=library_code("road_rulegraph.py"),
    script:
        f"{SCRIPTS}/road_rulegraph.py"


rule road_flowcharts:
    input:
        rules=out("road/rules.csv"),
        edges=out("road/rule_edges.csv"),
    output:
        **figure_outputs("road", ["fig_3_3", "fig_3_4"]),
    benchmark:
        bench("road_flowcharts"),
    log:
        log_path("road_flowcharts"),
    params:
        road=config["road"],
        band=config["band"],
        road_profiles=pick("road_profiles", "n_profiles", "duration", "sample_rate", "seed"),
        transient=config["semiactive"]["transient"],
        qsusp_code=library_code("road_flowcharts.py"),
    script:
        f"{SCRIPTS}/road_flowcharts.py"


REPORT_INPUTS["road"] = [
    out("road/profiles.csv"),
    out("road/rules.csv"),
    out("figures/fig_3_1.png"),
    out("figures/fig_3_2.png"),
    out("figures/fig_3_3.png"),
    out("figures/fig_3_4.png"),
]


rule road:
    input:
        REPORT_INPUTS["road"],
