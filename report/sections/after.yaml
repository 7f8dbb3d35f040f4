order: 110
title: "After the thesis: inerter struts and road preview, at equal working space and tyre load"
method: |
  {% set lay = tables["Inerter layouts"] %}{% set gap = tables["Inerter gap"] %}{% set cl = tables["After claims"] %}
  {% set sat = tables["Preview saturation"] %}{% set st = tables["Inerter stiffness"] %}
  <p><b>Inerter struts.</b> An inerter's force is b times the relative acceleration of its terminals (admittance b s, the
  dual of a spring's k/s). Five struts between body and wheel (Fig after.1), each a network of the spring k<sub>s</sub>, the
  damper c<sub>s</sub>, one inerter b and at most one further spring k<sub>2</sub>, the class of struts with one damper and one
  inerter Smith and Wang compared on a quarter car, named after their networks (|| parallel, - series):
  {% for r in lay.itertuples() %}<code>{{ r.layout }}</code> ({{ r.network }}){{ ", " if not loop.last }}{% endfor %}, beside the
  conventional strut (ks || cs). Each is a <code>LinearModel</code> for the one evaluator (<code>qsusp.inerter.strut_model</code>: the
  parallel inerter enters the mass matrix, a series branch adds its own states); the table's <code>admittance</code> column is each
  row's Y(s) as a Python expression a reader can evaluate. Bounds (config <code>inerter.bounds</code>): b &le;
  {{ config.inerter.bounds.b_kg.max }} kg (rack-and-pinion and ball-screw inerters of about 1 kg give a few hundred kg),
  k<sub>s</sub> &ge; {{ config.inerter.bounds.ks.min }} N/m (a static sag of at most 0.5 m). For each working space the
  conventional strut's least-RCP design is found first; every layout is then designed at that design's SWS and DTL (rows
  <code>no</code> 0), and at the SWS and DTL of every Table 5.1 row (the full-state active rows), by the constrained optimiser of the
  best-designs chapter (<code>qsusp.search.best_designs</code>, SLSQP); where a row is out of reach its least DTL at the row's SWS is
  given (status <code>dtl floor</code>).</p>
  <p><b>Result.</b> {% for r in lay.itertuples() %}<code>{{ r.layout }}</code>: largest RCP gain over the conventional strut
  {{ "%.2f" | format(r.largest_gain_pct) }} % (row ({{ r.at_group }}){{ r.at_no }}, k<sub>s</sub> = {{ "%.0f" | format(r.at_ks) }} N/m,
  b = {{ "%.3g" | format(r.at_b_kg) }} kg), {{ r.rows_met }} rows met against the conventional strut's {{ r.conventional_met }},
  DTL up to {{ "%.0f" | format(r.largest_floor_cut_n) }} N below the conventional strut's least at the same SWS.
  {% endfor %} At these best designs b is {{ lay.at_b_kg.round(3).tolist() | join(", ") }} kg: with the thesis's road and W2
  comfort weighting, held to the same SWS and DTL, the optimum takes the softest spring the bounds allow and there an inerter buys
  next to nothing; what the layouts with k<sub>2</sub> gain comes from k<sub>2</sub> in series with the damper (a relaxation damper that
  lowers the tyre load), not from b. At equal SWS and DTL the best
  strut recovers {% for r in gap.itertuples() %}{{ "%.2f" | format(r.recovered_pct) }} % ({{ r.sws_target_cm }} cm){{ ", " if not loop.last }}{% endfor %}
  of the RCP gap between the conventional strut and the full-state active law (table "Inerter gap").
  <i>At a held spring</i> (table "Inerter stiffness": least RCP of each layout at fixed k<sub>s</sub>, no SWS or DTL limit, as Smith and
  Wang asked; they report gains that grow with the static stiffness):
  {% for lay in st.layout.unique() if lay != "conventional" %}{% set p = st[st.layout == lay] %}<code>{{ lay }}</code>
  {{ "%.1f" | format(p.rcp_gain_pct.iloc[0]) }} % at {{ "%.0f" | format(p.ks.iloc[0] / 1000) }} kN/m to
  {{ "%.1f" | format(p.rcp_gain_pct.iloc[-1]) }} % at {{ "%.0f" | format(p.ks.iloc[-1] / 1000) }} kN/m
  ({{ "grows with k<sub>s</sub>" if p.rcp_gain_pct.iloc[-1] > p.rcp_gain_pct.iloc[0] else "does not grow with k<sub>s</sub>" }}){{ ", " if not loop.last }}{% endfor %};
  but they are bought partly with working space (the layouts' SWS is larger than the conventional strut's at the same k<sub>s</sub>);
  held to the same SWS and DTL, the softest spring wins and the inerter's share vanishes.</p>
  <p><b>Road preview.</b> The LQ law of chapter 5's index (weights q<sub>1</sub>, q<sub>2</sub>, R = 1) with the road velocity (white, as in
  the chapter's design) known tau = d / U ahead: u = -F x + &int;<sub>0</sub><sup>tau</sup> k(&sigma;) x&#775;<sub>0</sub>(t + &sigma;) d&sigma;,
  F the full-state law of Table 5.1 and k(&sigma;) = -R<sup>-1</sup> B<sup>T</sup> exp(A<sub>c</sub><sup>T</sup> &sigma;) P G
  (the continuous-time finite-preview solution; <code>qsusp.preview</code>), evaluated on the thesis's spectrum by the one evaluator
  with the feed-forward T(j&omega;) = j&omega; &int; k(&sigma;) e<sup>j&omega;&sigma;</sup> d&sigma; in closed form (the preview's advance
  e<sup>j&omega;tau</sup>) rather than a delay chain, which would be exact only below N/(2 tau) rad/s. Table "Preview" holds Table 5.1's
  weights with every preview, "Preview best" the least-RCP preview law at each row's SWS and DTL. With the weights held the SWS and DTL
  move (the law spends the preview on tyre load as much as on comfort), and the RCP is not monotone at short previews (the index J falls
  monotonically, by &int;k<sup>2</sup>, tested); beyond T a further {{ config.preview.claim_step_s }} s buys less than
  {{ config.preview.claim_gain_pct }} % RCP: T = {{ sat.saturation_s.min() }}-{{ sat.saturation_s.max() }} s
  ({{ sat.saturation_m.min() }}-{{ sat.saturation_m.max() }} m at the configured speed).</p>
  <p><b>Claims.</b> {% for r in cl.itertuples() %}{{ r.claim }}: <b>{{ "%.3g" | format(r.value) }}</b> ({{ r.evidence }}).
  {% endfor %}</p>
