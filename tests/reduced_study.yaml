# The test suite's reduced whole study (tests/conftest.py, fixture `study`), merged over config.yaml:
#   snakemake --cores 2 --configfile tests/reduced_study.yaml my_outdir.yaml
# Another car, tyre and road speed, so that no result can be the thesis's by accident, and fewer grid points,
# candidates, starts and iterations and looser search tolerances (1e-4 of the targets), so that every chapter
# (best designs, the envelope and the studies beyond the thesis included) and the report run in a few minutes.
# Only counts and tolerances are reduced: every rule, table, figure and contract of the full study is produced.
# Keep the overrides few, so that config.yaml can change under them. Three road profiles instead of five (every
# semi-active simulation is a lane per profile; the report shows a column per configured profile).
vehicle: {body_mass: 300.0, wheel_mass: 40.0, tyre_stiffness: 150000.0}
road: {speed: 30.0}
road_profiles: {n_profiles: 3}
passive:
  map_fn_hz: {min: 0.3, max: 2.0, points: 8}
  absorber_ratios: [0.0, 0.2, 0.5, 1.0]
active:
  design_tolerance: 1.0e-4   # the weight searches stop at 0.01 % of the targets (the thesis's config: 1e-6)
  gtol: 1.0e-7
  sweep:
    q1: {min: 1.0e+8, max: 1.0e+11, points: 4}
    q2: {min: 1.0e+6, max: 3.0e+10, points: 5}
semiactive:
  lags_compared: [gate, none]
  convergence_substeps: [1, 2]
  sweep: {q2: {min: 1.0e+6, max: 3.0e+9, points: 4}}
  design: {starts: 1}
slowactive:
  bandwidth: {cutoffs_hz: [0.0, 2.0, 4.0, 8.0, 30.0]}
  sweep_log_q: {min: 12.0, max: 30.0, points: 4}
adjustable:
  identification: {candidate_bands: [[0.25, 15.0, 0.25], [0.25, 15.0, 0.025]]}
  map_ks: {min: 1000.0, max: 60000.0, points: 6}
  damping_range: {min: 100.0, max: 4000.0, points: 12}
best:
  starts: {spread: 0}
  linear: {population: 20, polish: 1, maxiter: 30}
  semiactive: {iterations: 2, samples: 15, polish_maxiter: 3}
envelope:
  classes: [B, E]
  speeds: [30.0, 40.0]   # the road's own speed among them (the band-convergence table)
  preview_distance_m: 3.0   # 0.1 s of preview at the road's 30 m/s (a designed preview: preview.best_previews_s)
  candidates:
    gamma: {min: 0.05, max: 2.0, points: 20}
    fn_hz: {min: 0.3, max: 3.0, points: 8}
inerter:
  starts: {fn_hz: [1.0], gamma: [0.4], b_kg: [50.0], k2: [1.0e+5]}   # one start per row and layout
  stiffness: {ks: [20000.0, 60000.0], gamma: [0.4]}
preview:
  previews_s: [0.0, 0.05, 0.1, 0.2, 0.3]   # steps of claim_step_s from 0 (the saturation claim) and one between
  best_previews_s: [0.1]                   # claim_preview_s
  kernel_points: 201
  search: {population: 6, maxiter: 30}
