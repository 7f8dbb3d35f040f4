# qsusp configuration: the thesis's study. Copy, edit and run with
#   snakemake --cores 2 --configfile my_car.yaml
# to repeat the whole study for another vehicle, road or speed (use another outdir).
outdir: results

limits:              # work-size guard, checked before any job: a config asking for more is refused, saying how much
  max_lines: 20000           # analysis lines of any band ((f_max - f_min) / df + 1)
  max_profile_samples: 2000000   # road-profile samples (n_profiles x duration x sample_rate)
  max_batch_elements: 2000000    # largest batch: designs x lines of one evaluation, lines x samples of the profiles

vehicle:             # base quarter car of chapters 4-7
  body_mass: 250.0       # mb, kg
  wheel_mass: 50.0       # mw, kg (mass ratio 0.2)
  tyre_stiffness: 120000.0   # Kt, N/m

road:                # single-slope displacement spectrum D(f) = B1 U^(n1-1) / f^n1 (eq 3.2)
  roughness: 3.14e-6     # B1
  exponent: 2.5          # n1
  speed: 20.0            # U, m/s

band:                # analysis lines; the thesis integrates trapezoidally on these 60 lines
  f_min: 0.25
  f_max: 15.0
  df: 0.25

road_profiles:       # chapter 3, eq 3.3
  n_profiles: 5
  duration: 6.0          # s
  sample_rate: 512.0     # Hz
  seed: 19880601
  plot_duration: 4.0     # s shown in Fig 3.1

