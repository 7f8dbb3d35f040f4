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
    show: [claim, chapter, evidence, value, holds]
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
