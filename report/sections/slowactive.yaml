order: 70
title: "Chapter 7: Slow-active suspension systems"
method: |
  {% set chk = tables["Table 7.1 (published laws)"] %}{% set own = tables["Table 7.1"] %}
  {% set cmp = tables["Section 7.3 comparison"] %}{% set bw = tables["Bandwidth study"] %}
  <p><b>Model (eq 7.1-7.3).</b> The actuator sits in series with the spring Ks; the damper Cs joins body and wheel. The
  demand u = Ks1 x<sub>1</sub> + Ks2 x<sub>2</sub> + Ks3 x&#775;<sub>1</sub> + Ks4 x&#775;<sub>2</sub> is a
  <i>displacement</i> passed through the second-order low-pass filter of eq 7.2 (damping 0.707, cut-off fc): x&#776;<sub>5</sub> +
  2&zeta;&omega;<sub>f</sub>x&#775;<sub>5</sub> + &omega;<sub>f</sub><sup>2</sup>x<sub>5</sub> = u, actuator stroke
  u' = &omega;<sub>f</sub><sup>2</sup>x<sub>5</sub>. The filter state is a third degree of freedom of unit "mass", so the model
  is built by <code>qsusp.models.from_second_order</code> (<code>qsusp.slowactive.slow_active</code>, batched over designs and
  cut-offs) and evaluated by the one evaluator <code>qsusp.linear.evaluate</code> on the chapter 3 road (B<sub>1</sub> = {{ config.road.roughness | sci }}, n<sub>1</sub> = {{ config.road.exponent | g }}, U = {{ config.road.speed | g }} m/s, {{ run.lines }} lines {{ config.band.f_min | g }}..{{ config.band.f_max | g }} Hz). The spring force on the wheel is
  -Ks(x<sub>1</sub> - x<sub>2</sub> - u'): the actuator end sits at x<sub>2</sub> + u' (see the errata). Zero gains, or
  fc &rarr; 0, give the passive system with the same Ks and Cs; fc &rarr; &infin; gives the two-mass active system with the
  force law -Ks&middot;(Ks1..Ks4) (both are tests in <code>tests/test_slowactive.py</code>).</p>
  <p><b>Published laws.</b> Evaluated from their printed Ks, Cs and three-decimal gains, the nine systems of Table 7.1 agree
  with the thesis to within {{ "%.1f" | format(100 * ((chk.rcp / chk.rcp_thesis - 1).abs().max())) }} % in RCP,
  {{ "%.1f" | format(100 * ((chk.dtl_n / chk.dtl_n_thesis - 1).abs().max())) }} % in DTL and
  {{ "%.1f" | format(100 * ((chk.sws_cm / chk.sws_cm_thesis - 1).abs().max())) }} % in SWS (row c1, see the errata; without it
  {% set rest = chk.query('not (group == "c" and no == 1)') %}{{ "%.1f" | format(100 * ((rest.sws_cm / rest.sws_cm_thesis - 1).abs().max())) }} %).
  In every printed law Ks1 &asymp; Ks2: replacing both by their mean changes RCP, DTL and SWS by at most
  {{ "%.2f" | format(chk.equal_gains_change_pct.max()) }} %.</p>
  <p><b>Optimisation (eq 7.4-7.6).</b> <code>qsusp.slowactive.slow_active_problem</code> augments the model by the road state of
  eq 7.4, x&#775;<sub>0</sub> = -x<sub>0</sub>/&tau; + &xi;, with Hac's road constant &alpha; = 0.005 cycles/m (the only one the
  thesis gives, section 2.4.2; 1/&tau; = 2&pi;U&alpha; = 0.63 s<sup>-1</sup>; the noise intensity V = 2&pi;<sup>2</sup>B U scales J
  only). The controlled variables of eq 7.6 are the tyre deflection x<sub>1</sub> - x<sub>0</sub>, the working space
  x<sub>2</sub> - x<sub>1</sub> and the body force m<sub>b</sub>x&#776;<sub>2</sub>, weighted by diag(q1, q2, q3) (eq 7.5); R = 1
  on the demand (m<sup>2</sup>), negligible beside them; q3 = 1 and (q1, q2) are searched. The gains are optimised by the shared
  limited-state optimiser <code>qsusp.optimal.optimise_limited_state</code> (eq 2.19-2.22: two Lyapunov equations, analytic
  gradient, BFGS, closed-loop stability tested at every trial), through the thin wrapper <code>qsusp.slowactive.optimal_law</code>
  that converts its u = -KMx to the thesis's sign and fixes the law's form.</p>
  <p><b>Law form Ks1 = Ks2.</b> With four free gains the index has no interior minimum for most weights: it falls towards
  Ks1 = -Ks2 = 1, where the demand equals x<sub>1</sub> - x<sub>2</sub> at low frequency, the actuator cancels the series spring
  statically and the closed loop has a pole at the origin (the body height is no longer held). The thesis's stability test
  (Re &lambda; &lt; 0) does not exclude that limit. The printed laws all have Ks1 &asymp; Ks2 (above), so the own designs are
  optimised over (Ks1 = Ks2, Ks3, Ks4): the spring keeps its static role, and the search converges at every weight tried
  (<code>law_form: free</code> in <code>config.yaml</code> restores four gains).</p>
  <p><b>Weight searches</b> (<code>qsusp.search.slowactive_design_for_targets</code>, root finds by
  <code>qsusp.search.weights_for_targets</code>): on each line of constant log q1 the q2 meeting the target SWS is found; where
  the DTL of these laws crosses its target between two lines, the two-equation root find in (log q1, log q2) starts from the
  interpolated point and the least-RCP solution is kept. {{ own.targets_met.sum() }} of {{ own | length }} rows meet both
  targets. For the others the DTL of every optimal law with the row's SWS lies in a narrow band
  (columns <code>dtl_n_family_min/max</code>) just beside the published value: the nearest is returned, at most
  {{ "%.1f" | format(100 * ((own.dtl_n / own.dtl_n_thesis - 1).abs().max())) }} % from it. Over all rows the own designs' RCP
  is within {{ "%.1f" | format(100 * ((own.rcp / own.rcp_thesis - 1).abs().max())) }} % of the thesis's. The nearest laws lie at an end of
  the searched q1 range (log q1 = 10 or 30, where the tyre-load or the comfort term no longer counts), and for group (a) their
  gains are close to the printed ones: to their rounding, the published group (a) laws are optima of this index with a
  negligible comfort weight.</p>
  <p><b>Fig 7.11 and section 7.3.</b> The passive baseline is the conventional spring of section 7.3, Ks =
  {{ "%g" | format(cmp.ks.iloc[0]) }} N/m, with damping ratio 0.2 (Cs = {{ "%.0f" | format(cmp.cs.iloc[0]) }} N s/m): RCP
  {{ "%.3f" | format(cmp.rcp.iloc[0]) }} m/s<sup>2</sup>, DTL {{ "%.0f" | format(cmp.dtl_n.iloc[0]) }} N, SWS
  {{ "%.2f" | format(cmp.sws_cm.iloc[0]) }} cm. "Introducing the limited bandwidth actuator into the existing passive system",
  both slow-active systems keep its Ks and Cs and add a 4 Hz actuator; their weights are chosen so that their SWS and DTL
  reductions are the published ones (where both cannot be met, the SWS with the nearest DTL), and the RCP reductions are the
  check: {% for _, r in cmp.iloc[1:].iterrows() %}{{ r.system }}: RCP {{ "%.1f" | format(r.rcp_reduction_pct) }} % (thesis
  {{ "%g" | format(r.rcp_reduction_pct_thesis) }} %), DTL {{ "%.1f" | format(r.dtl_reduction_pct) }} % ({{ "%g" | format(r.dtl_reduction_pct_thesis) }} %),
  SWS {{ "%.1f" | format(r.sws_reduction_pct) }} % ({{ "%g" | format(r.sws_reduction_pct_thesis) }} %){{ "; " if not loop.last else "." }}{% endfor %}
  {% set d4 = bw.query("ks == %g and gamma == 0.4 and fc_hz == 4" % cmp.ks.iloc[0]).iloc[0] %}Reading the second system as the
  0.4-damped spring under the first one's index instead gives RCP {{ "%.0f" | format(100 * (d4.rcp / cmp.rcp.iloc[0] - 1)) }} %
  <i>worse</i> than the baseline (bandwidth table, 4 Hz), against the thesis's 3 % better, so both are read as the 0.2-damped
  passive system with two different laws.</p>
  <p><b>Bandwidth study (Figs 7.3-7.5).</b> One performance index throughout: the weights of slow-active system 1 above
  (q1 = {{ "%.3g" | format(bw.q1.iloc[0]) }}, q2 = {{ "%.3g" | format(bw.q2.iloc[0]) }}, q3 = {{ "%g" | format(bw.q3.iloc[0]) }}),
  so that the 16000 N/m, 0.2 curve passes through that system at 4 Hz and the study asks, as the thesis's does, what the
  bandwidth buys under a fixed index. Each cut-off's search starts from the previous one's optimum; fc = 0 is the passive
  system. RCP / DTL / SWS at fc = 0, 4 and 30 Hz:
  {% for key, sel in bw.groupby(["ks", "gamma"]) %}{% set a = sel[sel.fc_hz == 0].iloc[0] %}{% set b = sel[sel.fc_hz == 4].iloc[0] %}{% set c = sel[sel.fc_hz == sel.fc_hz.max()].iloc[0] %}
  Ks = {{ "%g" | format(key[0]) }}, &gamma; = {{ key[1] }}: {{ "%.3f" | format(a.rcp) }} / {{ "%.0f" | format(a.dtl_n) }} / {{ "%.2f" | format(a.sws_cm) }},
  {{ "%.3f" | format(b.rcp) }} / {{ "%.0f" | format(b.dtl_n) }} / {{ "%.2f" | format(b.sws_cm) }},
  {{ "%.3f" | format(c.rcp) }} / {{ "%.0f" | format(c.dtl_n) }} / {{ "%.2f" | format(c.sws_cm) }}{{ "; " if not loop.last else "." }}{% endfor %}
  As the thesis says, a 4 Hz actuator on the lightly damped conventional spring improves all three, and at damping 0.4 the gain
  is almost all in SWS; with the soft, lightly damped spring, cut-offs above about 7 Hz trade comfort for tyre load. Unlike the
  thesis, widening the band beyond 4 Hz keeps improving RCP on the stiffer springs, at the price of DTL (the index barely weights
  DTL), so "no significant gains beyond 4 Hz" holds for DTL and SWS but not for RCP under this index.
  {% set stalled = bw.query("converged == False") %}{{ stalled | length }} of {{ bw | length }} points are marked not converged
  (column <code>converged</code>): {{ stalled.query("relative_grad > 1e-3") | length }} of them, at fc = 0.5 Hz, because the index
  has its infimum on the stability boundary there (a lightly damped pole pair tends to the imaginary axis); the others stalled
  at a relative gradient below {{ "%.2g" | format(stalled.query("relative_grad <= 1e-3").relative_grad.max()) }} (tolerance
  10<sup>-7</sup>), which moves their r.m.s. values by far less than the table's digits.</p>