passive:             # chapter 4
  mass_ratios: [0.2, 0.125]
  map_fn_hz: {min: 0.3, max: 2.0, points: 60}
  map_gammas: [0.2, 0.283, 0.4, 0.566, 0.8, 1.131, 1.6]
  absorber_ratios: [0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  absorber_comparison: {mass_ratio: 0.125, absorber_ratio: 0.2, sws_cm: 2.5}
  fn_bracket_hz: [0.05, 10.0]   # bracket of the root finds of fn at a working space (Tables 4.1, 4.2)

active:              # chapters 2 and 5: optimal full- and limited-state active laws
  example_weights: [4.05e+9, 3.35e+8]   # q1, q2 of the examples of section 2.4 (R = 1)
  example_road: {roughness: 1.0e-6, speed: 20.0}   # D_r(nu) = B / nu^2 of section 2.4.2
  thesis_pi: 3.14        # the pi of the thesis's noise intensity 2 pi B U (reproduces J = 27588)
  alpha: 0.005           # Hac's road constant of the four-measurement (limited-state) laws
  limited_form: separate # measurement form of Table 5.2 (x1, x2, x1', x2' measured)
  stationarity_alphas: [0.001, 0.002, 0.01, 0.02, 0.05]   # other Hac alphas tried on the Table 5.2 laws
  sweep:                 # weight grids of Figs 5.1, 5.2 (log-spaced); starting points of the weight searches
    q1: {min: 1.0e+8, max: 1.0e+11, points: 13}
    q2: {min: 1.0e+6, max: 3.0e+10, points: 19}
  design_tolerance: 1.0e-6   # largest |log(metric / target)| accepted by the weight searches
  gtol: 1.0e-9               # relative-gradient tolerance of the limited-state optimiser (sweeps, Table 5.2)
  noise_intensity: 1.0       # V of the optimisation's road noise: the J columns of the sweeps and Tables 5.1, 5.2 are
                             # the index at this intensity ("J at unit noise"); the gains do not depend on it
  design_diff_step: 1.0e-5   # relative finite-difference step in log(q1, q2) of the weight searches
  q_bounds: [1.0e+4, 1.0e+14]   # range of q1 and q2 searched; decides which closest design an unmet Table 5.2 row gets

semiactive:          # chapter 6: semi-active dampers (eq 6.1-6.4) simulated on the road profiles of chapter 3
  lag: gate              # where the 16.3 Hz switching lag sits, chosen by Tables 6.1-6.3 (see the lag comparison)
  lags_compared: [gate, force, command, none]
  time_constant: 9.764e-3    # s (break frequency 16.3 Hz)
  substeps: 1            # classical Runge-Kutta steps per 1/512 s sample (see the convergence table)
  convergence_substeps: [1, 2, 4, 8, 16]
  transient: 2.0         # s dropped before the analysed 4 s (2048 samples)
  histories:             # Figs 6.7-6.11: [table, group, no] of the systems named in section 6.3
    "6.7": [table_6_2, a, 3]
    "6.8": [table_6_2, b, 1]
    "6.9": [table_6_2, c, 1]
    "6.10": [table_6_3, c, 2]
    "6.11": [table_6_1, c, 2]
  history_profile: 1     # which road profile (1-based)
  history_window: [2.0, 4.0]   # s shown
  sweep:                 # Figs 6.1-6.3: parent active families, lines of constant q1 over a range of q2
    q1: [1.0e+8, 1.0e+9, 4.0e+9]
    q2: {min: 1.0e+6, max: 3.0e+9, points: 30}
    limited_form: separate
  design:                # own designs: semi-active SWS and DTL of each thesis row met to rtol
    rtol: 3.0e-3           # |log(metric / target)|, far below the ~2 % ensemble scatter
    diff_step: 1.0e-2      # relative finite-difference step in log(q1, q2), above the simulation's noise
    starts: 3              # searches per row (the weights-to-metrics map folds); the best comfort is kept
    parent_gtol: 1.0e-6    # relative-gradient tolerance of each parent limited-state optimisation (Tables 6.2, 6.3)

slowactive:          # chapter 7: band-limited actuator in series with the spring (eq 7.1-7.6)
  design_cutoff_hz: 4.0  # actuator bandwidth of Table 7.1 and Figs 7.6-7.11
  filter_damping: 0.707  # eq 7.2
  road_alpha: 0.005      # Hac's road constant (cycles/m) of the optimisation road, eq 7.4 (the only alpha the thesis gives)
  control_weight: 1.0    # R on the squared displacement demand (m^2): negligible beside q1..q3
  body_force_weight: 1.0 # q3 of eq 7.5 (held; q1 and q2 are searched)
  law_form: equal_displacement   # Ks1 = Ks2 (see the report); "free" lets the index cancel the spring statically
  gtol: 1.0e-7           # relative-gradient tolerance of the limited-state optimiser
  gain_scale: 0.1        # typical gain magnitude (m/m, m s/m) scaling the optimiser's variables
  log_q1_lines: [10.0, 14.0, 18.0, 22.0, 26.0, 30.0]   # weight searches: the SWS is met on each line of constant log q1,
  log_q2_scan: [10.0, 14.0, 18.0, 22.0, 26.0, 30.0]    # (started from the best of these log q2), then SWS and DTL together
  design_rtol: 1.0e-6    # largest |log(metric / target)| accepted by the weight searches (Table 7.1, section 7.3)
  design_diff_step: 1.0e-5   # their relative finite-difference step in log(q1, q2)
  filter_cutoffs_hz: [1.0, 2.0, 4.0, 8.0, 16.0]      # Fig 7.2
  bandwidth:             # Figs 7.3-7.5: fc = 0 is the passive system
    stiffnesses: [16000.0, 10000.0, 4000.0]
    gammas: [0.2, 0.4]
    cutoffs_hz: [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0]
  comparison:            # Fig 7.11 and section 7.3: the conventional passive system the actuator is added to
    ks: 16000.0
    gamma: 0.2
  sweep_log_q: {min: 12.0, max: 30.0, points: 19}   # Fig 7.6: q1 = q2 swept, q3 fixed, for each Table 7.1 (Ks, Cs)

adjustable:          # appendix: adjustable passive systems of a production car
  vehicle:               # identified from Table A.1 and the text's hints (rule adjustable_identify; lost Fig A.1)
    body_mass: 340.7       # mb, kg       -- replace with the real values if known
    wheel_mass: 44.87      # mw, kg
    tyre_stiffness: 192500.0   # Kt, N/m
    tyre_damping: 100.0    # Ct, N s/m
  band: {f_min: 0.25, f_max: 15.0, df: 0.025}  # the band the identification selects (any df <= 0.05 fits equally)
  exponent: 2.5
  conditions:            # (a) main road at 70 mph, (b) minor road at 45 mph, (c) very rough road at 30 mph
    a: {roughness: 0.5e-6, speed: 31.11}
    b: {roughness: 5.0e-6, speed: 20.0}
    c: {roughness: 30.0e-6, speed: 13.33}
  sws_limit_cm: 4.0
  cs_bracket: [10.0, 100000.0]      # N s/m: bracket of the root finds of the damping that uses the working space
  damping_interval: [20.0, 20000.0] # N s/m: interval of the best-damping searches (an optimum on its end is refused)
  identification:
    start: [300.0, 40.0, 150000.0, 50.0]   # mb, mw, Kt, Ct
    lower: [1.0, 1.0, 1.0e+3, 1.0e-3]      # bounds of the fit, same order
    upper: [5.0e+3, 1.0e+3, 1.0e+8, 1.0e+5]
    model_floor: 0.002     # relative model uncertainty added to each printed value's rounding
    candidate_bands:       # [f_min, f_max, df] tried; the least-cost one is reported
      - [0.25, 15.0, 0.25]
      - [0.25, 15.0, 0.05]
      - [0.25, 15.0, 0.025]
      - [0.25, 15.0, 0.01]
      - [0.2, 15.0, 0.01]
      - [0.3, 15.0, 0.01]
      - [0.25, 12.0, 0.01]
      - [0.25, 20.0, 0.01]
      - [0.1, 15.0, 0.01]
      - [0.05, 30.0, 0.05]
    hints:                 # designs named in the text: printed fn and gamma, tolerance half a last digit
      - {ks: 2490.0, cs: 261.0, fn_hz: 0.43, gamma: 0.14, fn_tol: 0.005, gamma_tol: 0.005}
      - {ks: 5094.0, cs: 1054.0, fn_hz: 0.615, gamma: 0.4, fn_tol: 0.0005, gamma_tol: 0.05}
      - {ks: 16419.0, cs: 2679.0, fn_hz: 1.1, gamma: 0.57, fn_tol: 0.05, gamma_tol: 0.005}
  standard:              # conventional car; its damping is fitted to its Table A.2 row
    ks: 21000.0
    condition: a
    cs_start: 1000.0       # N s/m, start of the fit
    fit_floor: 1.0e-3      # relative model uncertainty of the fit (the identification's model_floor is 0.002)
  systems: {5a: [a, 5], 4b: [b, 4], 3c: [c, 3]}   # Table A.2 systems: [group, no] of Table A.1
  switch_stiffnesses: [21000.0, 10500.0]   # Fig A.8 and the switched-stiffness strategy
  wide_stiffnesses: [21000.0, 10500.0, 5250.0]   # a wider switching range (chapter 8's 'small additional benefits')
  damping_range: {min: 100.0, max: 4000.0, points: 80}   # Fig A.8 and the maps
  map_ks: {min: 1000.0, max: 60000.0, points: 40}
  map_gammas: [0.1, 0.14, 0.2, 0.283, 0.4, 0.566, 0.8, 1.131, 1.6]

best:                # best designs: for every design row of Tables 5.1-7.1, the least-RCP law of the row's structure
                     # with the row's SWS (equality) and at most its DTL, by constrained optimisation within bounds
  sws_rtol: 0.005        # accepted |SWS / target - 1|
  dtl_rtol: 0.005        # accepted DTL / target - 1
  dominance_rtol: 0.005  # a best design dominates the published law (as simulated) with DTL and RCP at most this above
  corrected_targets:     # printed targets the errata show to be wrong
    - {table: table_5_1, row: a3, dtl_n: 862.0}   # its printed gains give 862 N; 826 is a transposition
  bounds:                # |gain| limits; every published law lies well inside them (at most a quarter of each)
    active: {displacement: 2.5e+5, velocity: 2.0e+4}     # N/m and N s/m: Tables 5.1-6.3 (and the semi-active parents)
    slowactive: {displacement: 0.2, velocity: 2.5}       # dimensionless and s: Table 7.1 (Ks, Cs as printed)
  starts: {spread: 1, sigma: 0.2, seed: 20261216}   # seeded log-normal starts around each published law, besides
                                                    # the published laws of the row's group and its weight-family design
  linear:                # Tables 5.1, 5.2, 7.1: SLSQP with batched central differences
    method: slsqp
    population: 200        # screened candidates around each start (one batched evaluation)
    spread: 0.3
    polish: 4
    fd_step: 1.0e-6
    maxiter: 200
    ftol: 1.0e-10
    seed: 20261216
    select_tol: 1.0e-4
    bound_rtol: 1.0e-3
  semiactive:            # Tables 6.1-6.3: batched trust-region quadratic surrogate on the five road profiles
    method: surrogate
    iterations: 10
    samples: 20
    radius: 0.1
    penalty: 20.0
    seed: 20261216
    select_tol: 1.0e-3
    bound_rtol: 1.0e-3
    polish_maxiter: 15     # SLSQP iterations polishing each row's best design on the simulated metrics (same profiles)
    polish_fd_step: 1.0e-2 # its central-difference step, relative to each gain: the metrics jump by ~1e-4 at
                           # switching events, so smaller steps see the jumps, not the slope
    polish_ftol: 1.0e-4    # its tolerance on RCP relative to the surrogate design's: the size of those jumps
  confidence: 0.95       # of the semi-active RCP's interval over the road ensembles (rcp_ci_pct)

compare:             # chapter 8 (comparison of all systems) and the claims of chapters 8 and 9
  scaling_factor: 4.0    # roughness multiple of the scaling run (B1 x 4 -> every r.m.s. value x 2)
  claims:                # how the words of the claims are read (see qsusp.compare.evaluate_claims)
    nearly: 0.10           # "nearly as well" / "very close": RCP gap at equal DTL of at most 10 %
    rarely: 0.25           # "rarely switch off": mean damper-off fraction below 25 %
    small: 0.10            # "small" / "very small" gains: below 10 %
    ratio_tol: 0.005       # printed SWS ratios (3 significant figures)
    about: 0.3             # "about 10 %": within 30 % of the number
    bandwidth_hz: 4.0
    nearly_all: 0.8        # "nearly all" of an unlimited actuator's gain: at least 80 %
    stiffer: 1.5           # "much stiffer statically": median static-stiffness ratio at least 1.5
    sws_tol: 0.03          # systems whose SWS misses their group's 1.5/2.0/2.5 cm by more are left out (Figs 8.x: hollow)
    scaling_tol: 1.0e-6    # "multiplies every r.m.s. value by 2": largest relative deviation of the scaling ratios
    majority: 0.5          # "perform better than" passive systems: share of them beaten in both RCP and DTL above this
    damping_low: [0.8, 1.0]    # "a little less than conventional": least adjustable damping / standard in [0.8, 1)
    damping_high: [2.0, 3.0]   # "perhaps two and a half times conventional": largest in [2, 3]
    switched_points: 0.07  # "25 to 30 % (roughly 30 %)": switched-stiffness gains within 7 points of 25-30 %

inerter:             # beyond the thesis: passive struts with an inerter (force b x relative acceleration) between body and wheel
  layouts: [parallel, series, damper_series_k2b, spring_series_cb]   # besides the conventional strut (qsusp.inerter.LAYOUTS)
  bounds:                # buildable struts
    ks: {min: 5000.0, max: 100000.0}    # N/m: body frequencies 0.71-3.2 Hz on the 250 kg body (static sag at most 0.5 m)
    cs: {min: 100.0, max: 10000.0}      # N s/m: damping ratios about 0.03-5 at 1 Hz
    b_kg: {min: 0.01, max: 300.0}       # kg (0.01: no inerter beside the 50 kg wheel); rack-and-pinion and ball-screw inerters of about 1 kg own mass give a few
                                        # hundred kg (Smith 2002); Smith and Wang's quarter-car optima stay below ~ 500 kg
    k2: {min: 1000.0, max: 500000.0}    # N/m: from a soft centring spring to about four times the tyre's stiffness
  starts: {fn_hz: [1.0, 1.5], gamma: [0.4], b_kg: [50.0, 200.0], k2: [1.0e+5]}   # grid of starts (and the row's
                                                                                # conventional design)
  unconstrained_dtl_n: 1.0e+4   # the DTL limit standing for "none" in the least-RCP row of each working space
  stiffness:             # Smith and Wang's question: least RCP of each layout at a held static stiffness, no SWS/DTL limit
    ks: [10000.0, 20000.0, 40000.0, 60000.0, 90000.0]   # N/m
    gamma: [0.1, 0.2, 0.4, 0.8, 1.6]   # damping ratios of the starts at each ks

preview:             # beyond the thesis: the optimal active law with road preview (a sensor d = U tau ahead of the wheel)
  previews_s: [0.0, 0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.6, 0.7]   # tau of the sweep, s
  best_previews_s: [0.05, 0.1, 0.2]   # the least-RCP preview law at each Table 5.1 row's targets
  kernel_points: 801     # samples of each feed-forward kernel over [0, tau] (trapezoid within 0.1 % of the exact RCP)
  log_weight_bounds:     # log10 of the weights q1, q2 searched for the best preview laws (Table 5.1: 10^8.5-10^10)
    q1: {min: 6.0, max: 13.0}
    q2: {min: 4.0, max: 12.0}
  search:                # the best preview laws: SLSQP over log10 (q1, q2) (settings as best.linear; each trial
    method: slsqp          # law is a Riccati solution, so a smaller screen than the gain searches)
    population: 12
    spread: 0.3
    polish: 2
    fd_step: 1.0e-4
    maxiter: 60
    ftol: 1.0e-10
    seed: 20261216
    select_tol: 1.0e-4
    bound_rtol: 1.0e-3
  claim_preview_s: 0.1   # "a preview of 0.1 s buys Y % RCP over the full-state law"
  claim_step_s: 0.1      # the preview beyond which a further claim_step_s buys less than claim_gain_pct
  claim_gain_pct: 1.0

envelope:            # beyond the thesis: every system over ISO 8608 road classes and speeds, fixed against adaptive
  classes: [A, B, C, D, E]   # ISO 8608 classes, each at its geometric-mean Gd(n0) (n0 = 0.1 cycles/m)
  speeds: [10.0, 15.0, 20.0, 25.0, 30.0, 35.0]   # m/s (no two a factor 4 apart: class k at 4U is class k+1 at U)
  waviness: 2.0          # w of the ISO roads (2: white road velocity)
  thesis_road: true      # also the configured road (section road) at every speed
  band: {f_min: 0.05, f_max: 80.0, df: 0.05}   # the envelope's analysis lines (the chapters keep section band): up to
                         # ISO 2631-1's 80 Hz for a_w (Wk's own band-limiting filters take out what is below 0.5 Hz),
                         # down to where DTL and SWS converge (see the band-convergence table); the semi-active
                         # profiles then run 1 / df = 20 s after the transient
  linear_points: 300     # the linear systems' lines: log-spaced over the same band (within 0.06 % of a fine grid)
  sws_limit_cm: 2.5      # r.m.s. working space the adaptive tunings are held to (the designs' 2.5 cm)
  travel_limit_cm: 7.5   # suspension travel available (3 x 2.5 cm): p_travel = P(|x1 - x2| > limit)
  hold_dtl: true         # adaptive tunings may not raise the DTL above the fixed design's in the same condition
  adapt_comfort: aw      # the comfort measure the adaptive tuning minimises: aw (ISO 2631-1 a_w) or rcp (the thesis's)
  best_designs: true     # add the (c)2 rows of the best-designs chapter (table_<t>_best.csv) as systems of their own
  registry_designs: true # add the registered system types beyond the thesis that have an adjustable version
                         # (qsusp.systems: the inerter struts of inerter_best.csv, the preview law of preview_best.csv)
  registry_row: [c, 2]   # ... with their design of this row (Table 5.1's targets: 2.5 cm, 785 N)
  preview_distance_m: 2.0   # m: the preview law's road sensor this far ahead of the wheel. A sensor sits at a fixed
                         # place on the car, so the distance is what is fixed and the preview time tau = d / U falls
                         # with the speed (2 m: 0.2 s at 10 m/s, 0.1 s at the designs' 20 m/s, 0.057 s at 35 m/s);
                         # the fixed law has the weights of preview_best.csv's design for d / road.speed (or the nearest)
  contact_max_p_lift: 0.0013499   # the tyre keeps contact while P(dynamic load < -static load) is at most this
                         # (the Gaussian 3-sigma tail: r.m.s. dynamic load a third of the static load)
  statistics:            # the semi-active travel and lift-off probabilities: Gaussian (random-amplitude and phase)
    n_profiles: 16       # profiles, independent batches of the 95 % interval
    duration: 32.0       # s analysed per profile (after the simulator's transient); lines every 1/duration Hz
    seed: 20260601
  candidates:            # grids of the adaptive passive tunings (damping ratio; body frequency when the spring adapts)
    gamma: {min: 0.05, max: 10.0, points: 106}   # to 10: wide enough that the working-space limit is reachable (not the grid's edge)
    fn_hz: {min: 0.3, max: 3.0, points: 46}
    static_deflection_max_m: 0.35   # a retuned spring's static sag g / (2 pi fn)^2 at most this (fn >= 0.84 Hz)
  systems:               # the published 2.5 cm designs (row [group, no] of a thesis table) and the appendix cars
    - {name: "passive 4.1 (c)3", type: passive, table: table_4_1, row: [c, 3], mass_ratio: 0.2, adapt: damping}
    - {name: "passive 4.1 (c)3, spring adapts", type: passive, table: table_4_1, row: [c, 3], mass_ratio: 0.2, adapt: spring_damping}
    - {name: "passive 4.2 (c)3", type: passive, table: table_4_2, row: [c, 3], mass_ratio: 0.125, adapt: damping}
    - {name: "passive 4.2 (c)3, spring adapts", type: passive, table: table_4_2, row: [c, 3], mass_ratio: 0.125, adapt: spring_damping}
    - {name: "absorber (least DTL at 2.5 cm)", type: absorber}
    - {name: "active 5.1 (c)2", type: active_full, table: table_5_1, row: [c, 2]}
    - {name: "active 5.2 (c)2", type: active_limited, table: table_5_2, row: [c, 2]}
    - {name: "semi-active 6.1 (c)2", type: semiactive, table: table_6_1, row: [c, 2]}
    - {name: "semi-active 6.2 (c)2", type: semiactive, table: table_6_2, row: [c, 2]}
    - {name: "slow-active 7.1 (c)2", type: slowactive, table: table_7_1, row: [c, 2]}
    - {name: "standard car (appendix)", type: standard}
    - {name: "switched-stiffness car (appendix)", type: switched}
