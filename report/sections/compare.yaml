order: 80
title: "Chapters 8 and 9: Comparison of all systems and the conclusions"
method: |
  {% set c = tables["Claims of chapters 8 and 9"] %}{% set r = tables["Working-space ratios"] %}{% set s = tables["Scaling run"] %}
  <p><b>Figures 8.1-8.3</b> plot RCP against DTL of every system type at 2.5, 2.0 and 1.5 cm working space, read from the
  chapters' own-design tables (Tables 4.1, 4.2, 5.1, 5.2, 6.1-6.3, 7.1 and the three-mass system of
  <code>tables/absorber_gain.csv</code>, at 2.5 cm only); nothing is recomputed here (rules <code>compare_systems</code>,
  <code>compare_figures</code>). {% set sy = tables["Systems compared"] %}{{ (sy | length) - sy.on_target.sum() }} of {{ sy | length }}
  systems miss their group's working space by more than the configured tolerance (their searches did not meet the
  target); they are drawn hollow and left out of the claims.</p>
  <p><b>Scaling.</b> For a one-slope road every r.m.s. value is proportional to &radic;(B<sub>1</sub>U<sup>n<sub>1</sub>-1</sup>),
  so the parameter that matters is SWS / &radic;(B<sub>1</sub>U<sup>1.5</sup>):
  {% for _, row in r.iterrows() %}{{ "%.3f" | format(row.ratio) }} at {{ row.sws_cm }} cm{{ ", " if not loop.last }}{% endfor %}
  (B<sub>1</sub> = {{ config.road.roughness | sci }}, U = {{ config.road.speed | g }} m/s). The scaling run re-evaluates the {{ s | length }} systems of
  Table 4.1 with {{ "%g" | format(s.factor.iloc[0]) }} times the roughness through <code>qsusp.linear.evaluate</code>: every RCP,
  {% set ratios = s[["rcp_ratio", "dtl_n_ratio", "sws_cm_ratio"]] %}
  DTL and SWS is multiplied by a factor between {{ "%.6f" | format(ratios.min().min()) }} and {{ "%.6f" | format(ratios.max().max()) }},
  so the {% for _, row in r.iterrows() %}{{ row.sws_cm }}{{ ", " if not loop.last }}{% endfor %} cm systems become
  {% for _, row in r.iterrows() %}{{ "%g" | format(row.sws_cm_scaled) }}{{ ", " if not loop.last }}{% endfor %} cm systems.</p>
  <p><b>Claims.</b> Each quantitative statement of chapters 8 and 9 is decided from the output tables by
  <code>qsusp.compare.evaluate_claims</code> (rule <code>compare_claims</code>); the thresholds that turn words such as
  "nearly as well" or "small" into numbers are in <code>config.yaml</code> under <code>compare.claims</code>, and each claim's
  evidence column states the one it used. Two system types are compared at equal tyre load: each type's RCP is
  interpolated along its RCP-DTL curve and the relative gap is averaged over the DTL range both cover. This is how close two
  curves of Figs 8.1-8.3 lie; comparing only the best RCP of each type would reward a system for spending more tyre load.
  {{ c.holds.sum() }} of {{ c | length }} claims hold on the reproduced results.</p>
  {% set b = tables["Claims of chapters 8 and 9 on the best designs"] %}
  <p><b>The claims on converged optima.</b> The same claims decided again with qsusp's best designs (chapter "Best designs",
  the rows that meet their targets) in place of the weight-family designs of Tables 5.1-7.1 (rule
  <code>compare_claims_best</code>): {{ b.holds.sum() }} of {{ b | length }} hold.
  {% set changed = [] %}{% for _, r in c.iterrows() %}{% for _, q in b.iterrows() if q.id == r.id and q.holds != r.holds %}{% set _ = changed.append((r.id, r.holds, q.holds)) %}{% endfor %}{% endfor %}
  {% if changed %}The verdict changes for {% for id, before, after in changed %}<code>{{ id }}</code> ({{ "holds" if before else "fails" }} &rarr; {{ "holds" if after else "fails" }}){{ ", " if not loop.last }}{% endfor %};
  every other conclusion survives converged optima.{% else %}No verdict changes: every conclusion that holds on the thesis's designs also holds on converged optima, and none that fails is rescued.{% endif %}</p>