tables:
  - name: "Table 7.1 (published laws)"
    file: tables/table_7_1_check.csv
    caption: "the published Ks, Cs and gains evaluated by this code (4 Hz, damping 0.707); tolerances 3 % (RCP, DTL) and 10 % (SWS, gains printed to three decimals)"
    key: [group, no]
    show: [ks, cs, k1, k2, k3, k4, equal_gains_change_pct]
    compare: {rcp: 0.03, dtl_n: 0.03, sws_cm: 0.10}
  - name: "Table 7.1"
    file: tables/table_7_1.csv
    rerun: true            # the thesis's method run again (own designs), counted apart from the forward reproduction
    caption: "own designs: for each row's Ks and Cs the weights (q3 = 1) whose optimal 4 Hz law (Ks1 = Ks2) meets the row's SWS and DTL (targets_met), else its SWS with the nearest DTL"
    key: [group, no]
    show: [ks, cs, q1, q2, k1, k1_thesis, k3, k3_thesis, k4, k4_thesis, targets_met, dtl_n_family_min, dtl_n_family_max]
    compare: {rcp: 0.03, dtl_n: 0.01, sws_cm: 0.01}
  - name: "Section 7.3 comparison"
    file: tables/slowactive_comparison.csv
    caption: "Fig 7.11: the passive system (Ks 16000 N/m, damping ratio 0.2) and two 4 Hz slow-active systems with the same Ks and Cs; reductions in %, absolute tolerance 2 points"
    key: [system]
    show: [ks, cs, q1, q2, k1, k2, k3, k4, rcp, dtl_n, sws_cm, targets_met]
    compare: {rcp_reduction_pct: {abs: 2.0}, dtl_reduction_pct: {abs: 2.0}, sws_reduction_pct: {abs: 2.0}}
  - name: "Bandwidth study"
    file: tables/slowactive_bandwidth.csv
    caption: "Figs 7.3-7.5: optimal laws against the cut-off frequency (fc = 0: passive), weights of slow-active system 1"
    show: [ks, gamma, cs, fc_hz, rcp, dtl_n, sws_cm, k1, k2, k3, k4, converged]
