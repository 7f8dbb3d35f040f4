order: 85
title: "Best designs: the constrained optimum of every design row"
method: |
  <p><b>Problem.</b> For every design row of Tables 5.1, 5.2, 6.1-6.3 and 7.1, qsusp looks for the law of the row's
  structure (full-state or limited-state active force law; the semi-active law of the table's family without or with
  the passive damper; the 4 Hz slow-active law with the row's printed K<sub>s</sub> and C<sub>s</sub>) that minimises
  RCP subject to SWS = the row's SWS and DTL &le; the row's DTL, over its four gains k<sub>1</sub>..k<sub>4</sub>
  within physical bounds (table "Bounds"), directly rather than through the weights of an optimal-control index
  (the thesis's method, reproduced in each chapter's "own designs" table). A row is met when its SWS is within
  0.5 % of the target and its DTL at most 0.5 % above it (config <code>best.sws_rtol</code>, <code>best.dtl_rtol</code>); among
  the designs found, the least RCP on the constraints (to 10<sup>-4</sup> for the linear systems, 10<sup>-3</sup> for the
  semi-active ones, in log units) is kept, so no design is better only by using that tolerance.</p>
  <p><b>Starts.</b> Every row starts from its published law, its weight-family design where that met the row, the
  published laws of the other rows of its group and a seeded log-normal spread start (config <code>best.starts</code>).
  Published laws outside the bounds would not be used (none is).</p>
  <p><b>Linear systems</b> (Tables 5.1, 5.2, 7.1; <code>qsusp.search.slsqp_designs</code>): a seeded population around
  the starts is screened in one batched call of the one linear evaluator; scipy's SLSQP then runs from every start and
  the best screened candidates, with the objective, the equality (log SWS) and inequality (log DTL) constraints and
  their central-difference gradients taken from one batched evaluation of the nine-design stencil per iterate.</p>
  <p><b>Semi-active systems</b> (Tables 6.1-6.3; <code>qsusp.search.surrogate_designs</code>): the metrics come from the
  batch simulator on the five road profiles, whose switching makes them slightly noisy in the gains. A trust-region
  response-surface method: per iteration, 24 Latin-hypercube designs in the trust box of every start of every row of
  the table are simulated in ONE call; quadratics in the gains are fitted by least squares to log RCP, log SWS and
  log DTL, and SLSQP solves the fitted constrained problem in the box; the centre moves to the best simulated design
  (log RCP + 20 &times; constraint violation), and the box halves when nothing improved. The surrogate finds the basin,
  not the simulator's own optimum, so each row's design is then polished by SLSQP on the simulated metrics themselves
  (the same five profiles throughout, so the metrics are a deterministic function of the gains; central differences of
  1 % of each gain, above the ~10<sup>-4</sup> jumps the switching events make; config <code>best.semiactive.polish_*</code>),
  the rows' stencils simulated together. rcp_ci_pct is the half-width of
  the 95 % Student-t interval of the RCP over the five road ensembles, in per cent.</p>
  <p><b>Corrected target.</b> Table 5.1 row (a)3 uses DTL 862 N, the value its printed gains give (826 is a transposition;
  see the errata of chapter 5); the table's <code>target_note</code> says so. Where a published linear law, evaluated
  here, uses less DTL than its row's target by more than the dominance tolerance (Table 7.1 (c)1: its printed law sits at
  2.25 cm and 818.7 N, not at 2.5 cm and 823 N), that DTL is the row's target, so that a best design cannot buy its RCP
  with more tyre load than the law it is compared with (<code>qsusp.search.best_problems</code>; target_note).</p>
  <p><b>Against the published laws as simulated.</b> For Tables 6.1-6.3 the fair comparison is in one simulator: where a
  published law simulates at another DTL than printed, the row's DTL target is the simulated value (target_note), and a best
  design dominates (dominates_published) when it meets its row's SWS and DTL targets with DTL and RCP no higher than the
  published law's as simulated (rcp_published_sim, dtl_published_sim_n; within 0.5 %):
  {% for name in ["Table 6.1 (best)", "Table 6.2 (best)", "Table 6.3 (best)"] %}{% set t = tables[name] %}{{ name | replace(" (best)", "") }}
  {{ t[t.dominates_published == True] | length }} of {{ t | length }}{{ ", " if not loop.last else "." }}{% endfor %}
  Where no design meets a row, dtl_floor_n is never above a design of the table found at that working space.
  The linear tables are judged the same way against their published laws as the one evaluator gives them:
  {% for name in ["Table 5.1 (best)", "Table 5.2 (best)", "Table 7.1 (best)"] %}{% set t = tables[name] %}{{ name | replace(" (best)", "") }}
  {{ t[t.dominates_published == True] | length }} of {{ t | length }}{{ ", " if not loop.last else "." }}{% endfor %}
  Where a row does not dominate, its <code>reason</code> says why
  {%- for name in ["Table 5.1 (best)", "Table 5.2 (best)", "Table 7.1 (best)"] %}{% set t = tables[name] %}{% for _, r in t[t.dominates_published == False].iterrows() %}
  ({{ name | replace(" (best)", "") }} row {{ r.group }}{{ r.no }}: {{ r.reason }}){% endfor %}{% endfor %}.</p>
  <p><b>Rows not met.</b> Where no design meets a row, dtl_floor_n is the least DTL the structure reaches at the row's
  SWS (the same search minimising DTL with the SWS fixed), which shows how far the printed row lies beyond the
  structure's reach in this simulation.
  {% set t = tables["Table 6.3 (best)"] %}{% set miss = t[t.targets_met == False] %}
  {% if miss | length %}In Table 6.3: {% for _, r in miss.iterrows() %}row {{ r.group }}{{ r.no }} asks for
  {{ "%.0f" | format(r.dtl_target_n) }} N at {{ "%.1f" | format(r.sws_target_cm) }} cm, the structure's floor is
  {{ "%.1f" | format(r.dtl_floor_n) }} N{{ "; " if not loop.last else "." }}{% endfor %}
  The published laws of these rows give {% set c = tables["Table 6.3 check"] %}{% for _, r in miss.iterrows() %}{% for _, k in c.iterrows() if k.group == r.group and k.no == r.no %}{{ "%.0f" | format(k.dtl_n) }} N{% endfor %}{{ ", " if not loop.last }}{% endfor %}
  in the same simulation, above their printed DTL as well.{% else %}Every row of Table 6.3 is met.{% endif %}</p>
  <p><b>Rows on a bound.</b> {% for name in ["Table 5.1 (best)", "Table 5.2 (best)", "Table 6.1 (best)", "Table 6.2 (best)", "Table 6.3 (best)", "Table 7.1 (best)"] %}{% set t = tables[name] %}{% set b = t[t.on_bound.notna()] %}{% if b | length %}{{ name }}: {% for _, r in b.iterrows() %}{{ r.group }}{{ r.no }} ({{ r.on_bound }}){{ ", " if not loop.last }}{% endfor %}. {% endif %}{% endfor %}
  A law on a bound would improve further with a larger gain, i.e. the comfort optimum of that structure lies beyond the
  physical range: for the limited-state active laws of group (c) a large body-velocity (skyhook) gain k<sub>4</sub>, for the
  slow-active laws large displacement demands k<sub>1</sub>, k<sub>2</sub> (the actuator cancelling the spring's static
  stiffness).</p>
