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


REPORT_INPUTS["road"] = [out("road/profiles.csv"), out("figures/fig_3_1.png"), out("figures/fig_3_2.png")]


rule road:
    input:
        REPORT_INPUTS["road"],