figures:
  - {number: "7.1", file: figures/fig_7_1.png, rule: slowactive_diagrams, script: workflow/scripts/model_diagrams.py,
     caption: "Quarter car slow-active suspension system (eq 7.1, 7.2): actuator in series with the spring Ks, damper Cs, second-order band-limiting filter; the run's cut-off and the conventional system of section 7.3."}
  - {number: "7.2", file: figures/fig_7_2.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "Frequency responses of second order low-pass filters (damping ratio 0.707) of several cut-off frequencies."}
  - {number: "7.3", file: figures/fig_7_3.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "Performance and design properties of slow-active systems against the filter cut-off, Ks = 16000 N/m."}
  - {number: "7.4", file: figures/fig_7_4.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "As Fig 7.3, Ks = 10000 N/m."}
  - {number: "7.5", file: figures/fig_7_5.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "As Fig 7.3, Ks = 4000 N/m."}
  - {number: "7.6", file: figures/fig_7_6.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "Performance and gains of 4 Hz slow-active systems against SWS for the Ks, Cs pairs of Table 7.1 (q1 = q2 swept), with the own designs and the published laws."}
  - {number: "7.7", file: figures/fig_7_7.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "Frequency responses and output mean square spectral densities of the published slow-active systems, SWS = 1.5 cm."}
  - {number: "7.8", file: figures/fig_7_8.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "As Fig 7.7, SWS = 2.0 cm."}
  - {number: "7.9", file: figures/fig_7_9.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "As Fig 7.7, SWS = 2.5 cm."}
  - {number: "7.10", file: figures/fig_7_10.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "Ride comfort and dynamic tyre load of the slow-active systems of Table 7.1 (published laws evaluated, and own designs)."}
  - {number: "7.11", file: figures/fig_7_11.png, rule: slowactive_figures, script: workflow/scripts/slowactive_figures.py,
     caption: "Frequency responses and output spectral densities of the passive system (Ks 16000 N/m, damping ratio 0.2) and two 4 Hz slow-active systems with the same spring and damper."}
