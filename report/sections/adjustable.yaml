order: 95
title: "Appendix: Adjustable passive suspension systems"
method: |
  {% set v = data["vehicle"] %}{% set s = data["summary"] %}
  {% set st = tables["Adjustment strategies"] %}
  <p><b>The lost base vehicle.</b> The appendix's quarter car (eq A.1: the two-mass model with tyre damping C<sub>t</sub>;
  tyre load K<sub>t</sub>(x<sub>0</sub> - x<sub>1</sub>) + C<sub>t</sub>(x&#775;<sub>0</sub> - x&#775;<sub>1</sub>)) had its
  parameters printed only in the lost Fig A.1. They are identified by weighted least squares
  (<code>qsusp.identification.identify</code>: scipy <code>least_squares</code> on log m<sub>b</sub>, log m<sub>w</sub>,
  log K<sub>t</sub>, log C<sub>t</sub>) from the {{ v.n_table_residuals }} numbers of Table A.1 (for each row's K<sub>s</sub> and
  C<sub>s</sub> under its condition: the printed RCP and DTL, and SWS = 4 cm) and the {{ v.n_hint_residuals // 2 }} designs whose
  f<sub>n</sub> and &gamma; the text names. Each residual is a log-ratio divided by the printed value's rounding (half a unit of
  its last digit; for the SWS, the rounding of the printed C<sub>s</sub>) combined with a 0.2 % model floor. The fit was repeated
  for {{ tables["Identification candidates"] | length }} analysis bands (table below). The band of least cost is
  {{ v.band.f_min }}&ndash;{{ v.band.f_max }} Hz with lines every {{ v.band.df }} Hz: a fine grid over the band of chapters 4-7,
  not its 60 lines; with those 60 lines the cost is
  {{ "%.0f" | format(tables["Identification candidates"].cost.max() / v.cost) }} times larger, because the softest springs put
  the body resonance ({{ "%.2f" | format(tables["Table A.1"].fn_hz.min()) }} Hz) between the first two lines. Every grid finer than 0.05 Hz fits equally (the grid spacing is not
  resolved below that); moving f<sub>min</sub> to 0.2 or 0.3 Hz, or f<sub>max</sub> to 12 or 20 Hz, is rejected.</p>
  <p>Identified: m<sub>b</sub> = {{ "%.1f" | format(v["values"].body_mass) }} &plusmn; {{ "%.1f" | format(v.std_errors.body_mass) }} kg,
  m<sub>w</sub> = {{ "%.2f" | format(v["values"].wheel_mass) }} &plusmn; {{ "%.2f" | format(v.std_errors.wheel_mass) }} kg,
  K<sub>t</sub> = {{ "%.0f" | format(v["values"].tyre_stiffness) }} &plusmn; {{ "%.0f" | format(v.std_errors.tyre_stiffness) }} N/m,
  C<sub>t</sub> = {{ "%.1f" | format(v["values"].tyre_damping) }} &plusmn; {{ "%.1f" | format(v.std_errors.tyre_damping) }} N s/m
  (standard errors from the Jacobian). The weighted cost is {{ "%.1f" | format(v.cost) }} for {{ v.dof }} degrees of freedom
  ({{ "%.2f" | format(v.cost_per_dof) }} per degree of freedom: the table is reproduced to within its printing), and the worst
  single deviation is {{ "%.2f" | format(v.worst_table_pct) }} %. The configuration uses the rounded values
  m<sub>b</sub> = {{ v.configured.body_mass }} kg, m<sub>w</sub> = {{ v.configured.wheel_mass }} kg,
  K<sub>t</sub> = {{ "%.0f" | format(v.configured.tyre_stiffness) }} N/m, C<sub>t</sub> = {{ v.configured.tyre_damping }} N s/m
  (<code>adjustable.vehicle</code> in <code>config.yaml</code>; a user with the real Fig A.1 values replaces them there), which
  reproduce every Table A.1 number to within {{ "%.2f" | format(v.worst_config_pct) }} %. These values give the text's hints:
  f<sub>n</sub> = {{ "%.3f" | format(v.fn_of_hints["2490.0"]) }} Hz at 2490 N/m (printed 0.43) and
  {{ "%.3f" | format(v.fn_of_hints["5094.0"]) }} Hz at 5094 N/m (printed 0.615).</p>
  <p><b>Tables A.1 and A.2.</b> For each printed K<sub>s</sub> the damping giving SWS = 4 cm is found by Brent's method on log
  C<sub>s</sub> (<code>qsusp.search.cs_for_sws</code>), then RCP and DTL by the one evaluator <code>qsusp.linear.evaluate</code>.
  Table A.2 evaluates systems 5(a), 4(b) and 3(c) (their reproduced Table A.1 settings) and the standard vehicle under every
  condition; the thesis obtained it by scaling, and the reproduction confirms that the r.m.s. values scale with
  &radic;(B<sub>1</sub>U<sup>1.5</sup>). The standard vehicle's damping is not printed: fitted to its three printed values under
  condition ({{ s.standard_condition }}) it is C<sub>s</sub> = {{ "%.0f" | format(s.standard_cs) }} &plusmn;
  {{ "%.0f" | format(s.standard_cs_std_error) }} N s/m, &gamma; = {{ "%.3f" | format(s.standard_gamma) }} (so the conventional
  car has &gamma; = 0.2 at K<sub>s</sub> = {{ "%.0f" | format(s.standard_ks) }} N/m), and that one number reproduces all nine
  standard-vehicle entries.</p>
  <p><b>Fig A.8 and the strategies</b> (<code>qsusp.adjustable</code>). The comfort-best and tyre-load-best damping of each
  switchable stiffness are bounded scalar minimisations over log C<sub>s</sub>; with a one-slope road they do not depend on the
  condition. A strategy's setting under a condition is the comfort-best damping if its SWS stays within 4 cm, otherwise the
  damping that uses exactly 4 cm (beyond the optimum RCP rises and SWS falls monotonically with damping). With the damping
  adjustable at the standard stiffness, the damping ranges from
  {{ "%.2f" | format(st[st.strategy == "adjustable damping"].cs_over_standard.min()) }} to
  {{ "%.2f" | format(st[st.strategy == "adjustable damping"].cs_over_standard.max()) }} times the conventional value over
  conditions (a)-(c) (the text: "a little less than conventional to perhaps two and a half times"). Switching the stiffness to
  half (10500 N/m) gives RCP ratios to the standard vehicle of
  {% for c, r in st[st.strategy == "switched stiffness"][["condition", "rcp_ratio"]].values %}{{ "%.0f" | format(100 * r) }} % ({{ c }}){{ ", " if not loop.last }}{% endfor %}
  (the thesis: about 70 %, 75 % and 50 %).</p>
data:
  - name: vehicle
    file: tables/adjustable_vehicle.json
  - name: summary
    file: tables/adjustable_summary.json
tables:
  - name: "Identification candidates"
    file: tables/adjustable_identification.csv
    caption: "the appendix vehicle fitted under each candidate analysis band (cost: sum of squared weighted residuals, 60 residuals)"
    show: [f_min, f_max, df, body_mass, wheel_mass, tyre_stiffness, tyre_damping, cost_per_dof, rcp_rms_pct, dtl_rms_pct, sws_rms_pct, worst_pct, selected]
  - name: "Identification residuals"
    file: tables/adjustable_fit_residuals.csv
    caption: "Table A.1's printed (Ks, Cs) evaluated with the identified vehicle and band"
    key: [group, no]
    show: [ks, cs]
    compare: {rcp: 0.01, dtl_n: 0.01, sws_cm: 0.01}
  - name: "Table A.1"
    file: tables/table_a_1.csv
    caption: "passive systems of the appendix vehicle needing 4 cm SWS: Cs solved for SWS = 4 cm at each printed Ks"
    key: [group, no]
    show: [ks, sws_cm, fn_hz, gamma]
    compare: {rcp: 0.02, dtl_n: 0.02, cs: 0.02}
  - name: "Table A.2"
    file: tables/table_a_2.csv
    caption: "main performance of the systems of interest under conditions (a)-(c); exceeds_limit marks SWS above 4 cm (the thesis's *)"
    key: [system, condition]
    show: [ks, cs, exceeds_limit, exceeds_limit_thesis]
    compare: {rcp: 0.02, dtl_n: 0.02, sws_cm: 0.02}
  - name: "Fig A.8 optima"
    file: tables/adjustable_best_damping.csv
    caption: "least-RCP and least-DTL damping of the two switchable stiffnesses (condition a; the damping values hold for every condition)"
    key: [ks, criterion]
    show: [gamma, rcp, dtl_n]
    compare: {cs: 0.03, sws_cm: 0.02}
  - name: "Adjustment strategies"
    file: tables/adjustable_strategy.csv
    caption: "comfort-best settings within 4 cm SWS: fixed standard car, damping adjustable at 21000 N/m, stiffness switchable to 10500 N/m; RCP ratio to the standard car (absolute tolerance 0.06)"
    key: [condition, strategy]
    show: [ks, cs, rcp, dtl_n, sws_cm, sws_limited, cs_over_standard]
    compare: {rcp_ratio: {abs: 0.06}}
figures:
  - {number: "A.1", file: figures/fig_a_1.png, rule: adjustable_diagrams, script: workflow/scripts/model_diagrams.py,
     caption: "Quarter car model with base parameter values (eq A.1): the lost figure's vehicle as identified from Table A.1 (tables/adjustable_vehicle.json), with standard errors and the configured rounded values."}
  - {number: "A.2", file: figures/fig_a_2.png, rule: adjustable_figures, script: workflow/scripts/adjustable_figures.py,
     caption: "Performance properties of passive systems as functions of stiffness and damping for condition (a) (identified vehicle)."}
  - {number: "A.3", file: figures/fig_a_3.png, rule: adjustable_figures, script: workflow/scripts/adjustable_figures.py,
     caption: "Performance and design properties of passive systems having SWS = 4 cm for condition (a); circles: Table A.1."}
  - {number: "A.4", file: figures/fig_a_4.png, rule: adjustable_figures, script: workflow/scripts/adjustable_figures.py,
     caption: "As Fig A.2, condition (b)."}
  - {number: "A.5", file: figures/fig_a_5.png, rule: adjustable_figures, script: workflow/scripts/adjustable_figures.py,
     caption: "As Fig A.3, condition (b)."}
  - {number: "A.6", file: figures/fig_a_6.png, rule: adjustable_figures, script: workflow/scripts/adjustable_figures.py,
     caption: "As Fig A.2, condition (c)."}
  - {number: "A.7", file: figures/fig_a_7.png, rule: adjustable_figures, script: workflow/scripts/adjustable_figures.py,
     caption: "As Fig A.3, condition (c)."}
  - {number: "A.8", file: figures/fig_a_8.png, rule: adjustable_figures, script: workflow/scripts/adjustable_figures.py,
     caption: "Performance properties as functions of suspension damping for passive systems of stiffness 21000 and 10500 N/m (condition a)."}
errata:
  - "Appendix, Fig A.1 (lost): the base vehicle is identified from Table A.1 and the text (see the appendix section). The appendix's r.m.s. values were integrated on a fine frequency grid over 0.25-15 Hz, not on the 60 lines of chapters 4-7: the 60-line grid cannot reproduce Table A.1 with any vehicle (its best fit misses the softest springs' SWS by up to a third)."
  - "Appendix, standard vehicle: its damping is not printed. Its Table A.2 row fixes it at &gamma; = 0.20 (see the Table A.2 discussion); Table A.2 is a pure &radic;(B<sub>1</sub>U<sup>1.5</sup>) scaling of the condition-(a) values, as the text says."
  - id: fig-a8-10500
    explains: [{table: "Fig A.8 optima", rows: [{ks: 10500}], columns: [cs]}]
    text: "Appendix, Fig A.8: the text's least-discomfort damping for Ks = 10500 N/m, 378 N s/m, lies on a flat part of the RCP curve; the minimum is at a higher damping (Fig A.8 optima table), and 378 N s/m gives an RCP about 1 % above it. The 21000 N/m optima (about 950 and 2050 N s/m) and the 1.68 cm SWS reproduce."
  - id: switched-stiffness-c
    explains: [{table: "Adjustment strategies", rows: [{condition: c, strategy: switched stiffness}], columns: [rcp_ratio]}]
    text: "Appendix, switched-stiffness strategy under condition (c): the text's 'about 50 % of the standard' is against 'an estimate of the standard vehicle performance (with frequent limit stop contact)' that is not given. Against the standard vehicle's linear Table A.2 value under (c) (which needs 6.45 cm, more than the 4 cm available), the strategy limited to 4 cm has a larger RCP than the standard, so the 50 % cannot be checked from the thesis's data; it would need a standard-vehicle RCP of about 2.6 times its linear value. The (b) ratio (about 75 %) reproduces; the (a) ratio is a few points below the text's 'about 70 %'."