tables:
  - name: "Bounds"
    file: tables/best_bounds.csv
    caption: "physical bounds of the best-design searches (config best.bounds); every published law lies inside them, at most a quarter of each"
    show: [laws, tables, parameter, lower, upper, unit]
  - name: "Table 5.1 (best)"
    file: tables/table_5_1_best.csv
    caption: "full-state active laws: best design at each row's SWS and DTL beside the published law and the weight-family design (rcp_gain_pct = improvement over the published RCP)"
    key: [group, no]
    show: [k1, k2, k3, k4, sws_cm, sws_target_cm, dtl_n, dtl_target_n, rcp, rcp_thesis, rcp_weight_family, rcp_gain_pct, targets_met, on_bound, start, evaluations, seconds, target_note, rcp_published_sim, dtl_published_sim_n, dominates_published]
  - name: "Table 5.2 (best)"
    file: tables/table_5_2_best.csv
    caption: "limited-state active laws (x1, x2, x1', x2' measured): best designs"
    key: [group, no]
    show: [k1, k2, k3, k4, sws_cm, sws_target_cm, dtl_n, dtl_target_n, rcp, rcp_thesis, rcp_weight_family, rcp_gain_pct, targets_met, on_bound, start, evaluations, seconds, rcp_published_sim, dtl_published_sim_n, dominates_published, target_note]
  - name: "Table 6.1 (best)"
    file: tables/table_6_1_best.csv
    caption: "semi-active laws from full-state laws, no passive damper: best designs (simulated, five road profiles)"
    key: [group, no]
    show: [k1, k2, k3, k4, sws_cm, sws_target_cm, dtl_n, dtl_target_n, rcp, rcp_thesis, rcp_weight_family, rcp_gain_pct, rcp_ci_pct, off_fraction, targets_met, on_bound, start, evaluations, seconds, dtl_floor_n, rcp_published_sim, dtl_published_sim_n, dominates_published, target_note]
  - name: "Table 6.2 (best)"
    file: tables/table_6_2_best.csv
    caption: "semi-active laws from limited-state laws, no passive damper: best designs"
    key: [group, no]
    show: [k1, k2, k3, k4, sws_cm, sws_target_cm, dtl_n, dtl_target_n, rcp, rcp_thesis, rcp_weight_family, rcp_gain_pct, rcp_ci_pct, off_fraction, targets_met, on_bound, start, evaluations, seconds, dtl_floor_n, rcp_published_sim, dtl_published_sim_n, dominates_published, target_note]
  - name: "Table 6.3 (best)"
    file: tables/table_6_3_best.csv
    caption: "semi-active laws from limited-state laws with the passive damper k3: best designs; dtl_floor_n = the least DTL of the family at the row's SWS where the row is not met"
    key: [group, no]
    show: [k1, k2, k3, k4, sws_cm, sws_target_cm, dtl_n, dtl_target_n, rcp, rcp_thesis, rcp_weight_family, rcp_gain_pct, rcp_ci_pct, off_fraction, targets_met, on_bound, start, evaluations, seconds, dtl_floor_n, rcp_published_sim, dtl_published_sim_n, dominates_published, target_note]
  - name: "Table 6.3 check"
    file: tables/table_6_3_check.csv
    caption: "the printed Table 6.3 laws simulated (as in chapter 6), for the rows' reach"
    key: [group, no]
    show: [k1, k2, k3, k4, rcp, rcp_thesis, dtl_n, dtl_n_thesis, sws_cm, sws_cm_thesis]
  - name: "Table 7.1 (best)"
    file: tables/table_7_1_best.csv
    caption: "slow-active laws (4 Hz) with each row's printed Ks and Cs: best designs"
    key: [group, no]
    show: [ks, cs, k1, k2, k3, k4, sws_cm, sws_target_cm, dtl_n, dtl_target_n, rcp, rcp_thesis, rcp_weight_family, rcp_gain_pct, targets_met, on_bound, start, evaluations, seconds, dtl_floor_n, rcp_published_sim, dtl_published_sim_n, dominates_published, target_note]
figures: []
