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
        profiles=config["road_profiles"],
    script:
        f"{SCRIPTS}/road_profiles.py"


rule road_figures:
    input:
        profiles=out("road/profiles.csv"),
    output:
        fig_3_1=out("figures/fig_3_1.png"),
        fig_3_2=out("figures/fig_3_2.png"),
    benchmark:
        bench("road_figures"),
    log:
        log_path("road_figures"),
    params:
        band=config["band"],
        plot_duration=config["road_profiles"].get("plot_duration", 4.0),
    script:
        f"{SCRIPTS}/road_figures.py"


REPORT_INPUTS["road"] = [out("road/profiles.csv"), out("figures/fig_3_1.png"), out("figures/fig_3_2.png")]


rule road:
    input:
        REPORT_INPUTS["road"],