tables:
  - name: "After claims"
    file: tables/after_claims.csv
    caption: "the chapter's claims, computed by qsusp (value: X, Y or T of the statement)"
    show: [id, claim, value, holds, evidence]
  - name: "Inerter layouts"
    file: tables/inerter_layouts.csv
    caption: "per layout: largest RCP gain over the best conventional strut at equal targets and where, rows met, the DTL cut where the conventional strut is out of reach"
    show: [layout, network, largest_gain_pct, at_group, at_no, at_ks, at_b_kg, at_k2, rows_met, conventional_met, rows_met_where_conventional_not, largest_floor_cut_n]
  - name: "Inerter gap"
    file: tables/inerter_gap.csv
    caption: "share of the RCP gap between the conventional strut and the full-state law recovered by the best strut, at each working space's conventional optimum"
    show: [group, sws_target_cm, dtl_target_n, rcp_conventional, best_layout, rcp_layout, rcp_active, recovered_pct]
  - name: "Inerter stiffness"
    file: tables/inerter_stiffness.csv
    caption: "least RCP of each layout at a held static stiffness, no SWS or DTL limit (rcp_gain_pct against the conventional strut at the same ks)"
    show: [layout, ks, cs, b_kg, k2, rcp, dtl_n, sws_cm, rcp_gain_pct, on_bound]
  - name: "Inerter best"
    file: tables/inerter_best.csv
    caption: "best design of each strut layout at each row's SWS and DTL (no 0: the conventional optimum's), beside the best conventional strut"
    show: [layout, group, no, sws_target_cm, dtl_target_n, ks, cs, b_kg, k2, rcp, dtl_n, sws_cm, rcp_gain_pct, status, on_bound]
  - name: "Preview"
    file: tables/preview.csv
    caption: "Table 5.1's weights with preview tau (rcp_gain_pct against the same weights without preview; first rows, all in the file)"
    show: [preview_s, preview_m, group, no, q1, q2, rcp, dtl_n, sws_cm, rcp_gain_pct]
    max_rows: 15
  - name: "Preview best"
    file: tables/preview_best.csv
    caption: "least-RCP preview law at each Table 5.1 row's SWS and DTL (rcp_gain_pct against the row's full-state law)"
    show: [preview_s, group, no, q1, q2, rcp, dtl_n, sws_cm, rcp_gain_pct, targets_met, on_bound]
  - name: "Preview saturation"
    file: tables/preview_saturation.csv
    caption: "per row, the preview beyond which a further step buys less than the configured RCP gain"
    show: [group, no, saturation_s, saturation_m, gain_at_saturation_pct]
figures:
  - {number: "after.1", file: figures/fig_after_1.png, rule: after_figures, script: workflow/scripts/after_figures.py,
     caption: "The strut layouts between wheel and body: conventional, parallel inerter, damper in series with the inerter, and the two layouts with a further spring k2."}
  - {number: "after.2", file: figures/fig_after_2.png, rule: after_figures, script: workflow/scripts/after_figures.py,
     caption: "RCP against DTL at 2.5 cm of every system type of chapter 8 with the inerter struts and the least-RCP preview laws (as Fig 8.1)."}
  - {number: "after.3", file: figures/fig_after_3.png, rule: after_figures, script: workflow/scripts/after_figures.py,
     caption: "RCP of Table 5.1's full-state laws against the preview time (weights held), and the least-RCP preview laws at each row's SWS and DTL (stars)."}