tables:
  - name: "Working-space ratios"
    file: tables/ch8_ratios.csv
    caption: "SWS / sqrt(B1 U^1.5) of Figs 8.1-8.3, and the working spaces they stand for at 4 B1 (absolute tolerance 0.005)"
    key: [sws_cm]
    show: [sws_cm_scaled]
    compare: {ratio: {abs: 0.005}}
  - name: "Scaling run"
    file: tables/ch8_scaling.csv
    caption: "the Table 4.1 systems at B1 and at 4 B1: ratios of every r.m.s. value"
    key: [group, no]
    show: [ks, cs, rcp, rcp_scaled, dtl_n, dtl_n_scaled, sws_cm, sws_cm_scaled, rcp_ratio, dtl_n_ratio, sws_cm_ratio]
  - name: "Systems compared"
    file: tables/ch8_systems.csv
    caption: "every system of the chapters' own-design tables plotted in Figs 8.1-8.3; on_target: working space within the configured tolerance of its group's (the others are hollow in the figures and left out of the claims)"
    key: [table, group, no]
    show: [type, rcp, dtl_n, sws_cm, sws_target_cm, on_target]
  - name: "Claims of chapters 8 and 9"
    file: tables/claims.csv
    caption: "each quantitative claim, the evidence and rule deciding it, the deciding number and whether it holds"
    show: [id, claim, chapter, evidence, value, holds]
  - name: "Claims of chapters 8 and 9 on the best designs"
    file: tables/claims_best.csv
    caption: "the same claims decided on qsusp's best designs of Tables 5.1-7.1 (rows meeting their targets) instead of the weight-family designs"
    show: [id, claim, evidence, value, holds]
  - name: "Systems compared (best designs)"
    file: tables/ch8_systems_best.csv
    caption: "the systems of Figs 8.1-8.3 with the best designs of Tables 5.1-7.1 (rows meeting their targets), as plotted with stars"
    key: [table, group, no]
    show: [type, rcp, dtl_n, sws_cm, sws_target_cm, on_target]
figures:
  - {number: "8.1", file: figures/fig_8_1.png, rule: compare_figures, script: workflow/scripts/compare_figures.py,
     caption: "Ride comfort and dynamic tyre load variation of different suspension systems, SWS = 2.5 cm (numbers: row of each chapter's table; hollow markers: own designs whose search missed the working space; stars: qsusp's best designs of Tables 5.1-7.1 at the same rows, in the colour of their type)."}
  - {number: "8.2", file: figures/fig_8_2.png, rule: compare_figures, script: workflow/scripts/compare_figures.py,
     caption: "As Fig 8.1, SWS = 2.0 cm."}
  - {number: "8.3", file: figures/fig_8_3.png, rule: compare_figures, script: workflow/scripts/compare_figures.py,
     caption: "As Fig 8.1, SWS = 1.5 cm."}
errata:
  - "Chapter 8: 'at 2.5 cm the passive systems with 0.125 mass ratio perform better than all the other types' holds for tyre load (they have the least DTL of all) but not literally on the thesis's own tables: the semi-active and slow-active systems of highest DTL (Tables 6.1-6.3, 7.1, row c3) reach a lower RCP than any 0.125 passive system of Table 4.2."
  - "Chapter 9: 'no big differences between full and limited state feedback active systems' holds for the best RCP of each group, but at equal tyre load the thesis's own Table 5.2 is about 13 % worse in RCP than Table 5.1 at 2.5 cm (5 % at 2.0 cm; better at 1.5 cm), so the height sensor is worth most at the largest working space, as chapter 8 also says."
  - "Chapter 8: 'increasing the range of stiffness variation will provide only small additional benefits' holds under conditions (b) and (c) of the appendix, where the working space limits the softest setting, but under condition (a) a further halving of the stiffness (to a quarter of conventional) improves the RCP substantially again (see the claims table)."
  - "Chapters 8 and 9: the rough-road (condition c) statements about the adjustable systems are against 'an estimate of the standard vehicle performance (with frequent limit stop contact)' that the thesis does not give; against the standard car's linear values they do not hold, because that car uses more working space (6.45 cm) than the 4 cm the adjusted systems are held to."
