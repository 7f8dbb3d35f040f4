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
  on the analysis band ({{ tables["Weightings"].f_hz.min() }}-{{ tables["Weightings"].f_hz.max() }} Hz) like every other r.m.s. value.
  Against the standard's tabulated W<sub>k</sub> at its {{ wc[wc.weighting == "wk"] | length }} one-third-octave frequencies the filter
  deviates by at most {{ "%.2f" | format(100 * ((wc[wc.weighting == "wk"].w / wc[wc.weighting == "wk"].w_thesis - 1) | abs).max()) }} %
  ({% set wb_ = wc.query("weighting == 'wk' and in_band") %}{{ "%.2f" | format(100 * ((wb_.w / wb_.w_thesis - 1) | abs).max()) }} %
  in the band); W<sub>b</sub> gives {{ "%.4f" | format(wc[wc.weighting == "wb"].w.iloc[0]) }} at the ISO 8041 reference frequency
  (tabulated {{ wc[wc.weighting == "wb"].w_thesis.iloc[0] }}); no public W<sub>b</sub> table over frequency was available to check
  more points. The comfort words are ISO 2631-1 Annex C's, whose ranges overlap; each reaction is taken from the lower end of its
  range to the start of the next (below 0.315 m/s<sup>2</sup> not uncomfortable, 0.315 a little, 0.5 fairly, 0.8 uncomfortable,
  1.25 very, above 2 extremely uncomfortable).</p>
  <p><b>Systems and conditions.</b> {{ tables["Envelope systems"] | length }} systems (table below), each as published at 2.5 cm
  (the passive rows from their printed f<sub>n</sub> and &gamma;, the laws from their printed gains, the absorber from the
  passive chapter's least-DTL design at 2.5 cm, the appendix's standard car with its fitted damping, on the appendix's
  vehicle), over roads {{ e.road.unique().tolist() | join(", ") }} at {{ e.speed_ms.unique().tolist() | map("int") | join(", ") }} m/s on the configured
  band: {{ s.n_conditions }} conditions. Where the best-designs tables exist their (c)2 rows with targets met join as
  "best &hellip;" systems. The {{ s.n_linear }} linear fixed designs (passive two- and three-mass, active, slow-active: state spaces of
  different sizes padded with decoupled stable states, <code>qsusp.linear.stack_models</code>) over all roads and speeds are
  <b>one call</b> of <code>qsusp.linear.evaluate</code> (the road batch broadcast against the design batch):
  {{ "%.1f" | format(1000 * s.linear_fixed_seconds) }} ms on this machine. The semi-active ones are one
  <code>qsusp.semiactive.simulate</code> batch per road (every law, fixed and candidate, of both systems over the seeded profiles
  of every speed; {{ "%.0f" | format(s.semiactive_seconds) }} s in all). p<sub>travel</sub>, the probability that |x<sub>1</sub> - x<sub>2</sub>|
  exceeds the travel limit of {{ s.travel_limit_cm }} cm, is Gaussian (erfc) for the linear systems and counted over the analysed samples of
  every profile for the semi-active ones. The DTL ratio divides the r.m.s. tyre load by the static wheel load (all masses times g).</p>
  <p><b>Scaling.</b> With Gd(n<sub>0</sub>) &times; 4 every linear r.m.s. value (RCP, a<sub>w</sub>, DTL, SWS, every system and
  condition) is multiplied by a factor between {{ "%.12f" | format(s.linear_scaling_min) }} and {{ "%.12f" | format(s.linear_scaling_max) }}.
  {% if s.semiactive_scaling_min is not none %}The semi-active simulations on the same seeded profiles times 2 give factors between
  {{ "%.9f" | format(s.semiactive_scaling_min) }} and {{ "%.9f" | format(s.semiactive_scaling_max) }}: they scale as well. The
  issue's expectation that they would not does not hold for the thesis's damper model: its switching condition
  (x&#775;<sub>1</sub> - x&#775;<sub>2</sub>) S.A.F. &gt; 0 and its lag do not change when every state is multiplied by the same
  factor, so the model is positively homogeneous and, like the linear ones, blind to roughness at a given spectrum shape (it
  would not be with a force limit or a damping range). Only the ensemble (the phases) differs between roads.{% endif %}
  For the same reason every ISO condition (w = 2) is a scaled copy of every other, by &radic;(Gd(n<sub>0</sub>) U); the thesis's
  road (w = 2.5) is a different shape.</p>
  <p><b>Fixed against adaptive.</b> Fixed: the published 20 m/s design everywhere. Adaptive: in each condition, the same structure
  re-tuned from a batch of candidates evaluated in one call (linear) or one simulation batch (semi-active), the fixed design
  always among them: passive, the damping ratio on a {{ s.candidates.gamma.points }}-point log grid
  {{ s.candidates.gamma.min }}-{{ s.candidates.gamma.max }} with the spring fixed, or also the body frequency
  ({{ s.candidates.fn_hz.points }} points, {{ s.candidates.fn_hz.min }}-{{ s.candidates.fn_hz.max }} Hz; the
  "spring adapts" systems); absorber, the suspension damping; active, every law of the chapter-5 weight sweeps of its family;
  slow-active, the laws of the chapter-7 sweep at its (K<sub>s</sub>, C<sub>s</sub>); semi-active, every law of the chapter-6 sweep
  (<code>semiactive/sweep.csv</code>) of its parent family; the standard car, its damping; the switched-stiffness car, each of its
  switchable springs ({{ s.switch_stiffnesses | join(", ") }} N/m) with any damping, the appendix's strategy.
  <b>The rule</b> (<code>qsusp.envelope.choose_adaptive</code>): the candidate of least RCP among those whose r.m.s. working space is
  within {{ s.sws_limit_cm }} cm {% if s.hold_dtl %}and whose DTL is no larger than the fixed design's in the same condition (comfort may not be
  bought with road holding){% endif %}; failing that, least RCP within the working space alone; failing that, the least working space.
  {% if s.hold_dtl %}The other rule (comfort only, as the appendix's strategies) is reported beside it.{% endif %}</p>
  {% set over = g.fixed_over_limit %}
  <p><b>Results.</b> <i>Working space.</i> The fixed designs exceed {{ s.sws_limit_cm }} cm r.m.s. in between {{ over.min() }} and
  {{ over.max() }} of the {{ s.n_conditions }} conditions (table: fixed_over_limit; Fig env.4: the roughest class and the faster
  speeds on the next ones); there p<sub>travel</sub> averages {{ "%.0f" | format(100 * g.fixed_p_travel_mean_over.min()) }}-{{ "%.0f" | format(100 * g.fixed_p_travel_mean_over.max()) }} %
  (up to {{ "%.0f" | format(100 * g.fixed_max_p_travel.max()) }} %) against
  {{ "%.2f" | format(100 * g.adaptive_p_travel_mean_over.min()) }}-{{ "%.2f" | format(100 * g.adaptive_p_travel_mean_over.max()) }} % adapted,
  at an RCP cost of {{ "%.0f" | format(-g.rcp_change_pct_mean_over.max()) }}-{{ "%.0f" | format(-g.rcp_change_pct_mean_over.min()) }} %.
  <i>Comfort.</i> Where the fixed design stays within the working space, adapting
  {% if s.hold_dtl %}with the DTL held buys on average {{ "%.1f" | format(g.rcp_gain_pct_mean_within.min()) }}-{{ "%.1f" | format(g.rcp_gain_pct_mean_within.max()) }} % RCP
  ({% for _, r in g.sort_values("rcp_gain_pct_mean_within", ascending=False).head(2).iterrows() %}{{ r.system }}: {{ "%.1f" | format(r.rcp_gain_pct_mean_within) }} %, up to {{ "%.0f" | format(r.rcp_gain_pct_max_within) }} %{{ "; " if not loop.last }}{% endfor %});
  among the candidates of the same structure hardly any has a lower RCP without a larger DTL, even with the working space a
  smoother road leaves free: there the comfort a softer tuning buys is paid in road holding. Without the DTL condition (comfort only) it buys {{ "%.0f" | format(g.other_rule_rcp_gain_pct_mean_within.min()) }}-{{ "%.0f" | format(g.other_rule_rcp_gain_pct_mean_within.max()) }} %
  on average (up to {{ "%.0f" | format(g.other_rule_rcp_gain_pct_max_within.max()) }} %), part of it already at the design condition
  (the published active and semi-active laws trade comfort for tyre load: {{ "%.0f" | format(g.other_rule_design_gain_pct.max()) }} % at the thesis's road and 20 m/s).{% else %}buys on average
  {{ "%.0f" | format(g.rcp_gain_pct_mean_within.min()) }}-{{ "%.0f" | format(g.rcp_gain_pct_mean_within.max()) }} % RCP.{% endif %}
  <i>Best where.</i> Least a<sub>w</sub> among the systems within the working space:
  fixed, {% for name, n in s.best.fixed.counts.items() %}{{ name }} in {{ n }}{{ ", " if not loop.last }}{% endfor %} of the conditions
  ({{ s.best.fixed.conditions_without }} conditions have no fixed system within the working space);
  adaptive, {% for name, n in s.best.adaptive.counts.items() %}{{ name }} in {{ n }}{{ ", " if not loop.last }}{% endfor %}
  (the appendix cars are a heavier vehicle, {{ "%.0f" | format(tables["Envelope systems"].query("system.str.contains('appendix')", engine="python").static_load_n.max()) }} N
  static wheel load, so their a<sub>w</sub> is not a like-for-like comparison with the chapter 4-7 car).</p>
  <p><b>The thesis's closing claim</b> ("fixed-parameter systems can be ideal for only one of the many different conditions";
  adjustable systems with a suitable strategy do well across them). <i>Confirmed</i> for the working space: every fixed design runs
  out of it in {{ over.min() }}-{{ over.max() }} of {{ s.n_conditions }} conditions, and adapting brings p<sub>travel</sub> there from
  {{ "%.0f" | format(100 * g.fixed_p_travel_mean_over.min()) }}-{{ "%.0f" | format(100 * g.fixed_p_travel_mean_over.max()) }} % down to
  {{ "%.2f" | format(100 * g.adaptive_p_travel_mean_over.min()) }}-{{ "%.2f" | format(100 * g.adaptive_p_travel_mean_over.max()) }} %
  (0.27 % is the Gaussian 3-sigma level of the 2.5 cm design). For comfort it holds only if road holding may be spent: with the DTL held at the fixed design's, adapting the
  published passive, active and semi-active designs buys at most {{ "%.1f" | format(g.query("not system.str.contains('switched')", engine="python").rcp_gain_pct_max_within.max()) }} %
  RCP on the smoother roads, while the appendix's switched-stiffness strategy, which changes the structure's stiffness range, buys
  {{ "%.0f" | format(g[g.system.str.contains("switched")].rcp_gain_pct_mean_within.max()) }} % on average.</p>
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
    show: [system, kind, adapts, candidates, fixed_setting, static_load_n]
  - name: "Adaptive gains"
    file: tables/envelope_gains.csv
    caption: "per system over the envelope: conditions where the fixed design exceeds the working-space limit, travel probabilities, RCP gain of adapting where the fixed design is within the limit (mean, max; with the rule in force and with the other rule), RCP change where it is not, gain at the design condition, and which branch of the rule decided"
    show: [system, fixed_over_limit, fixed_max_p_travel, fixed_p_travel_mean_over, adaptive_p_travel_mean_over, rcp_gain_pct_mean_within, rcp_gain_pct_max_within, other_rule_rcp_gain_pct_mean_within, other_rule_rcp_gain_pct_max_within, rcp_change_pct_mean_over, design_gain_pct, rule_both_limits, rule_sws_only, rule_least_sws]
  - name: "Envelope"
    file: tables/envelope.csv
    caption: "first rows of the envelope table (every system x road x speed x tuning in the file)"
    show: [system, road, speed_ms, tuning, rcp, aw_wk_ms2, comfort, dtl_n, dtl_ratio, sws_cm, p_travel]
    max_rows: 12
figures:
  - {number: "env.1", file: figures/fig_env_1.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "ISO 8608 road classes A-H (bands of a factor 2 either side of each class's mean, w = 2) and the thesis's road (B1 = 3.14e-6, n1 = 2.5)."}
  - {number: "env.2", file: figures/fig_env_2.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "The thesis's W2 (as an amplitude factor), ISO 2631-1 Wk and BS 6841 Wb on the analysis band."}
  - {number: "env.3", file: figures/fig_env_3.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "ISO 2631-1 weighted r.m.s. body acceleration a_w of each fixed design over road and speed."}
  - {number: "env.4", file: figures/fig_env_4.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "Probability that the working space of each fixed design exceeds the travel limit, over road and speed."}
  - {number: "env.5", file: figures/fig_env_5.png, rule: envelope_figures, script: workflow/scripts/envelope_figures.py,
     caption: "RCP gain of the adaptive system over the fixed 20 m/s design in each condition (negative where the fixed design exceeds the working space and the adaptive one is held to it)."}
