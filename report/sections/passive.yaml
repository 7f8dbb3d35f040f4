order: 40
title: "Chapter 4: Passive suspension systems"
method: |
  <p>The two-mass quarter car of eq 4.1 (mb = 250 kg, mw = 50 or 31.25 kg, Kt = 120000 N/m) and the three-mass system of
  eq 4.5 are second-order models M x'' + C x' + K x = F<sub>k</sub> x<sub>0</sub>, turned into one state space each and
  evaluated by the single vectorised evaluator <code>qsusp.linear.evaluate</code>: H(j&omega;) = C (j&omega;I - A)<sup>-1</sup>B + D
  for body acceleration, tyre load K<sub>t</sub>(x<sub>0</sub> - x<sub>1</sub>) and working space x<sub>1</sub> - x<sub>2</sub>,
  squared, times D(f), trapezoidal integrals on the {{ run.lines }} lines {{ config.band.f_min | g }}..{{ config.band.f_max | g }} Hz. fn = &radic;(Ks/mb)/2&pi; and
  &gamma; = Cs/(2&radic;(Ks mb)).</p>
  <p>Tables 4.1 and 4.2: for each row's SWS target and &gamma;, the fn giving that r.m.s. working space is found by Brent's
  method on log fn (<code>qsusp.search.fn_for_sws</code>), not read off a grid. Table 4.3 follows from the two reproduced tables.</p>
  <p>Section 4.3: for each absorber-to-wheel mass ratio, the suspension and absorber parameters (Ks, Cs, Ka, Ca) of least
  r.m.s. tyre load are found by a Nelder-Mead simplex on their logarithms (<code>qsusp.search.optimal_absorber</code>).
  The thesis used NAG's simplex; a derivative-free search is robust on the flat DTL surface near its minimum, and the log
  parametrisation keeps every trial physical. Each search is warm-started from the previous mass ratio, and the results are
  smoothed by cubic least-squares fits, as the thesis did. At mw/mb = 0.125 and ma/mw = 0.2 the least-DTL system has
  SWS {{ "%.3f" | format(tables["Absorber comparison"].sws_cm[1]) }} cm; against system (3) of Table 4.2 it gains
  {{ "%.1f" | format(tables["Absorber comparison"].rcp_gain_pct[1]) }} % in comfort and
  {{ "%.1f" | format(tables["Absorber comparison"].dtl_gain_pct[1]) }} % in tyre load (thesis: 9 % and 4 %). Constrained
  to exactly {{ "%.1f" | format(tables["Absorber comparison"].sws_cm[2]) }} cm the gains are
  {{ "%.1f" | format(tables["Absorber comparison"].rcp_gain_pct[2]) }} % and {{ "%.1f" | format(tables["Absorber comparison"].dtl_gain_pct[2]) }} %.</p>
tables:
  - name: "Table 4.1"
    file: tables/table_4_1.csv
    caption: "two-mass passive systems, mw/mb = 0.200"
    key: [group, no]
    show: [gamma]
    compare: {sws_cm: 0.01, rcp: 0.01, dtl_n: 0.01, fn_hz: 0.01}
  - name: "Table 4.2"
    file: tables/table_4_2.csv
    caption: "two-mass passive systems, mw/mb = 0.125"
    key: [group, no]
    show: [gamma]
    compare: {sws_cm: 0.01, rcp: 0.01, dtl_n: 0.01, fn_hz: 0.01}
  - name: "Table 4.3"
    file: tables/table_4_3.csv
    caption: "changes from reducing the mass ratio from 0.2 to 0.125 (%; + is an improvement); absolute tolerance 0.3 percentage points"
    key: [group, no]
    show: [gamma]
    compare: {rcp_pct: {abs: 0.3}, dtl_pct: {abs: 0.3}, fn_pct: {abs: 0.3}}
  - name: "Absorber comparison"
    file: tables/absorber_gain.csv
    caption: "two- and three-mass systems at 2.5 cm, mw/mb = 0.125, ma/mw = 0.2 (section 4.3); gains in %, absolute tolerance 1 point"
    key: [system]
    show: [absorber_ratio, sws_cm, rcp, dtl_n, ks, cs, ka, ca]
    compare: {rcp_gain_pct: {abs: 1.0}, dtl_gain_pct: {abs: 1.0}}
  - name: "Least-DTL three-mass systems"
    file: tables/absorber_optima.csv
    caption: "raw simplex results and cubic least-squares fits (Figs 4.13, 4.14)"
    show: [mass_ratio, absorber_ratio, ks, cs, ka, ca, rcp, dtl_n, sws_cm, dtl_n_fit, converged]
