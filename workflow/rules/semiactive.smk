# Chapter 6: semi-active suspensions, simulated on the road profiles of chapter 3.

SEMIACTIVE_THESIS = {name: f"{THESIS}/{name}.csv" for name in ("table_6_1", "table_6_2", "table_6_3")}
# each rule gets only the config keys it reads (semiactive.history_window, a plot setting, reruns the figures only)
SIMULATION_KEYS = ("lag", "time_constant", "substeps", "transient")
#: The simulator's kernel, compiled once per study by semiactive_kernel: an input of every rule that simulates, so
#: that their jobs load it from numba's cache instead of each compiling it (about 13 s of CPU) side by side. ancient:
#: the record orders the jobs and carries no result, so rewriting it reruns nothing (a change of the kernel's code
#: reruns the simulating rules through their own qsusp_code)
SIMULATOR_KERNEL = ancient(out("semiactive/kernel.json"))


rule semiactive_kernel:
    output:
        out("semiactive/kernel.json"),
    benchmark:
        bench("semiactive_kernel"),
    log:
        log_path("semiactive_kernel"),
    params:
        qsusp_code=library_code("semiactive_kernel.py"),
    # above the chain it feeds: started at once, its compile overlaps the linear chapters' first jobs
    priority: ENVELOPE_CHAIN + 1
    script:
        f"{SCRIPTS}/semiactive_kernel.py"


rule semiactive_check:
    input:
        kernel=SIMULATOR_KERNEL,
        profiles=out("road/profiles.csv"),
        **SEMIACTIVE_THESIS,
    output:
        **{name: out(f"tables/{name}_check.csv") for name in SEMIACTIVE_THESIS},
        lags=out("tables/semiactive_lags.csv"),
        convergence=out("tables/semiactive_convergence.csv"),
        crosscheck=out("tables/semiactive_crosscheck.csv"),
        stationarity=out("tables/semiactive_stationarity.csv"),
    benchmark:
        bench("semiactive_check"),
    log:
        log_path("semiactive_check"),
    params:
        vehicle=config["vehicle"],
        road=config["road"],
        band=config["band"],
        semiactive=pick("semiactive", *SIMULATION_KEYS, "lags_compared", "convergence_substeps", "design.parent_gtol"),
        active=pick("active", "alpha", "limited_form", "noise_intensity"),
        qsusp_code=library_code("semiactive_check.py"),
    threads: NUMBA_THREADS
    script:
        f"{SCRIPTS}/semiactive_check.py"


rule semiactive_histories:
    input:
        kernel=SIMULATOR_KERNEL,
        profiles=out("road/profiles.csv"),
        **SEMIACTIVE_THESIS,
    output:
        out("semiactive/histories.csv"),
    benchmark:
        bench("semiactive_histories"),
    log:
        log_path("semiactive_histories"),
    params:
        vehicle=config["vehicle"],
        semiactive=pick("semiactive", *SIMULATION_KEYS, "histories", "history_profile"),
        qsusp_code=library_code("semiactive_histories.py"),
    threads: NUMBA_THREADS
    script:
        f"{SCRIPTS}/semiactive_histories.py"


rule semiactive_sweep:
    input:
        kernel=SIMULATOR_KERNEL,
        profiles=out("road/profiles.csv"),
        sweep_full=out("active/sweep_full.csv"),
        sweep_limited=out("active/sweep_limited.csv"),
    output:
        out("semiactive/sweep.csv"),
    benchmark:
        bench("semiactive_sweep"),
    log:
        log_path("semiactive_sweep"),
    params:
        vehicle=config["vehicle"],
        band=config["band"],
        semiactive=pick("semiactive", *SIMULATION_KEYS),
        qsusp_code=library_code("semiactive_sweep.py"),
    threads: NUMBA_THREADS
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/semiactive_sweep.py"


rule semiactive_designs:
    input:
        kernel=SIMULATOR_KERNEL,
        profiles=out("road/profiles.csv"),
        sweep=out("semiactive/sweep.csv"),
        thesis=f"{THESIS}/table_6_{{n}}.csv",
    output:
        out("tables/table_6_{n}.csv"),
    wildcard_constraints:
        n="[123]",
    benchmark:
        bench("semiactive_designs", ["n"]),
    log:
        log_path("semiactive_designs_{n}"),
    params:
        vehicle=config["vehicle"],
        road=pick("road", "speed"),  # the profiles are its input; the speed labels the searched design table
        band=config["band"],
        semiactive=pick("semiactive", *SIMULATION_KEYS, "design"),
        active=pick("active", "alpha", "limited_form", "noise_intensity"),
        qsusp_code=library_code("semiactive_designs.py"),
    threads: NUMBA_THREADS
    priority: ENVELOPE_CHAIN
    script:
        f"{SCRIPTS}/semiactive_designs.py"


SEMIACTIVE_FIGURES = [f"fig_6_{n}" for n in range(1, 12)]


rule semiactive_figures:
    input:
        **{name: out(f"tables/{name}_check.csv") for name in SEMIACTIVE_THESIS},
        histories=out("semiactive/histories.csv"),
        sweep=out("semiactive/sweep.csv"),
        **{f"design_table_6_{n}": out(f"tables/table_6_{n}.csv") for n in (1, 2, 3)},
    output:
        **figure_outputs("semiactive", SEMIACTIVE_FIGURES),
    benchmark:
        bench("semiactive_figures"),
    log:
        log_path("semiactive_figures"),
    params:
        semiactive=pick("semiactive", "history_window"),
        qsusp_code=library_code("semiactive_figures.py"),
    script:
        f"{SCRIPTS}/semiactive_figures.py"


REPORT_INPUTS["semiactive"] = [
    *[out(f"tables/table_6_{n}.csv") for n in (1, 2, 3)],
    *[out(f"tables/{name}_check.csv") for name in SEMIACTIVE_THESIS],
    out("tables/semiactive_lags.csv"),
    out("tables/semiactive_convergence.csv"),
    out("tables/semiactive_crosscheck.csv"),
    out("tables/semiactive_stationarity.csv"),
    out("semiactive/sweep.csv"),
    *[out(f"figures/{name}.png") for name in SEMIACTIVE_FIGURES],
]


rule semiactive:
    input:
        REPORT_INPUTS["semiactive"],
