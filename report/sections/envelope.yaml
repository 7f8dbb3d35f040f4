order: 100
title: "Beyond the thesis: every system over the operating envelope (ISO 8608 roads, ISO 2631-1 comfort, fixed against adaptive)"
method: |
  {% set s = data["summary"] %}{% set g = tables["Adaptive gains"] %}{% set rc = tables["Road classes"] %}
  {% set th = rc[rc.road_class == "thesis"].iloc[0] %}{% set wc = tables["Weighting check"] %}
  {% set e = tables["Envelope"] %}
  <p><b>Roads.</b> ISO 8608 writes a road as Gd(n) = Gd(n<sub>0</sub>) (n / n<sub>0</sub>)<sup>-w</sup>, n<sub>0</sub> = 0.1
  cycles/m, with classes A-H at geometric means Gd(n<sub>0</sub>) = 16, 64, &hellip;, 262144 &times; 10<sup>-6</sup> m<sup>3</sup>,
  each spanning a factor 2 either side, and waviness w = 2 (white road velocity). That is the thesis's one-slope road with
  B<sub>1</sub> = Gd(n<sub>0</sub>) n<sub>0</sub><sup>w</sup> and n<sub>1</sub> = w (<code>qsusp.road.iso_road</code>, a
  <code>Road</code> the evaluator takes as it takes the thesis's). Conversely the thesis's road (B<sub>1</sub> = 3.14&times;10<sup>-6</sup>,
  n<sub>1</sub> = 2.5) has Gd(n<sub>0</sub>) = B<sub>1</sub> n<sub>0</sub><sup>-2.5</sup> = {{ "%.3g" | format(th.gd_n0_m3) }} m<sup>3</sup>:
  <b>class {{ th.iso_class }}</b> ({{ "%.3g" | format(th.gd_lower_m3) }} to {{ "%.3g" | format(th.gd_upper_m3) }} m<sup>3</sup>), within
  {{ "%.0f" | format(100 * (th.gd_n0_m3 / rc[rc.road_class == th.iso_class].gd_n0_m3.iloc[0] - 1) | abs) }} % of that class's mean, but
  steeper (w = 2.5), so rougher than class {{ th.iso_class }} at long wavelengths and smoother at short ones (Fig env.1).
  Profiles of an ISO road are synthesised by the same eq 3.3 sine sum on the band's lines with the configured seed
  (<code>qsusp.road.road_profiles</code>).</p>
  <p><b>Comfort weightings.</b> <code>qsusp.weighting</code> adds ISO 2631-1 W<sub>k</sub> and BS 6841 W<sub>b</sub> (the ISO 8041
  band-limit, acceleration-velocity transition and upward-step filters) beside the thesis's W2, which is unchanged; the
  weighted r.m.s. acceleration a<sub>w</sub> = &radic;(&int;|W<sub>k</sub>(f)|<sup>2</sup> S<sub>acc</sub>(f) df) is integrated
  on the envelope's band ({{ s.band.f_min }}-{{ s.band.f_max }} Hz, below) like every other r.m.s. value of the envelope (the
  weightings table and Fig env.2 show the factors on the thesis's {{ tables["Weightings"].f_hz.min() }}-{{ tables["Weightings"].f_hz.max() }} Hz lines).
  Against the standard's tabulated W<sub>k</sub> at its {{ wc[wc.weighting == "wk"] | length }} one-third-octave frequencies the filter
  deviates by at most {{ "%.2f" | format(100 * ((wc[wc.weighting == "wk"].w / wc[wc.weighting == "wk"].w_thesis - 1) | abs).max()) }} %
  ({% set wb_ = wc.query("weighting == 'wk' and in_band") %}{{ "%.2f" | format(100 * ((wb_.w / wb_.w_thesis - 1) | abs).max()) }} %
  in the band); W<sub>b</sub> gives {{ "%.4f" | format(wc[wc.weighting == "wb"].w.iloc[0]) }} at the ISO 8041 reference frequency
  (tabulated {{ wc[wc.weighting == "wb"].w_thesis.iloc[0] }}); no public W<sub>b</sub> table over frequency was available to check
  more points. The comfort words are ISO 2631-1 Annex C's, whose ranges overlap; each reaction is taken from the lower end of its
  range to the start of the next (below 0.315 m/s<sup>2</sup> not uncomfortable, 0.315 a little, 0.5 fairly, 0.8 uncomfortable,
  1.25 very, above 2 extremely uncomfortable).</p>
  <p><b>Systems and conditions.</b> {{ tables["Envelope systems"] | length }} systems (table below): the chapter 4-7 designs as
  published at 2.5 cm (the passive rows from their printed f<sub>n</sub> and &gamma;, the laws from their printed gains, the
  absorber from the passive chapter's least-DTL design at 2.5 cm) and the appendix's cars on the appendix's vehicle, which
  were designed for their own roads and sit at {% for p in s.systems if "appendix" in p.system %}{{ "%.2f" | format(p.design_sws_cm) }}{{ " and " if not loop.last }}{% endfor %} cm
  on the thesis's road at 20 m/s; over roads {{ e.road.unique().tolist() | join(", ") }} at {{ e.speed_ms.unique().tolist() | map("int") | join(", ") }} m/s on the configured
  band: {{ s.n_conditions }} conditions, no two of the same temporal spectrum (an ISO class at 4U is the next class at U, so the
  speeds are chosen with no ratio of 4; the study refuses a configuration that repeats one). Where the best-designs tables exist
  their (c)2 rows with targets met join as "best &hellip;" systems.{% if s.registry_systems %} The registered system types
  beyond the thesis (chapter "After the thesis") join through the registry (<code>qsusp.envelope.registry_systems</code>, no
  branch per type) with their ({{ s.registry_row[0] }}){{ s.registry_row[1] }} designs whose targets were met:
  {% for p in s.registry_systems %}{{ p.system }}{{ ", " if not loop.last }}{% endfor %}. The preview law's road sensor sits
  {{ s.preview_distance_m }} m ahead of the wheel: a sensor is fixed on the car, so the distance is what stays the same and
  the preview time is d / U at each speed (its fixed design keeps the weights designed for d / U at the designs' speed, its
  feed-forward kernel is the optimal one for the preview of each speed).{% endif %} The {{ s.n_linear }} linear fixed designs (passive two- and three-mass, active, slow-active: state spaces of
  different sizes padded with decoupled stable states, <code>qsusp.linear.stack_models</code>) over all roads and speeds are
  <b>one call</b> of <code>qsusp.linear.evaluate</code> (the road batch broadcast against the design batch):
  {{ "%.1f" | format(1000 * s.linear_fixed_seconds) }} ms on this machine.{% if s.n_semiactive %} The semi-active ones are
  <b>one <code>qsusp.semiactive.simulate</code> batch per spectrum shape</b> ({{ s.semiactive_lanes.spectrum_shapes }}: the ISO
  slope and the thesis's), every law of every system, fixed and candidate, as a lane over the seeded profiles
  ({{ s.semiactive_lanes.simulated_lanes }} lanes); every condition of a shape follows by scaling (below), so no simulation runs per
  condition ({{ "%.0f" | format(s.semiactive_seconds) }} s in all, the long statistics simulations included).{% endif %}
  The DTL ratio divides the r.m.s. tyre load by the static wheel load (all masses times g).</p>
  <p><b>Band.</b> The envelope integrates on {{ s.band.f_min }}-{{ s.band.f_max }} Hz in {{ s.band.df }} Hz lines, not the thesis's
  {{ s.thesis_band.f_min }}-{{ s.thesis_band.f_max }} Hz (which the chapters keep): up to ISO 2631-1's 80 Hz for a<sub>w</sub>, whose
  W<sub>k</sub> carries the standard's own band-limiting filters (so what lies below 0.5 Hz is weighted out as the standard
  asks), and down to where DTL and SWS converge, the road spectrum extended over the whole band. The band-convergence table
  sets each system on both bands at the thesis's road and 20 m/s: a<sub>w</sub> moves by at most
  {{ "%.1f" | format(s.band_aw_change_pct_max) }} %, DTL by up to {{ "%.0f" | format(s.band_dtl_change_pct_max) }} % and SWS by up to
  {{ "%.0f" | format(s.band_sws_change_pct_max) }} % (the laws that feed back the body's absolute position hold the body still against
  the long waves, so their working space follows the road there and keeps growing as the lower edge drops: no band converges
  it; their published 2.5 cm is a property of the thesis's 0.25 Hz cut).</p>
  <p><b>Probabilities.</b> p<sub>travel</sub>, the probability that |x<sub>1</sub> - x<sub>2</sub>| exceeds the travel limit of
  {{ s.travel_limit_cm }} cm, and p<sub>lift</sub>, the probability that the dynamic tyre load is below minus the static load (the
  tyre leaves the road), are exact Gaussian tails for the linear systems (p_travel_ci = p_lift_ci = 0), with Rice's formula for the
  expected bump-stop strikes per km (crossings of the travel limit, from the r.m.s. working space and its rate, divided by the
  speed). For the semi-active systems they are counted from simulated histories of the fixed and chosen laws on
  {{ s.statistics.n_profiles }} Gaussian profiles (random amplitude and phase on lines every 1/{{ s.statistics.duration }} Hz, so
  each profile is a Gaussian record of {{ s.statistics.duration }} s, not the lighter-tailed fixed-amplitude sine sum) with the
  95 % interval from batch means over the independent profiles (which accounts for the correlation of samples within a
  record; at least the rule-of-three bound of the sample count where every profile counts the same): p_travel_ci and p_lift_ci
  are its half-widths, at most {{ "%.3f" | format(100 * s.semiactive_max_p_travel_ci) if s.semiactive_max_p_travel_ci is not none else "-" }} %
  and {{ "%.3f" | format(100 * s.semiactive_max_p_lift_ci) if s.semiactive_max_p_lift_ci is not none else "-" }} % absolute; the strikes
  are counted too.</p>
  <p><b>Tyre contact.</b> A row keeps contact (contact_ok) while p<sub>lift</sub> &le; {{ s.contact_max_p_lift }} (the Gaussian
  3&sigma; tail: an r.m.s. dynamic load of a third of the static load). <b>{{ s.rows_contact_lost }} of the {{ s.rows }} rows</b>
  lose contact; there the always-in-contact models, and every r.m.s. value built on them, do not hold (hatched in Figs
  env.3-env.5). Every verdict below is computed over the conditions where a system's fixed and adaptive rows both keep contact,
  and the table states how many conditions each system loses (invalid_conditions). Of the thesis's own rows (printed DTL, Tables
  4.1-7.1) {% if s.thesis_rows_contact_lost %}{% for r in s.thesis_rows_contact_lost %}{{ r.table | replace("table_", "Table ") | replace("_", ".") }} {{ r.row }}
  (DTL ratio {{ "%.3f" | format(r.dtl_ratio) }}){{ ", " if not loop.last }}{% endfor %} crosses the limit{% else %}none crosses the limit{% endif %}.</p>
  <p><b>Scaling.</b> With Gd(n<sub>0</sub>) &times; 4 every linear r.m.s. value (RCP, a<sub>w</sub>, DTL, SWS, every system and
  condition) is multiplied by a factor between {{ "%.12f" | format(s.linear_scaling_min) }} and {{ "%.12f" | format(s.linear_scaling_max) }}.
  {% if s.semiactive_scaling_min is not none %}The semi-active simulations on the same seeded profiles times 2 give factors between
  {{ "%.9f" | format(s.semiactive_scaling_min) }} and {{ "%.9f" | format(s.semiactive_scaling_max) }}: the thesis's damper model
  is positively homogeneous (its switching condition (x&#775;<sub>1</sub> - x&#775;<sub>2</sub>) S.A.F. &gt; 0 and its lag do not
  change when every state is multiplied by the same factor; it would not be with a force limit or a damping range), and the study
  uses it: one simulation per spectrum shape serves every roughness and speed of that shape, the probabilities' thresholds
  divided by the factor instead.{% endif %}
  For the same reason every ISO condition (w = 2) is a scaled copy of every other, by &radic;(Gd(n<sub>0</sub>) U); the thesis's
  road (w = 2.5) is a different shape.</p>
  <p><b>Fixed against adaptive.</b> Fixed: the published 20 m/s design everywhere. Adaptive: in each condition, the same structure
  re-tuned from a batch of candidates evaluated in one call (linear) or one simulation batch (semi-active), the fixed design
  always among them: passive, the damping ratio on a {{ s.candidates.gamma.points }}-point log grid
  {{ s.candidates.gamma.min }}-{{ s.candidates.gamma.max }} with the spring fixed, or also the body frequency
  ({{ s.candidates.fn_hz.points }} points, {{ s.candidates.fn_hz.min }}-{{ s.candidates.fn_hz.max }} Hz, those whose static
  deflection g / (2&pi; f<sub>n</sub>)<sup>2</sup> is at most {{ s.candidates.static_deflection_max_m }} m; the
  "spring adapts" systems); absorber, the suspension damping; active, every law of the chapter-5 weight sweeps of its family;
  slow-active, the laws of the chapter-7 sweep at its (K<sub>s</sub>, C<sub>s</sub>); semi-active, every law of the chapter-6 sweep
  (<code>semiactive/sweep.csv</code>) of its parent family; an inerter strut, its damper (the damping-ratio grid on its
  main spring, the spring, inerter and second spring fixed); the preview law, the weights of the full-state sweep with the
  sensor's distance fixed; the standard car, its damping; the switched-stiffness car, each of its
  switchable springs ({{ s.switch_stiffnesses | join(", ") }} N/m) with any damping, the appendix's strategy.
  <b>The rule</b> (<code>qsusp.envelope.choose_adaptive</code>): the candidate of least {{ "a<sub>w</sub>" if s.adapt_comfort == "aw" else "RCP" }} among those whose r.m.s. working space is
  within {{ s.sws_limit_cm }} cm {% if s.hold_dtl %}and whose DTL is no larger than the fixed design's in the same condition (comfort may not be
  bought with road holding){% endif %}; failing that, the most comfortable within the working space alone; failing that, the least working space.
  {% if s.hold_dtl %}The other rule (comfort only, as the appendix's strategies) is reported beside it.{% endif %}</p>
  {% set over = g.fixed_over_limit %}
  <p><b>Results</b> (over the conditions that keep tyre contact). <i>Working space.</i> The fixed designs exceed {{ s.sws_limit_cm }} cm r.m.s. in between {{ over.min() }} and
  {{ over.max() }} of the {{ s.n_conditions }} conditions (table: fixed_over_limit; Fig env.4: the roughest class and the faster
  speeds on the next ones); there p<sub>travel</sub> averages {{ "%.0f" | format(100 * g.fixed_p_travel_mean_over.min()) }}-{{ "%.0f" | format(100 * g.fixed_p_travel_mean_over.max()) }} %
  against {{ "%.2f" | format(100 * g.adaptive_p_travel_mean_over.min()) }}-{{ "%.2f" | format(100 * g.adaptive_p_travel_mean_over.max()) }} % adapted,
  with a<sub>w</sub> changed by {{ "%+.1f" | format(0 - g.aw_change_pct_mean_over.max()) }} to {{ "%+.1f" | format(0 - g.aw_change_pct_mean_over.min()) }} %;
  {% if g.adaptive_over_limit.sum() %}{{ g.adaptive_over_limit.sum() }} adapted rows are still above {{ s.sws_limit_cm }} cm (up to
  {{ "%.2f" | format(g.adaptive_max_sws_cm.max()) }} cm: no candidate of the structure reaches the limit there){% else %}every adapted
  row is within {{ s.sws_limit_cm }} cm (at most {{ "%.2f" | format(g.adaptive_max_sws_cm.max()) }} cm){% endif %}.
  <i>Comfort.</i> The adaptive tuning minimises {{ "a<sub>w</sub>" if s.adapt_comfort == "aw" else "RCP" }}. Where the fixed design stays within the working space, adapting
  {% if s.hold_dtl %}with the DTL held buys on average {{ "%.1f" | format(g.aw_gain_pct_mean_within.min()) }}-{{ "%.1f" | format(g.aw_gain_pct_mean_within.max()) }} % a<sub>w</sub>
  ({% for _, r in g.sort_values("aw_gain_pct_mean_within", ascending=False).head(2).iterrows() %}{{ r.system }}: {{ "%.1f" | format(r.aw_gain_pct_mean_within) }} %, up to {{ "%.0f" | format(r.aw_gain_pct_max_within) }} %{{ "; " if not loop.last }}{% endfor %});
  among the candidates of the same structure few are more comfortable without a larger DTL, even with the working space a
  smoother road leaves free: there the comfort a softer tuning buys is paid in road holding. Without the DTL condition (comfort only) it buys {{ "%.0f" | format(g.other_rule_aw_gain_pct_mean_within.min()) }}-{{ "%.0f" | format(g.other_rule_aw_gain_pct_mean_within.max()) }} %
  a<sub>w</sub> on average (up to {{ "%.0f" | format(g.other_rule_aw_gain_pct_max_within.max()) }} %), part of it already at the design condition
  ({{ "%.0f" | format(g.other_rule_aw_design_gain_pct.max()) }} % at the thesis's road and 20 m/s).{% else %}buys on average
  {{ "%.0f" | format(g.aw_gain_pct_mean_within.min()) }}-{{ "%.0f" | format(g.aw_gain_pct_mean_within.max()) }} % a<sub>w</sub>.{% endif %}
  <i>The DTL cost of adapting</i>: the adapted DTL changes by {{ "%+.1f" | format(g.dtl_change_pct_mean_within.min()) }} to {{ "%+.1f" | format(g.dtl_change_pct_mean_within.max()) }} % on average where the
  fixed design is within the working space, and by {{ "%+.0f" | format(g.dtl_change_pct_mean_over.min()) }} to {{ "%+.0f" | format(g.dtl_change_pct_mean_over.max()) }} % where adapting brings it back
  towards the working space (largest rise {{ "%+.0f" | format(g.dtl_change_pct_max.max()) }} %).
  <i>Best where.</i> Least a<sub>w</sub> among the systems within the working space and in tyre contact, first among the cars of the same
  wheel mass (like with like):
  {% for mass, b in s.best.fixed.by_wheel_mass.items() %}{{ mass }} kg wheel, fixed: {% for name, n in b.counts.items() %}{{ name }} in {{ n }}{{ ", " if not loop.last }}{% endfor %}{% if not b.counts %}none{% endif %}
  ({{ b.conditions_without }} conditions without any); adaptive: {% for name, n in s.best.adaptive.by_wheel_mass[mass].counts.items() %}{{ name }} in {{ n }}{{ ", " if not loop.last }}{% endfor %}{{ "; " if not loop.last else "." }}
  {% endfor %}
  Across all systems (wheels of different mass together, so not like-for-like): fixed, {% for name, n in s.best.fixed.counts.items() %}{{ name }} in {{ n }}{{ ", " if not loop.last }}{% endfor %} of the conditions
  ({{ s.best.fixed.conditions_without }} conditions have no fixed system within the working space and in contact);
  adaptive, {% for name, n in s.best.adaptive.counts.items() %}{{ name }} in {{ n }}{{ ", " if not loop.last }}{% endfor %}.
  The contact check changes the winner in {{ s.best.fixed.changed_by_contact }} (fixed) and {{ s.best.adaptive.changed_by_contact }} (adaptive) conditions.</p>
  <p><b>The thesis's closing claim</b> ("fixed-parameter systems can be ideal for only one of the many different conditions";
  adjustable systems with a suitable strategy do well across them). For the working space it holds only where the tyre also
  leaves the road: the conditions in which a fixed design would run out of working space (the roughest classes, the faster
  speeds) are the ones where it loses tyre contact ({{ g.invalid_conditions.min() }}-{{ g.invalid_conditions.max() }} of
  {{ s.n_conditions }} conditions per system), so over the conditions where the models hold a fixed design runs out of it in
  {{ over.min() }}-{{ over.max() }} of them, and adapting brings p<sub>travel</sub> there from
  {{ "%.0f" | format(100 * g.fixed_p_travel_mean_over.min()) }}-{{ "%.0f" | format(100 * g.fixed_p_travel_mean_over.max()) }} % down to
  {{ "%.2f" | format(100 * g.adaptive_p_travel_mean_over.min()) }}-{{ "%.2f" | format(100 * g.adaptive_p_travel_mean_over.max()) }} %
  (0.27 % is the Gaussian 3-sigma level of the 2.5 cm design). For comfort it holds only if road holding may be spent: with the DTL held at the fixed design's, adapting the
  published passive, active and semi-active designs buys at most {{ "%.1f" | format(g.query("not system.str.contains('switched')", engine="python").aw_gain_pct_max_within.max()) }} %
  a<sub>w</sub> on the smoother roads, while the appendix's switched-stiffness strategy, which changes the structure's stiffness range, buys
  {{ "%.0f" | format(g[g.system.str.contains("switched")].aw_gain_pct_mean_within.max()) }} % on average.</p>
data:
  - name: summary
    file: tables/envelope_summary.json
tables:
  - name: "Road classes"
    file: tables/road_classes.csv
    caption: "ISO 8608 classes (geometric mean and bounds of Gd(n0), m^3, n0 = 0.1 cycles/m) and the thesis's road with its class"
    show: [road_class, gd_n0_m3, gd_lower_m3, gd_upper_m3, iso_class, waviness]
  - name: "Weighting check"
    file: tables/weighting_check.csv
    caption: "the Wk and Wb filters against the standards' tabulated factors (column 'thesis': the standard's value; tolerance 0.5 %)"
    key: [weighting, f_hz]
    show: [in_band]
    compare: {w: 0.005}
  - name: "Weightings"
    file: tables/weightings.csv
    caption: "the three weightings as amplitude factors on the analysis band (first lines; the whole band in the file)"
    show: [f_hz, w2, wk, wb]
    max_rows: 8
  - name: "Envelope systems"
    file: tables/envelope_systems.csv
    caption: "the systems of the envelope: what adapts, how many candidate tunings, the fixed setting"
    show: [system, kind, adapts, candidates, fixed_setting, static_load_n, wheel_mass_kg]
  - name: "Band convergence"
    file: tables/envelope_bands.csv
    caption: "each system's fixed design at the thesis's road and 20 m/s on the thesis's band against the envelope's (a_w, DTL, SWS and their change, %): what the thesis's 0.25-15 Hz leaves out"
    show: [system, thesis_band_hz, envelope_band_hz, aw_wk_ms2_thesis_band, aw_wk_ms2_envelope_band, aw_change_pct, dtl_n_thesis_band, dtl_n_envelope_band, dtl_change_pct, sws_cm_thesis_band, sws_cm_envelope_band, sws_change_pct]
  - name: "Adaptive gains"
    file: tables/envelope_gains.csv
    caption: "per system over the envelope's conditions that keep tyre contact (invalid_conditions: those that do not): conditions where the fixed design exceeds the working-space limit, travel probabilities, adapted rows still over it, a_w gain of adapting where the fixed design is within the limit (mean, max) and its DTL change, the other rule's a_w gain, the RCP gain, the a_w change where the fixed design is over the limit, the RCP gain at the design condition, and which branch of the rule decided"
    show: [system, invalid_conditions, fixed_over_limit, fixed_max_p_travel, fixed_p_travel_mean_over, adaptive_p_travel_mean_over, adaptive_over_limit, aw_gain_pct_mean_within, aw_gain_pct_max_within, dtl_change_pct_mean_within, dtl_change_pct_mean_over, other_rule_aw_gain_pct_mean_within, rcp_gain_pct_mean_within, aw_change_pct_mean_over, design_gain_pct, rule_both_limits, rule_sws_only, rule_least_sws]
  - name: "Envelope"
    file: tables/envelope.csv
    caption: "first rows of the envelope table (every system x road x speed x tuning in the file)"
    show: [system, road, speed_ms, tuning, rcp, aw_wk_ms2, comfort, dtl_n, dtl_ratio, sws_cm, p_travel, p_travel_ci, strikes_per_km, p_lift, p_lift_ci, contact_ok]
    max_rows: 12
figures:
  - {number: "env.1", file: figures/fig_env_1.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "ISO 8608 road classes A-H (bands of a factor 2 either side of each class's mean, w = 2) and the thesis's road (B1 = 3.14e-6, n1 = 2.5)."}
  - {number: "env.2", file: figures/fig_env_2.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "The thesis's W2 (as an amplitude factor), ISO 2631-1 Wk and BS 6841 Wb on the analysis band."}
  - {number: "env.3", file: figures/fig_env_3.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "ISO 2631-1 weighted r.m.s. body acceleration a_w of each fixed design over road and speed (hatched: the tyre leaves the road)."}
  - {number: "env.4", file: figures/fig_env_4.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "Probability that the working space of each fixed design exceeds the travel limit, over road and speed (hatched: the tyre leaves the road)."}
  - {number: "env.5", file: figures/fig_env_5.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "RCP gain of the adaptive system over the fixed 20 m/s design in each condition (negative where the fixed design exceeds the working space and the adaptive one is held to it)."}
