order: 50
title: "Chapters 2 and 5: Optimal control and active suspension systems"
method: |
  {% set ch2 = data["ch2"] %}{% set ls = ch2["limited_state"] %}
  <p><b>Optimisation model (section 2.3).</b> States x = (x<sub>0</sub>, x<sub>1</sub>, x<sub>2</sub>, x&#775;<sub>1</sub>,
  x&#775;<sub>2</sub>) (road, wheel, body), eq 2.23-2.29: m<sub>b</sub> x&#776;<sub>2</sub> = u,
  m<sub>w</sub> x&#776;<sub>1</sub> = -u + K<sub>t</sub>(x<sub>0</sub> - x<sub>1</sub>), x&#775;<sub>0</sub> = &xi; (white noise),
  z = (x<sub>1</sub> - x<sub>0</sub>, x<sub>2</sub> - x<sub>1</sub>), J = E[q<sub>1</sub> z<sub>1</sub><sup>2</sup> + q<sub>2</sub>
  z<sub>2</sub><sup>2</sup> + u<sup>2</sup>] (eq 2.26, R = 1). The 5-state system has controllability and observability ranks
  {{ ch2["controllability_rank"] }} and {{ ch2["observability_rank"] }} (<code>qsusp.optimal.controllability_rank</code>,
  eq 2.9, 2.10), as the thesis finds: the road integrator is uncontrollable, so <code>full_state_law</code> refuses the
  5-state problem (no stabilising Riccati solution) and Thompson's transformation x<sub>s</sub> = S x (section 2.3.1) is
  applied; its lower-right 4-state partition (x<sub>1</sub>-x<sub>0</sub>, x<sub>2</sub>-x<sub>0</sub>, x&#775;<sub>1</sub>,
  x&#775;<sub>2</sub>) is stabilisable and detectable (PBH tests) and carries the noise on (-1, -1, 0, 0).</p>
  <p><b>Full state (eq 2.5-2.7).</b> u = -F x<sub>s</sub>, F = R<sup>-1</sup>B<sup>T</sup>P with P from the algebraic Riccati
  equation, solved by python-control's <code>lqr(..., method='scipy')</code>. For q<sub>1</sub> = 40.5&times;10<sup>8</sup>,
  q<sub>2</sub> = 3.35&times;10<sup>8</sup> (section 2.4.1) it gives
  u = {{ "%.1f" | format(ch2["full_state_gains"][0]) }} x<sub>s1</sub> {{ "%+.1f" | format(ch2["full_state_gains"][1]) }} x<sub>s2</sub>
  {{ "%+.1f" | format(ch2["full_state_gains"][2]) }} x<sub>s3</sub> {{ "%+.1f" | format(ch2["full_state_gains"][3]) }} x<sub>s4</sub>
  (printed 30118, -18303, 1204, -3170).</p>
  <p><b>Limited state (eq 2.15-2.22).</b> u = -K M x; for each trial K the closed loop &Atilde; = A - BKM is tested for
  stability (eigenvalues), then &Atilde;W<sub>c</sub> + W<sub>c</sub>&Atilde;<sup>T</sup> + V = 0 and
  &Atilde;<sup>T</sup>W<sub>o</sub> + W<sub>o</sub>&Atilde; + Q + M<sup>T</sup>K<sup>T</sup>RKM = 0 are solved (scipy's
  Bartels-Stewart <code>solve_continuous_lyapunov</code>), J = tr(W<sub>o</sub>V) and
  &part;J/&part;K = 2(RKM - B<sup>T</sup>W<sub>o</sub>)W<sub>c</sub>M<sup>T</sup>. The search is scipy's BFGS on this analytic
  gradient in scaled variables (an unstable trial has J = +&infin;, so the line search backtracks into the stable set),
  finished by Newton steps on a finite-difference Hessian of the analytic gradient once BFGS reaches the rounding noise
  of J (about 10<sup>-13</sup> of J); convergence means max |k<sub>i</sub> &part;J/&part;k<sub>i</sub>| / J &le; 10<sup>-9</sup>
  (<code>qsusp.optimal.optimise_limited_state</code>). Three measurement forms of section 2.4.2: eq 2.30
  (x<sub>1</sub>-x<sub>2</sub>, x&#775;<sub>1</sub>, x&#775;<sub>2</sub>) and relative displacement and velocity, both on the
  Thompson subsystem; and x<sub>1</sub>, x<sub>2</sub>, x&#775;<sub>1</sub>, x&#775;<sub>2</sub> separately on the 5-state
  system with Hac's road x&#775;<sub>0</sub> = -2&pi;U&alpha; x<sub>0</sub> + &xi;, &alpha; = 0.005.</p>
  <p><b>Initial estimate of section 2.4.2</b> (K = [0 -30000 -1000 3000], eq 2.30): eigenvalues
  {% for e in ch2["initial_eigs"] %}{{ "%.3f%+.3fj" | format(e[0], e[1]) }}{{ ", " if not loop.last }}{% endfor %}
  (printed -4.722 &plusmn; 8.967j, -11.28 &plusmn; 51.74j); J = {{ "%.1f" | format(ch2["initial_J"]) }} and gradients
  {% for g in ch2["initial_grad"] %}{{ "%.5f" | format(g) }}{{ ", " if not loop.last }}{% endfor %} with the thesis's noise
  intensity V = 2&middot;3.14&middot;BU (B = {{ config.active.example_road.roughness | sci }}, U = {{ config.active.example_road.speed | g }} m/s; printed J = 27588, gradients -0.19404, -0.38616,
  -1.7744); with the exact &pi; J = {{ "%.1f" | format(ch2["initial_J_exact_pi"]) }}.</p>
  <p><b>Converged limited-state laws against the printed ones</b> (same q<sub>1</sub>, q<sub>2</sub>; gains of
  u = k<sub>1</sub>x<sub>1</sub> + k<sub>2</sub>x<sub>2</sub> + k<sub>3</sub>x&#775;<sub>1</sub> + k<sub>4</sub>x&#775;<sub>2</sub>):</p>
  <table class="data"><tr><th>measurements</th><th>printed law</th><th>printed J</th><th>converged law</th><th>converged J</th>
  <th>relative gradient at convergence</th><th>iterations</th></tr>
  {% for form in ["relative_displacement", "relative", "separate"] %}{% set r = ls[form] %}
  <tr><td>{{ r["measurements"] }}</td><td>{% for g in r["printed_gains"] %}{{ "%.0f" | format(g) }}{{ ", " if not loop.last }}{% endfor %}</td>
  <td>{{ "%.2f" | format(r["printed_J"]) }}</td>
  <td>{% for g in r["converged_gains"] %}{{ "%.0f" | format(g) }}{{ ", " if not loop.last }}{% endfor %}</td>
  <td>{{ "%.2f" | format(r["converged_J"]) }}</td><td>{{ "%.1e" | format(r["converged_relative_grad"]) }}</td>
  <td>{{ r["converged_iterations"] }}</td></tr>{% endfor %}
  </table>
  <p>J is very flat near the optimum: gains several per cent (relative form: 27 %) from the optimum cost only
  {{ "%.3f" | format(ls["relative_displacement"]["J_reduction_pct"]) }} %, {{ "%.3f" | format(ls["relative"]["J_reduction_pct"]) }} % and
  {{ "%.3f" | format(ls["separate"]["J_reduction_pct"]) }} % in J, which is why a gradient search stopped on "small gradients" lands far from it.</p>
  <p><b>Frequency-domain evaluation (section 5.2).</b> Every law is evaluated through the one linear evaluator:
  <code>qsusp.models.two_mass(vehicle, gains=k, road_relative=...)</code> (u = k<sub>1</sub>s<sub>1</sub> + k<sub>2</sub>s<sub>2</sub>
  + k<sub>3</sub>x&#775;<sub>1</sub> + k<sub>4</sub>x&#775;<sub>2</sub> with s = x - x<sub>0</sub> for full-state laws, eq 5.2, and s = x
  for limited-state laws, eq 5.4), then <code>qsusp.linear.evaluate</code> on the chapter-3 road (B<sub>1</sub> = {{ config.road.roughness | sci }}, n<sub>1</sub> = {{ config.road.exponent | g }}, U = {{ config.road.speed | g }} m/s)
  and the {{ run.lines }} lines {{ config.band.f_min | g }}..{{ config.band.f_max | g }} Hz. The optimisation road (integrated or Hac-filtered white noise,
  no comfort weighting) differs from the evaluation road, as the thesis notes.</p>
  <p><b>Own designs (Tables 5.1, 5.2).</b> For each row, the weights whose optimal law has the row's SWS and DTL are found
  by a two-equation root find in log q (<code>qsusp.search.weights_for_targets</code>: Powell's hybrid method, then bounded
  least squares), started from the nearest point of the weight sweep of Figs 5.1/5.2; each limited-state trial is a full
  converged optimisation warm-started from the previous one. Where no converged optimum meets both targets the closest
  reachable design is given with <code>targets_met</code> false and the misses in per cent.
  Table 5.2 uses the four-measurement form with Hac's road (its gains have k<sub>1</sub> &ne; -k<sub>2</sub>).
  The full-state designs reproduce the published gains to {{ "%.1f" | format(100 * ((tables["Table 5.1 (own designs)"].k1 / tables["Table 5.1 (own designs)"].k1_thesis - 1).abs().drop(2).max())) }} % in K<sub>f1</sub>
  (row a3 aside, see errata: at 862 N, the DTL its printed gains give, the design has gains
  {% if "gains" in data["notes"]["table_5_1_a3_at_862N"] %}{% for g in data["notes"]["table_5_1_a3_at_862N"]["gains"] %}{{ "%.0f" | format(g) }}{{ ", " if not loop.last }}{% endfor %}{% else %}(unreachable in this configuration){% endif %}
  against the printed 22280, -49749, 920, -4380).
  For Table 5.2 the converged optima at the rows' SWS and DTL have different gains from the published laws (in groups b and c larger
  K<sub>l1</sub>, -K<sub>l2</sub> and -K<sub>l4</sub>, smaller K<sub>l3</sub>) and better comfort (RCP lower than the published law's by
  {% set t = tables["Table 5.2 (own designs)"] %}{% for _, r in t[t.targets_met].iterrows() if r.group != "a" %}{{ r.group }}{{ r.no }} {{ "%.1f" | format(r.rcp_gain_pct) }} %{{ ", " if not loop.last }}{% endfor %}).
  Row a1 is met with the same comfort; a2 and a3 (785 N at 1.5 cm) lie {{ "%.2f" | format(-t.dtl_miss_pct[1]) }} % beyond the
  lowest DTL any optimum reaches at 1.5 cm, the insensitivity of the 1.5 cm laws to the weights that the thesis remarks on;
  c1 and c2 cannot be reached by any converged optimum: towards them the optima leave the region where a finite
  minimiser exists (the gains grow without bound; blank points of Fig 5.2), and the closest reachable laws have very large gains.
  The table "Table 5.2 stationarity" shows that no published law of Table 5.2 is an optimum of the chapter-2 index for any
  (q<sub>1</sub>, q<sub>2</sub>): at the least-squares best weights the scale-free gradient is still 0.3-2.4 % of J
  (10<sup>-9</sup> or less at a converged optimum).</p>
  <p><b>Figures.</b> Figs 5.1/5.2: the optimal laws over a log grid of q<sub>1</sub> (lines, every second value shown) and
  q<sub>2</sub> (along each line); limited-state points without a finite optimum are left out. Figs 5.3-5.8: the published
  laws of each group (and, for Table 5.2, the converged designs that meet the targets). Figs 5.9/5.10: RCP against DTL of the
  published laws evaluated here (and the converged limited-state designs).</p>
tables:
  - name: "Table 5.1 (check)"
    file: tables/table_5_1_check.csv
    caption: "published full-state gains (eq 5.2) evaluated by this code; rcp in m/s^2, dtl_n in N, sws_cm in cm (nominal group value as printed)"
    key: [group, no]
    show: [k1, k2, k3, k4]
    compare: {rcp: 0.01, dtl_n: 0.01, sws_cm: 0.01}
  - name: "Table 5.2 (check)"
    file: tables/table_5_2_check.csv
    caption: "published limited-state gains (eq 5.4) evaluated by this code"
    key: [group, no]
    show: [k1, k2, k3, k4]
    compare: {rcp: 0.01, dtl_n: 0.01, sws_cm: 0.01}
  - name: "Table 5.1 (own designs)"
    file: tables/table_5_1.csv
    caption: "full-state laws whose SWS and DTL equal the row's (weights found by root finding); gains against the published ones within 5 %"
    key: [group, no]
    show: [q1, q2, targets_met]
    compare: {k1: 0.05, k2: 0.05, k3: 0.05, k4: 0.05, rcp: 0.01, dtl_n: 0.01, sws_cm: 0.01}
  - name: "Table 5.2 (own designs)"
    file: tables/table_5_2.csv
    caption: "converged limited-state laws (x1, x2, x1', x2' measured, Hac's alpha = 0.005) at the row's SWS and DTL (the compared targets); rcp_gain_pct is the comfort gained over the published law (the gains are expected to differ from the published ones: those searches had not converged)"
    key: [group, no]
    show: [q1, q2, k1, k1_thesis, k2, k2_thesis, k3, k3_thesis, k4, k4_thesis, targets_met, sws_miss_pct, dtl_miss_pct,
           rcp, rcp_thesis, rcp_gain_pct]
    compare: {dtl_n: 0.01, sws_cm: 0.01}
  - name: "Table 5.2 stationarity"
    file: tables/table_5_2_stationarity.csv
    caption: "how far each published limited-state law is from an optimum: least-squares weights (q1_fit, q2_fit) and the remaining k_i dJ/dk_i / J there (zero for an optimum; below 1e-9 for this code's converged laws), at alpha = 0.005 and, in the last columns, the largest such gradient for other values of Hac's alpha"
    key: [group, no]
    show: [q1_fit, q2_fit, rel_grad_k1, rel_grad_k2, rel_grad_k3, rel_grad_k4, max_rel_grad, max_rel_grad_alpha_0.001,
           max_rel_grad_alpha_0.002, max_rel_grad_alpha_0.01, max_rel_grad_alpha_0.02, max_rel_grad_alpha_0.05]
data:
  - name: ch2
    file: tables/ch2_examples.json
  - name: notes
    file: tables/active_notes.json
figures:
  - {number: "2.1", file: figures/fig_2_1.png, rule: active_diagrams, script: workflow/scripts/model_diagrams.py,
     caption: "Quarter car active suspension system (eq 2.23): an ideal actuator force u between wheel and body; the run's vehicle and road."}
  - {number: "5.1", file: figures/fig_5_1.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "Performance and design properties of full state feedback active systems against SWS (lines of constant q1; circles: own designs, crosses: published laws)."}
  - {number: "5.2", file: figures/fig_5_2.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "Performance and design properties of limited state feedback active systems (converged optima only)."}
  - {number: "5.3", file: figures/fig_5_3.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "Frequency responses and output mean square spectral densities of full state feedback active systems, SWS = 1.5 cm (Table 5.1 group a)."}
  - {number: "5.4", file: figures/fig_5_4.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "As Fig 5.3, SWS = 2.0 cm."}
  - {number: "5.5", file: figures/fig_5_5.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "As Fig 5.3, SWS = 2.5 cm."}
  - {number: "5.6", file: figures/fig_5_6.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "Frequency responses and output mean square spectral densities of limited state feedback active systems, SWS = 1.5 cm (published laws and converged designs meeting the targets)."}
  - {number: "5.7", file: figures/fig_5_7.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "As Fig 5.6, SWS = 2.0 cm."}
  - {number: "5.8", file: figures/fig_5_8.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "As Fig 5.6, SWS = 2.5 cm."}
  - {number: "5.9", file: figures/fig_5_9.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "Ride comfort and dynamic tyre load of full state feedback active systems (Table 5.1 laws)."}
  - {number: "5.10", file: figures/fig_5_10.png, rule: active_figures, script: workflow/scripts/active_figures.py,
     caption: "Ride comfort and dynamic tyre load of limited state feedback active systems (published laws and converged designs)."}
errata:
  - "Eq 5.3 and 5.5: with m<sub>b</sub>x&#776;<sub>2</sub> = u and u = K1 x1 + K2 x2 + K3 x&#775;1 + K4 x&#775;2 the (2,2) element of the matrix is K2 + &omega;<sup>2</sup>m<sub>b</sub> + j&omega;K4, not K2 - &omega;<sup>2</sup>m<sub>b</sub> + j&omega;K4 (sign slip); with the corrected sign both tables reproduce from their printed gains (Table 5.1 within 0.1 % but row a3, Table 5.2 within 1.3 %, worst row b3's SWS 2.024 cm against the nominal 2.0)."
  - "Section 2.4.2: the printed J = 27588 and gradients (-0.19404, -0.38616, -1.7744) come out with the noise intensity V = 2&middot;3.14&middot;BU, i.e. &pi; rounded to 3.14; with the exact &pi; J = 27602 (0.05 % higher). (For a one-sided spectrum B/&nu;<sup>2</sup> in cycles/m the two-sided velocity intensity would be 2&pi;<sup>2</sup>BU; the scale changes J only, never an optimal gain.)"
  - "Section 2.4.2: the limited-state laws printed as optima had not converged. At the stated weights the true optima of the thesis's own index are 29820 &rarr; 27836 (x1-x2), 4457 &rarr; 4145 (x&#775;2) for eq 2.30; 3785 &rarr; 4804 for the relative-displacement-and-velocity law (1320 is right); 29293, -30530, 998, -4487 &rarr; 30366, -31843, 990, -4677 for the four-measurement law; each with lower J (printed J 26540.5, 27949.7, 26274.9 against 26538.6, 27928.9, 26273.1). The printed relative law is the exact optimum of other weights (q1 = 2.94e9, q2 = 4.31e8)."
  - id: table-5-1-a3
    explains: [{table: "Table 5.1 (check)", rows: [{group: a, no: 3}], columns: [dtl_n]}]
    text: "Table 5.1 row a3: the printed DTL 826 N is not what its gains give (862 N, digits transposed): the printed gains reproduce RCP 1.390 and SWS 1.499 cm, and the optimal law at 1.5 cm and 862 N has gains 22273, -49696, 919, -4378 against the printed 22280, -49749, 920, -4380."
  - "Table 5.2: none of its laws is an optimum of the chapter-2 index for any weights, with Hac's alpha = 0.005 or any alpha from 0.001 to 0.05 (table 'Table 5.2 stationarity'); converged optima at the same SWS and DTL give 0.3-4.8 % better comfort (rows b1-b3, c3), and rows c1, c2 (2.5 cm at 785 and 809 N) are not reachable by any converged optimum: in that corner of the weights the limited-state problem has no finite minimiser (section 2.2.2 warns that one need not exist). The thesis's remark that 2.5 cm brings no comfort advantage over 2.0 cm rests on these group (c) laws; along every line of converged optima in Fig 5.2 comfort improves as the working space grows."
  - "Section 2.4.1: the printed C matrix [[1 0 0 0], [-1 0 0 0]] should be [[1 0 0 0], [-1 1 0 0]] (C S<sup>-1</sup> of section 2.3.1, z = (x<sub>s1</sub>, x<sub>s2</sub> - x<sub>s1</sub>)); the latter reproduces the printed law, while with the printed C the body modes are absent from the index (undetectable) and no stabilising Riccati solution exists. Section 2.4.2 prints Hac's spectrum as 10<sup>-6</sup>(0.005<sup>2</sup> + &nu;<sup>2</sup>) for 10<sup>-6</sup>/(0.005<sup>2</sup> + &nu;<sup>2</sup>)."