errata:
  - "Eq 7.1, 7.3 and 7.6 print the actuator term with the sign that puts the actuator end at x<sub>2</sub> - u' (spring force on the wheel -Ks(x<sub>1</sub> - x<sub>2</sub> + &omega;<sub>f</sub><sup>2</sup>x<sub>5</sub>)). Table 7.1 reproduces only with the other sign, -Ks(x<sub>1</sub> - x<sub>2</sub> - &omega;<sub>f</sub><sup>2</sup>x<sub>5</sub>) (actuator end at x<sub>2</sub> + u'); with the printed sign most of its laws are unstable (test <code>test_printed_sign_of_eq_7_3_does_not_reproduce</code>). Read as 'the actuator end sits at x<sub>2</sub> + u'', the model reproduces the table."
  - "Table 7.1 gives the gains in N/m and N s/m; the demand u is a displacement (eq 7.1: x<sub>2</sub> - x<sub>3</sub> = C<sub>m</sub>u'), so Ks1, Ks2 are dimensionless and Ks3, Ks4 in seconds."
  - id: table-7-1-c1-sws
    explains: [{table: "Table 7.1 (published laws)", rows: [{group: c, no: 1}], columns: [sws_cm]}]
    text: "Row c1 of Table 7.1: its printed law gives SWS 2.25 cm, not 2.5 cm (the rounding of the gains moves it by less than 0.01 cm); its RCP and DTL agree. The passive system with the same Ks and Cs alone has 2.50 cm."
  - "Eq 7.4 leaves the time constant &tau; of the road filter unstated; &alpha; = 0.005 cycles/m of section 2.4.2 is used (1/&tau; = 2&pi;U&alpha;)."
  - "With four free gains the optimisation of eq 7.4-7.6 is ill-posed for most weights: its infimum is the spring-cancelling limit Ks1 = -Ks2 = 1, with a closed-loop pole at the origin, which a test of Re &lambda; &lt; 0 does not exclude. The printed laws (Ks1 &asymp; Ks2) are consistent with the restricted form used here."