figures:
  - {number: "4.1", file: figures/fig_4_1.png, rule: passive_diagrams, script: workflow/scripts/model_diagrams.py,
     caption: "Quarter car passive suspension system (eq 4.1) with the run's vehicle, mass ratios and road."}
  - {number: "4.2", file: figures/fig_4_2.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "Performance and design properties of two mass passive systems, mw/mb = 0.200."}
  - {number: "4.3", file: figures/fig_4_3.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "Performance and design properties of two mass passive systems, mw/mb = 0.125."}
  - {number: "4.4", file: figures/fig_4_4.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "Frequency responses and output mean square spectral densities, mw/mb = 0.200, SWS = 1.5 cm (systems 1, 3, 5)."}
  - {number: "4.5", file: figures/fig_4_5.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "As Fig 4.4, SWS = 2.0 cm."}
  - {number: "4.6", file: figures/fig_4_6.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "As Fig 4.4, SWS = 2.5 cm."}
  - {number: "4.7", file: figures/fig_4_7.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "Frequency responses and output mean square spectral densities, mw/mb = 0.125, SWS = 1.5 cm (systems 1, 3, 5)."}
  - {number: "4.8", file: figures/fig_4_8.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "As Fig 4.7, SWS = 2.0 cm."}
  - {number: "4.9", file: figures/fig_4_9.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "As Fig 4.7, SWS = 2.5 cm."}
  - {number: "4.10", file: figures/fig_4_10.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "Ride comfort and dynamic tyre load variation of two mass passive systems, mw/mb = 0.200."}
  - {number: "4.11", file: figures/fig_4_11.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "Ride comfort and dynamic tyre load variation of two mass passive systems, mw/mb = 0.125."}
  - {number: "4.12", file: figures/fig_4_12.png, rule: passive_diagrams, script: workflow/scripts/model_diagrams.py,
     caption: "Three mass passive suspension system (eq 4.5): a damped absorber on the wheel, with the run's least-DTL design at the comparison working space (tables/absorber_gain.csv)."}
  - {number: "4.13", file: figures/fig_4_13.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "Performance and design properties of least-DTL three mass passive systems, mw/mb = 0.2: search results and cubic fits."}
  - {number: "4.14", file: figures/fig_4_14.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "As Fig 4.13, mw/mb = 0.125."}
  - {number: "4.15", file: figures/fig_4_15.png, rule: passive_figures, script: workflow/scripts/passive_figures.py,
     caption: "Frequency responses and output spectral densities of two and three mass systems, mw/mb = 0.125, ma/mw = 0.20."}
errata:
  - "Table 4.3 and the 9 % / 4 % absorber gains of section 4.3 express an improvement relative to the <i>improved</i> system, (old - new)/new: row a1's RCP change is (1.9549 - 1.7854)/1.7854 = 9.5 %, not (1.9549 - 1.7854)/1.9549 = 8.7 %. This report follows the thesis's convention."
  - id: absorber-same-sws
    explains: [{table: "Absorber comparison", columns: [rcp_gain_pct]}]
    text: "Section 4.3 compares system (3) of Table 4.2 with a three-mass system 'having the same value of the suspension working space'. The least-DTL three-mass system at ma/mw = 0.2 has an SWS close to, not equal to, 2.5 cm, and it is that unconstrained optimum that gives the published 9 % and 4 %; constrained to exactly 2.5 cm the comfort gain is smaller (see the Absorber comparison table)."
  - id: table-4-2-c1
    explains: [{table: "Table 4.2", rows: [{group: c, no: 1}], columns: [rcp]}, {table: "Table 4.3", rows: [{group: c, no: 1}]}]
    text: "Table 4.2, row c1 (&gamma; = 0.200, 2.5 cm): the printed fn = 1.520 Hz gives an r.m.s. SWS of 2.487 cm, not 2.5 cm (RCP 1.3142 and DTL 795 N there, within 0.4 % of the printed 1.3166 and 798 N). Solving for exactly 2.5 cm gives fn = 1.507 Hz and RCP 1.300, 1.25 % below the printed value: the printed row was evidently read at a slightly smaller working space. The code keeps the root-found design; the deviation is marked in the table. Row c1 of Table 4.3 is computed from that printed row (its 12.1, 18.4 and -3.9 % follow from the printed 1.3166, 798 N and 1.520 Hz against Table 4.1), so it deviates with it."
