order: 60
title: "Chapter 6: Semi-active suspension systems"
method: |
  {% set lags = tables["Lag placement"] %}{% set conv = tables["Step convergence"] %}{% set cross = tables["Always-on cross-check"] %}
  {% set chosen = lags[lags.lag == "gate"] %}{% set st = tables["Stationarity of the printed limited-state laws"] %}
  <p><b>Model and laws (eq 6.1-6.4).</b> Wheel x<sub>1</sub>, body x<sub>2</sub>:
  m<sub>w</sub>x&#776;<sub>1</sub> = K<sub>t</sub>(x<sub>0</sub> - x<sub>1</sub>) - u, m<sub>b</sub>x&#776;<sub>2</sub> = u, with u the
  active law of chapter 5 shared between passive elements and a semi-active force (S.A.F.):
  eq 6.2 (full state): spring k<sub>1</sub>, S.A.F. = k<sub>3</sub>x&#775;<sub>1</sub> + k<sub>4</sub>x&#775;<sub>2</sub> +
  (k<sub>1</sub>+k<sub>2</sub>)(x<sub>2</sub> - x<sub>0</sub>); eq 6.3 (limited state): spring k<sub>1</sub>, S.A.F. =
  k<sub>3</sub>x&#775;<sub>1</sub> + k<sub>4</sub>x&#775;<sub>2</sub> + (k<sub>1</sub>+k<sub>2</sub>)x<sub>2</sub>; eq 6.4: spring
  k<sub>1</sub> and damper k<sub>3</sub>, S.A.F. = (k<sub>1</sub>+k<sub>2</sub>)x<sub>2</sub> + (k<sub>3</sub>+k<sub>4</sub>)x&#775;<sub>2</sub>
  (<code>qsusp.semiactive.semiactive_law</code>; a test checks that the parts add up to the active law). The damper gives the
  S.A.F. only while (x&#775;<sub>1</sub> - x&#775;<sub>2</sub>)&middot;S.A.F. &gt; 0.</p>
  <p><b>Where the 16.3 Hz lag sits.</b> The thesis says only that "the switching action" follows a first-order lag
  (&tau; = 9.764 ms). Four readings were simulated: <i>gate</i> (the on/off switch s &isin; {0, 1} passes through the lag,
  g&#775; = (s - g)/&tau;, delivered force g&middot;S.A.F.); <i>force</i> (the gated demand s&middot;S.A.F. passes through the lag);
  <i>command</i> (the S.A.F. command is lagged, then the sign constraint applied to the lagged force); <i>none</i>
  (instantaneous). The table "Lag placement" compares each with Tables 6.1-6.3. The gate reading has the most rows with RCP, DTL and SWS all
  within 4 % ({{ lags.query("lag == 'gate'").rows_within_4pct.sum() }} of 27, against
  {{ lags.query("lag == 'none'").rows_within_4pct.sum() }} for instantaneous switching,
  {{ lags.query("lag == 'force'").rows_within_4pct.sum() }} for the force lag and
  {{ lags.query("lag == 'command'").rows_within_4pct.sum() }} for the command lag), worst |deviation|
  {{ "%.1f" | format(chosen[["rcp_worst_pct", "dtl_worst_pct", "sws_worst_pct"]].max().max()) }} % (Table 6.3 group (a) SWS, see
  below) and mean deviations within {{ "%.1f" | format(chosen[["rcp_mean_pct", "dtl_mean_pct", "sws_mean_pct"]].abs().max().max()) }} %.
  Lagging the force or the command filters the whole control force at 16 Hz and raises RCP by
  {{ "%.1f" | format(lags.query("lag == 'force' and table != 'table_6_3'").rcp_mean_pct.mean()) }} % (force) and
  {{ "%.1f" | format(lags.query("lag == 'command' and table != 'table_6_3'").rcp_mean_pct.mean()) }} % (command)
  on average for Tables 6.1 and 6.2; instantaneous switching is close to the gate in RCP and SWS but worse in DTL. The gate is
  used throughout (<code>semiactive.lag</code> in <code>config.yaml</code>).</p>
  <p><b>Simulation.</b> All laws of a table (or of a sweep) times the {{ config.road_profiles.n_profiles | words }} road profiles of chapter 3 (rule
  <code>road_profiles</code>: eq 3.3, {{ run.lines }} lines {{ config.band.f_min | g }}..{{ config.band.f_max | g }} Hz, {{ config.road_profiles.duration | g }} s at {{ config.road_profiles.sample_rate | g }} Hz) are integrated together from rest by the classical
  fixed-step Runge-Kutta scheme (<code>qsusp.semiactive.simulate</code>; one compiled lane per system and profile, numba,
  with a numpy lane-vectorised path of the same code that a test holds equal). The road between samples (the Runge-Kutta
  half steps) is its exact trigonometric interpolation: the eq 3.3 profile repeats every 4 s, so its FFT over one period
  reproduces it at any time (its velocity by spectral differentiation; not needed here since C<sub>t</sub> = 0); a test checks
  this against the sine sum. Step 1/512 s: halving it down to 1/8192 s changes RCP, DTL and SWS by at most
  {{ "%.2f" | format(conv[conv.substeps == 1][["rcp_change_pct", "dtl_change_pct", "sws_change_pct"]].max().max()) }} %
  (table "Step convergence"), far below the ensemble scatter. The thesis used Runge-Kutta-Merson; a variable step buys nothing
  here (see the benchmark: <code>python -m qsusp.bench --json</code>, which times this simulator against scipy's
  <code>solve_ivp</code> one simulation at a time at equal accuracy).</p>
  <p><b>Spectral analysis.</b> The first {{ config.semiactive.transient | g }} s are dropped; the last {{ (config.road_profiles.duration - config.semiactive.transient) | g }} s ({{ run.analysed_samples }} samples, exactly one period of the input) are
  transformed by FFT into one-sided PSDs on the {{ run.lines }} band lines, weighted by W<sub>2</sub> and integrated by the trapezoidal rule
  through the same function as the linear analysis (<code>qsusp.linear.metrics_from_psd</code>). The r.m.s. values are averaged
  over the {{ config.road_profiles.n_profiles | words }} profiles; the spread columns are the standard deviation over the mean. Cross-check: a law that never switches
  off is linear, and its simulated r.m.s. values equal those of <code>qsusp.linear.evaluate</code> on the same system
  (<code>semiactive.always_on_model</code>) within {{ "%.2f" | format(cross[["rcp_dev_pct", "dtl_dev_pct", "sws_dev_pct"]].max().max()) }} %
  for every law of Tables 6.1-6.3 and every lag reading (table "Always-on cross-check"; a test holds this under 0.5 %).</p>
  <p><b>Own designs (tables "Table 6.x (own designs)").</b> For each row, the parent active family (full-state Riccati laws for
  6.1; limited-state optima with x<sub>1</sub>, x<sub>2</sub>, x&#775;<sub>1</sub>, x&#775;<sub>2</sub> measured for 6.2 and 6.3,
  chapter 5) is searched over its weights (q<sub>1</sub>, q<sub>2</sub>) for the law whose <i>semi-active</i> version has the row's
  SWS and DTL (<code>qsusp.search.semiactive_design_for_targets</code> through <code>qsusp.search.weights_for_targets</code>, tolerance
  0.3 %). Starts come from the semi-active simulation of the chapter 5 weight sweeps (Figs 6.1-6.3); the map from weights to
  (SWS, DTL) folds, so several starts are run and the best-comfort solution kept. A row whose (SWS, DTL) lies outside the
  range reached by the family's converged laws is marked "outside family" (no values; the nearest sweep law is given).</p>
  <p><b>Findings.</b>
  {% set t3 = tables["Table 6.3"] %}{% set t2 = tables["Table 6.2"] %}{% set t1 = tables["Table 6.1"] %}
  {% set o1 = tables["Table 6.1 (own designs)"] %}{% set o1c1 = o1.query("group == 'c' and no == 1").iloc[0] %}
  (1) Table 6.3 group (a): the printed gains give SWS {{ "%.2f" | format(t3[t3.group == "a"].sws_cm.min()) }}-{{ "%.2f" | format(t3[t3.group == "a"].sws_cm.max()) }} cm,
  not 1.5 cm, under every lag reading (against an ensemble spread of about
  {{ "%.0f" | format(t3[t3.group == "a"].sws_spread_pct.max()) }} %), while their RCP and DTL agree within
  {{ "%.1f" | format(100 * [(t3.rcp / t3.rcp_thesis - 1).abs().max(), (t3.dtl_n / t3.dtl_n_thesis - 1).abs().max()] | max) }} %.
  The rows were read off the thesis's Figs 6.1-6.3, so their gains are interpolations between simulated laws.
  (2) Table 6.1 row 1(c) (DTL 761 N at 2.5 cm) lies just outside the full-state family's semi-active laws (nearest sweep law
  {{ "%.0f" | format(o1c1.nearest_dtl_n) }} N at {{ "%.2f" | format(o1c1.nearest_sws_cm) }} cm); its printed gains, simulated, give
  {{ "%.0f" | format(t1.query("group == 'c' and no == 1").dtl_n.iloc[0]) }} N. Where the full-state search succeeds, the own
  designs' RCP in groups (b) and (c) is within
  {{ "%.1f" | format(100 * (o1.query("status == 'met' and group != 'a'").rcp / o1.query("status == 'met' and group != 'a'").rcp_thesis - 1).abs().max()) }} %
  of the thesis; in group (a) the (q1, q2) map folds and the same (SWS, DTL) is met by laws of quite different gains.
  (3) Tables 6.2 and 6.3, groups (b) and (c): the printed limited-state laws are not optima of the limited-state index. At the
  weights closest to making them stationary, the search started from each printed law runs off to gains up to
  {{ "%.0f" | format(st[st.group != "a"].optimum_gain_ratio.max()) }} times the printed ones (or finds no finite minimiser),
  and {{ (st.q2 < 0).sum() }} of those weight pairs have a negative q2. The thesis's gradient searches stopped in a flat
  valley of J (as chapter 2's do: table "Table 5.2 stationarity" of chapter 5). So the converged limited-state family never reaches these rows' (SWS, DTL) as a
  semi-active law (own-design rows marked "outside family"), although the printed laws, simulated, do reproduce the
  published values.
  (4) Section 6.3 and chapter 8 say the damper "rarely switches off". Simulated, the Table 6.2 systems of Figs 6.7-6.9 are
  off {{ "%.0f" | format(100 * t2.query("group == 'a' and no == 3").off_fraction.iloc[0]) }} %,
  {{ "%.0f" | format(100 * t2.query("group == 'b' and no == 1").off_fraction.iloc[0]) }} % and
  {{ "%.0f" | format(100 * t2.query("group == 'c' and no == 1").off_fraction.iloc[0]) }} % of the time, the passive-damper
  system of Fig 6.10 {{ "%.0f" | format(100 * t3.query("group == 'c' and no == 2").off_fraction.iloc[0]) }} % ("switches off
  most of the time") and the full-state system of Fig 6.11
  {{ "%.0f" | format(100 * t1.query("group == 'c' and no == 2").off_fraction.iloc[0]) }} %. The ordering holds; "rarely" is
  generous.</p>
tables:
  - name: "Table 6.1"
    file: tables/table_6_1_check.csv
    caption: "semi-active systems from full-state laws, no passive damper: the printed gains simulated (gate lag, five profiles); off fraction = share of the analysed time the damper is off; spreads in %; *_active = the same gains never switching off (linear)"
    key: [group, no]
    show: [k1, k2, k3, k4, off_fraction, rcp_spread_pct, dtl_spread_pct, sws_spread_pct, rcp_active, dtl_active_n, sws_active_cm]
    compare: {rcp: 0.04, dtl_n: 0.04, sws_cm: 0.04}
  - name: "Table 6.2"
    file: tables/table_6_2_check.csv
    caption: "semi-active systems from limited-state laws, no passive damper: the printed gains simulated"
    key: [group, no]
    show: [k1, k2, k3, k4, off_fraction, rcp_spread_pct, dtl_spread_pct, sws_spread_pct, rcp_active, dtl_active_n, sws_active_cm]
    compare: {rcp: 0.04, dtl_n: 0.04, sws_cm: 0.04}
  - name: "Table 6.3"
    file: tables/table_6_3_check.csv
    caption: "semi-active systems from limited-state laws with a passive damper k3: the printed gains simulated"
    key: [group, no]
    show: [k1, k2, k3, k4, off_fraction, rcp_spread_pct, dtl_spread_pct, sws_spread_pct, rcp_active, dtl_active_n, sws_active_cm]
    compare: {rcp: 0.04, dtl_n: 0.04, sws_cm: 0.04}
  - name: "Lag placement"
    file: tables/semiactive_lags.csv
    caption: "each reading of the switching lag against the published tables: mean and worst deviation (%) of the simulated printed laws, rows with all three within 4 %, mean off fraction"
    show: [table, lag, rcp_mean_pct, dtl_mean_pct, sws_mean_pct, rcp_worst_pct, dtl_worst_pct, sws_worst_pct, rows_within_4pct, off_fraction]
  - name: "Step convergence"
    file: tables/semiactive_convergence.csv
    caption: "largest change (%) of any row's r.m.s. values against the finest step (1/8192 s), gate lag"
    show: [table, substeps, step_ms, rcp_change_pct, dtl_change_pct, sws_change_pct]
  - name: "Always-on cross-check"
    file: tables/semiactive_crosscheck.csv
    caption: "laws that never switch off: largest deviation (%) of the simulated r.m.s. values from the frequency-domain evaluator"
    show: [table, lag, rcp_dev_pct, dtl_dev_pct, sws_dev_pct]
  - name: "Table 6.1 (own designs)"
    file: tables/table_6_1.csv
    caption: "full-state parent laws whose semi-active versions meet each row's SWS and DTL; gains and RCP beside the thesis (tolerance 4 % on RCP, 10 % on gains)"
    key: [group, no]
    show: [status, q1, q2, sws_cm, dtl_n, off_fraction, solutions, nearest_sws_cm, nearest_dtl_n, nearest_rcp]
    compare: {rcp: 0.04, k1: 0.1, k2: 0.1, k3: 0.1, k4: 0.1}
  - name: "Table 6.2 (own designs)"
    file: tables/table_6_2.csv
    caption: "limited-state parent laws (no passive damper); nearest_* = the sweep law nearest the row's (SWS, DTL), for rows outside the converged family"
    key: [group, no]
    show: [status, q1, q2, sws_cm, dtl_n, off_fraction, solutions, nearest_sws_cm, nearest_dtl_n, nearest_rcp]
    compare: {rcp: 0.04, k1: 0.1, k2: 0.1, k3: 0.1, k4: 0.1}
  - name: "Table 6.3 (own designs)"
    file: tables/table_6_3.csv
    caption: "limited-state parent laws with the passive damper k3; nearest_* = the sweep law nearest the row's (SWS, DTL)"
    key: [group, no]
    show: [status, q1, q2, sws_cm, dtl_n, off_fraction, solutions, nearest_sws_cm, nearest_dtl_n, nearest_rcp]
    compare: {rcp: 0.04, k1: 0.1, k2: 0.1, k3: 0.1, k4: 0.1}
  - name: "Stationarity of the printed limited-state laws"
    file: tables/semiactive_stationarity.csv
    caption: "weights (q1, q2) closest to making each printed law of Tables 6.2/6.3 stationary (qsusp.optimal.stationary_weights), the largest relative gradient left, and the optimum the limited-state search reaches from the printed law at those weights (its largest gain ratio to the printed one)"
    show: [table, group, no, q1, q2, relative_grad_max, optimum, optimum_gain_ratio]
figures:
  - {number: "6.1", file: figures/fig_6_1.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "Performance and design properties of semi-active systems based on full-state laws, no passive damper: every law of the chapter 5 weight sweep simulated as a semi-active law, against its semi-active SWS (lines of constant q1); crosses: the printed Table 6.1 laws (off fraction: their simulation); circles: own designs."}
  - {number: "6.2", file: figures/fig_6_2.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "As Fig 6.1, limited-state laws, no passive damper (converged limited-state optima only)."}
  - {number: "6.3", file: figures/fig_6_3.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "As Fig 6.1, limited-state laws with a passive damper."}
  - {number: "6.4", file: figures/fig_6_4.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "Ride comfort and dynamic tyre load of the Table 6.1 systems: simulated printed laws, the thesis's values, and the same gains as (always-on) active laws, which have other working spaces."}
  - {number: "6.5", file: figures/fig_6_5.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "As Fig 6.4, Table 6.2 (limited-state laws, no passive damper)."}
  - {number: "6.6", file: figures/fig_6_6.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "As Fig 6.4, Table 6.3 (limited-state laws with a passive damper)."}
  - {number: "6.7", file: figures/fig_6_7.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "Time history of road input, demanded S.A.F. and delivered damper force (grey: damper off) and working space; Table 6.2 system 3(a), SWS 1.5 cm, road profile 1."}
  - {number: "6.8", file: figures/fig_6_8.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "As Fig 6.7, Table 6.2 system 1(b), SWS 2.0 cm."}
  - {number: "6.9", file: figures/fig_6_9.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "As Fig 6.7, Table 6.2 system 1(c), SWS 2.5 cm."}
  - {number: "6.10", file: figures/fig_6_10.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "As Fig 6.7, Table 6.3 system 2(c) (limited-state law with a passive damper, SWS 2.5 cm, DTL nearest Fig 6.9's)."}
  - {number: "6.11", file: figures/fig_6_11.png, rule: semiactive_figures, script: workflow/scripts/semiactive_figures.py,
     caption: "As Fig 6.7, Table 6.1 system 2(c) (full-state law, SWS 2.5 cm, DTL nearest Fig 6.9's)."}
errata:
  - "Section 6.2: where the 16.3 Hz switching lag sits is not stated. A lag on the on/off gate (delivered force = gate &times; S.A.F.) fits Tables 6.1-6.3 best; a lag on the delivered force or on the force command raises RCP well beyond the thesis's 2 % scatter (table 'Lag placement')."
  - id: table-6-3-a-sws
    explains: [{table: "Table 6.3", rows: [{group: a}], columns: [sws_cm]}]
    text: "Table 6.3 group (a): the printed gains give a working space 5-7 % below the nominal 1.5 cm under every lag reading (gains read off Fig 6.3)."
  - "Tables 6.2 and 6.3 groups (b) and (c): the printed limited-state laws are not converged optima of the limited-state index (table 'Stationarity of the printed limited-state laws')."
