$schema: "https://json-schema.org/draft/2020-12/schema"
description: qsusp workflow configuration
# Every object forbids unknown keys (additionalProperties: false), the root included: a new section or key
# is added under `properties` here. NaN and infinity are refused by qsusp.config before this schema is applied.
type: object
additionalProperties: false
definitions:
  positive: {type: number, exclusiveMinimum: 0}
  gain_bounds:
    type: object
    properties:
      displacement: {type: number, exclusiveMinimum: 0}
      velocity: {type: number, exclusiveMinimum: 0}
    required: [displacement, velocity]
    additionalProperties: false
  nonnegative: {type: number, minimum: 0}
  range:             # a parameter's bounds (qsusp.search.Bounds checks min < max)
    type: object
    properties:
      min: {type: number}
      max: {type: number}
    required: [min, max]
    additionalProperties: false
  count: {type: integer, minimum: 1}
  frequency: {type: number, exclusiveMinimum: 0, maximum: 10000}   # Hz
  band:
    type: object
    properties:
      f_min: {$ref: "#/definitions/frequency"}
      f_max: {$ref: "#/definitions/frequency"}
      df: {$ref: "#/definitions/frequency"}
    required: [f_min, f_max, df]
    additionalProperties: false
  log_range:
    type: object
    properties:
      min: {type: number, exclusiveMinimum: 0}
      max: {type: number, exclusiveMinimum: 0}
      points: {type: integer, minimum: 2}
    required: [min, max, points]
    additionalProperties: false
properties:
  outdir: {type: string, minLength: 1}
  limits:            # work-size guard (qsusp.config.work_size): refused above these, before any job
    type: object
    properties:
      max_lines: {$ref: "#/definitions/count"}
      max_profile_samples: {$ref: "#/definitions/count"}
      max_batch_elements: {$ref: "#/definitions/count"}
      max_memory_bytes: {$ref: "#/definitions/count"}   # optional: peak bytes a job may need (default: available)
    required: [max_lines, max_profile_samples, max_batch_elements]
    additionalProperties: false
  vehicle:           # a quarter car: physical ranges, generous
    type: object
    properties:
      body_mass: {type: number, minimum: 50, maximum: 2000}           # kg: a quarter of a small car to a van's
      wheel_mass: {type: number, minimum: 5, maximum: 500}            # kg
      tyre_stiffness: {type: number, minimum: 1.0e+4, maximum: 2.0e+6}  # N/m (the searches fail to converge beyond)
    required: [body_mass, wheel_mass, tyre_stiffness]
    additionalProperties: false
  road:
    type: object
    properties:
      roughness: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}   # B1 (the roughest ISO class, H, is ~1e-4)
      exponent: {type: number, minimum: 0.5, maximum: 5}                # n1 (measured roads: 1.5 to 3.5)
      speed: {type: number, exclusiveMinimum: 0, maximum: 150}          # m/s; qsusp.config.check_runnable refuses
                                                                         # a car, road and speed the passive searches
                                                                         # cannot bracket
    required: [roughness, exponent, speed]
    additionalProperties: false
  band: {$ref: "#/definitions/band"}
  road_profiles:
    type: object
    properties:
      n_profiles: {type: integer, minimum: 1, maximum: 1000}
      duration: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6}   # s
      sample_rate: {type: number, exclusiveMinimum: 0, maximum: 1000000}   # Hz
      seed: {type: integer, minimum: 0}
      plot_duration: {$ref: "#/definitions/positive"}
    required: [n_profiles, duration, sample_rate, seed]
    additionalProperties: false
  passive:
    type: object
    properties:
      mass_ratios: {type: array, items: {type: number, minimum: 0.05, maximum: 0.5}, minItems: 2}  # Tables 4.1, 4.2
      map_fn_hz:
        type: object
        properties:
          min: {type: number, minimum: 0.01, maximum: 100}   # Hz
          max: {type: number, minimum: 0.01, maximum: 100}
          points: {type: integer, minimum: 2}
        required: [min, max, points]
        additionalProperties: false
      map_gammas: {type: array, items: {type: number, minimum: 0.01, maximum: 10}, minItems: 1}   # damping ratios
      absorber_ratios: {type: array, items: {type: number, minimum: 0, maximum: 1}, minItems: 4}
      absorber_comparison:
        type: object
        properties:
          mass_ratio: {type: number, minimum: 0.05, maximum: 0.5}
          absorber_ratio: {type: number, minimum: 0.01, maximum: 1}
          sws_cm: {type: number, minimum: 0.5, maximum: 10}   # cm, within the SWS the tables search
        required: [mass_ratio, absorber_ratio, sws_cm]
        additionalProperties: false
      fn_bracket_hz: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2}
    required: [mass_ratios, map_fn_hz, map_gammas, absorber_ratios, absorber_comparison, fn_bracket_hz]
    additionalProperties: false
  active:
    type: object
    properties:
      example_weights: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2}
      example_road:
        type: object
        properties:
          roughness: {$ref: "#/definitions/positive"}
          speed: {$ref: "#/definitions/positive"}
        required: [roughness, speed]
        additionalProperties: false
      thesis_pi: {$ref: "#/definitions/positive"}
      alpha: {$ref: "#/definitions/positive"}
      limited_form: {enum: [separate, relative_displacement, relative]}
      stationarity_alphas: {type: array, items: {$ref: "#/definitions/positive"}}
      sweep:
        type: object
        properties:
          q1: {$ref: "#/definitions/log_range"}
          q2: {$ref: "#/definitions/log_range"}
        required: [q1, q2]
        additionalProperties: false
      design_tolerance: {$ref: "#/definitions/positive"}
      design_diff_step: {$ref: "#/definitions/positive"}
      gtol: {$ref: "#/definitions/positive"}
      noise_intensity: {$ref: "#/definitions/positive"}
      q_bounds: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2}
    required: [example_weights, example_road, thesis_pi, alpha, limited_form, sweep, design_tolerance,
               design_diff_step, q_bounds, gtol, noise_intensity]
    additionalProperties: false
  semiactive:
    type: object
    properties:
      lag: {enum: [gate, force, command, none]}
      lags_compared: {type: array, items: {enum: [gate, force, command, none]}, minItems: 1}
      time_constant: {$ref: "#/definitions/positive"}
      substeps: {type: integer, minimum: 1}
      convergence_substeps: {type: array, items: {type: integer, minimum: 1}, minItems: 2}
      transient: {$ref: "#/definitions/nonnegative"}
      histories:
        type: object
        additionalProperties:
          type: array
          prefixItems: [{enum: [table_6_1, table_6_2, table_6_3]}, {enum: [a, b, c]}, {type: integer, minimum: 1}]
          minItems: 3
          maxItems: 3
      history_profile: {type: integer, minimum: 1}
      history_window: {type: array, items: {$ref: "#/definitions/nonnegative"}, minItems: 2, maxItems: 2}
      sweep:
        type: object
        properties:
          q1: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
          q2:
            type: object
            properties:
              min: {$ref: "#/definitions/positive"}
              max: {$ref: "#/definitions/positive"}
              points: {type: integer, minimum: 2}
            required: [min, max, points]
            additionalProperties: false
          limited_form: {enum: [separate, relative_displacement, relative]}
        required: [q1, q2, limited_form]
        additionalProperties: false
      design:
        type: object
        properties:
          rtol: {$ref: "#/definitions/positive"}
          diff_step: {$ref: "#/definitions/positive"}
          starts: {type: integer, minimum: 1}
          parent_gtol: {$ref: "#/definitions/positive"}
        required: [rtol, diff_step, starts, parent_gtol]
        additionalProperties: false
    required: [lag, lags_compared, time_constant, substeps, convergence_substeps, transient, histories,
               history_profile, history_window, sweep, design]
    additionalProperties: false
  slowactive:
    type: object
    properties:
      design_cutoff_hz: {$ref: "#/definitions/positive"}
      filter_damping: {$ref: "#/definitions/positive"}
      road_alpha: {$ref: "#/definitions/positive"}
      control_weight: {$ref: "#/definitions/nonnegative"}
      body_force_weight: {$ref: "#/definitions/positive"}
      law_form: {enum: [equal_displacement, free]}
      gtol: {$ref: "#/definitions/positive"}
      gain_scale: {$ref: "#/definitions/positive"}
      log_q1_lines: {type: array, items: {type: number}, minItems: 2}
      log_q2_scan: {type: array, items: {type: number}, minItems: 1}
      design_rtol: {$ref: "#/definitions/positive"}
      design_diff_step: {$ref: "#/definitions/positive"}
      filter_cutoffs_hz: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
      bandwidth:
        type: object
        properties:
          stiffnesses: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
          gammas: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
          cutoffs_hz: {type: array, items: {$ref: "#/definitions/nonnegative"}, minItems: 2}
        required: [stiffnesses, gammas, cutoffs_hz]
        additionalProperties: false
      comparison:
        type: object
        properties:
          ks: {$ref: "#/definitions/positive"}
          gamma: {$ref: "#/definitions/positive"}
        required: [ks, gamma]
        additionalProperties: false
      sweep_log_q:
        type: object
        properties:
          min: {type: number}
          max: {type: number}
          points: {type: integer, minimum: 2}
        required: [min, max, points]
        additionalProperties: false
    required: [design_cutoff_hz, filter_damping, road_alpha, control_weight, body_force_weight, law_form, gtol, gain_scale,
               log_q1_lines, log_q2_scan, design_rtol, design_diff_step, filter_cutoffs_hz, bandwidth, comparison,
               sweep_log_q]
    additionalProperties: false
  adjustable:
    type: object
    properties:
      vehicle:
        type: object
        properties:
          body_mass: {$ref: "#/definitions/positive"}
          wheel_mass: {$ref: "#/definitions/positive"}
          tyre_stiffness: {$ref: "#/definitions/positive"}
          tyre_damping: {$ref: "#/definitions/nonnegative"}
        required: [body_mass, wheel_mass, tyre_stiffness, tyre_damping]
        additionalProperties: false
      band: {$ref: "#/definitions/band"}
      linear_points: {type: integer, minimum: 10}
      exponent: {type: number, exclusiveMinimum: 0}
      conditions:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          properties:
            roughness: {$ref: "#/definitions/positive"}
            speed: {$ref: "#/definitions/positive"}
          required: [roughness, speed]
          additionalProperties: false
      sws_limit_cm: {$ref: "#/definitions/positive"}
      cs_bracket: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2}
      damping_interval: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2}
      identification:
        type: object
        properties:
          start: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 4, maxItems: 4}
          lower: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 4, maxItems: 4}
          upper: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 4, maxItems: 4}
          model_floor: {$ref: "#/definitions/nonnegative"}
          candidate_bands:
            type: array
            minItems: 1
            items: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 3, maxItems: 3}
          hints:
            type: array
            items:
              type: object
              properties:
                ks: {$ref: "#/definitions/positive"}
                cs: {$ref: "#/definitions/positive"}
                fn_hz: {$ref: "#/definitions/positive"}
                gamma: {$ref: "#/definitions/positive"}
                fn_tol: {$ref: "#/definitions/positive"}
                gamma_tol: {$ref: "#/definitions/positive"}
              required: [ks, cs, fn_hz, gamma, fn_tol, gamma_tol]
              additionalProperties: false
        required: [start, lower, upper, model_floor, candidate_bands, hints]
        additionalProperties: false
      standard:
        type: object
        properties:
          ks: {$ref: "#/definitions/positive"}
          condition: {type: string}
          cs_start: {$ref: "#/definitions/positive"}
          fit_floor: {$ref: "#/definitions/nonnegative"}
        required: [ks, condition, cs_start, fit_floor]
        additionalProperties: false
      systems:
        type: object
        additionalProperties:
          type: array
          prefixItems: [{type: string}, {type: integer, minimum: 1}]
          minItems: 2
          maxItems: 2
      switch_stiffnesses: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
      wide_stiffnesses: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
      damping_range:
        type: object
        properties:
          min: {$ref: "#/definitions/positive"}
          max: {$ref: "#/definitions/positive"}
          points: {type: integer, minimum: 2}
        required: [min, max, points]
        additionalProperties: false
      map_ks:
        type: object
        properties:
          min: {$ref: "#/definitions/positive"}
          max: {$ref: "#/definitions/positive"}
          points: {type: integer, minimum: 2}
        required: [min, max, points]
        additionalProperties: false
      map_gammas: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
    required: [vehicle, band, exponent, conditions, sws_limit_cm, cs_bracket, damping_interval, identification, standard,
               systems,
               switch_stiffnesses, wide_stiffnesses, damping_range, map_ks, map_gammas]
    additionalProperties: false
  best:
    type: object
    properties:
      sws_rtol: {$ref: "#/definitions/positive"}
      dtl_rtol: {$ref: "#/definitions/positive"}
      dominance_rtol: {type: number, minimum: 0}
      corrected_targets:
        type: array
        items:
          type: object
          properties:
            table: {enum: [table_5_1, table_5_2, table_6_1, table_6_2, table_6_3, table_7_1]}
            row: {type: string, pattern: "^[abc][1-9]$"}
            sws_cm: {$ref: "#/definitions/positive"}
            dtl_n: {$ref: "#/definitions/positive"}
          required: [table, row]
          minProperties: 3
          additionalProperties: false
      bounds:
        type: object
        properties:
          active: {$ref: "#/definitions/gain_bounds"}
          slowactive: {$ref: "#/definitions/gain_bounds"}
        required: [active, slowactive]
        additionalProperties: false
      starts:
        type: object
        properties:
          spread: {type: integer, minimum: 0}
          sigma: {$ref: "#/definitions/positive"}
          seed: {type: integer, minimum: 0}
        required: [spread, sigma, seed]
        additionalProperties: false
      linear:
        type: object
        properties:
          method: {const: slsqp}
          population: {type: integer, minimum: 0}
          spread: {$ref: "#/definitions/positive"}
          polish: {type: integer, minimum: 1}
          fd_step: {$ref: "#/definitions/positive"}
          maxiter: {type: integer, minimum: 1}
          ftol: {$ref: "#/definitions/positive"}
          seed: {type: integer, minimum: 0}
          select_tol: {$ref: "#/definitions/positive"}
          bound_rtol: {$ref: "#/definitions/positive"}
        required: [method, population, spread, polish, fd_step, maxiter, ftol, seed, select_tol, bound_rtol]
        additionalProperties: false
      semiactive:
        type: object
        properties:
          method: {const: surrogate}
          iterations: {type: integer, minimum: 1}
          samples: {type: integer, minimum: 15}
          radius: {$ref: "#/definitions/positive"}
          penalty: {$ref: "#/definitions/positive"}
          seed: {type: integer, minimum: 0}
          select_tol: {$ref: "#/definitions/positive"}
          bound_rtol: {$ref: "#/definitions/positive"}
          polish_maxiter: {type: integer, minimum: 0}
          polish_fd_step: {type: number, exclusiveMinimum: 0, maximum: 0.1}
          polish_ftol: {$ref: "#/definitions/positive"}
        required: [method, iterations, samples, radius, penalty, seed, select_tol, bound_rtol, polish_maxiter,
                   polish_fd_step, polish_ftol]
        additionalProperties: false
      confidence: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
    required: [sws_rtol, dtl_rtol, dominance_rtol, corrected_targets, bounds, starts, linear, semiactive, confidence]
    additionalProperties: false
  compare:
    type: object
    properties:
      scaling_factor: {$ref: "#/definitions/positive"}
      claims:
        type: object
        properties:
          nearly: {$ref: "#/definitions/positive"}
          rarely: {$ref: "#/definitions/positive"}
          small: {$ref: "#/definitions/positive"}
          ratio_tol: {$ref: "#/definitions/positive"}
          about: {$ref: "#/definitions/positive"}
          bandwidth_hz: {$ref: "#/definitions/positive"}
          nearly_all: {type: number, exclusiveMinimum: 0, maximum: 1}
          stiffer: {$ref: "#/definitions/positive"}
          sws_tol: {$ref: "#/definitions/positive"}
          scaling_tol: {$ref: "#/definitions/positive"}
          majority: {type: number, minimum: 0, exclusiveMaximum: 1}
          damping_low: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2}
          damping_high: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 2, maxItems: 2}
          switched_points: {$ref: "#/definitions/positive"}
        required: [nearly, rarely, small, ratio_tol, about, bandwidth_hz, nearly_all, stiffer, sws_tol, scaling_tol,
                   majority, damping_low, damping_high, switched_points]
        additionalProperties: false
    required: [scaling_factor, claims]
    additionalProperties: false
  envelope:
    type: object
    properties:
      classes:
        type: array
        items: {enum: [A, B, C, D, E, F, G, H]}
        minItems: 1
        uniqueItems: true
      speeds: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1, uniqueItems: true}
      waviness: {$ref: "#/definitions/positive"}
      thesis_road: {type: boolean}
      sws_limit_cm: {$ref: "#/definitions/positive"}
      travel_limit_cm: {$ref: "#/definitions/positive"}
      hold_dtl: {type: boolean}
      best_designs: {type: boolean}
      registry_designs: {type: boolean}
      registry_row:
        type: array
        prefixItems: [{enum: [a, b, c]}, {type: integer, minimum: 0}]
        minItems: 2
        maxItems: 2
      preview_distance_m: {type: number, exclusiveMinimum: 0, maximum: 100}
      contact_max_p_lift: {type: number, exclusiveMinimum: 0, maximum: 1}
      adapt_comfort: {enum: [aw, rcp]}
      band: {$ref: "#/definitions/band"}
      linear_points: {type: integer, minimum: 10}
      statistics:
        type: object
        properties:
          n_profiles: {type: integer, minimum: 2}
          duration: {$ref: "#/definitions/positive"}
          seed: {type: integer, minimum: 0}
        required: [n_profiles, duration, seed]
        additionalProperties: false
      candidates:
        type: object
        properties:
          gamma: {$ref: "#/definitions/log_range"}
          fn_hz: {$ref: "#/definitions/log_range"}
          static_deflection_max_m: {$ref: "#/definitions/positive"}
        required: [gamma, fn_hz, static_deflection_max_m]
        additionalProperties: false
      systems:
        type: array
        minItems: 1
        items:
          type: object
          properties:
            name: {type: string, minLength: 1}
            type: {enum: [passive, absorber, active_full, active_limited, semiactive, slowactive, standard, switched]}
            table: {enum: [table_4_1, table_4_2, table_5_1, table_5_2, table_6_1, table_6_2, table_6_3, table_7_1]}
            row:
              type: array
              prefixItems: [{enum: [a, b, c]}, {type: integer, minimum: 1}]
              minItems: 2
              maxItems: 2
            mass_ratio: {$ref: "#/definitions/positive"}
            adapt: {enum: [damping, spring_damping]}
          required: [name, type]
          additionalProperties: false
    required: [classes, speeds, waviness, thesis_road, sws_limit_cm, travel_limit_cm, hold_dtl, best_designs, candidates,
               registry_designs, registry_row, preview_distance_m,
               systems, contact_max_p_lift, statistics, adapt_comfort, band, linear_points]
    additionalProperties: false
  # -- after the thesis (chapter `after`): inerter struts and road-preview control --------------------------------
  inerter:
    type: object
    properties:
      layouts:
        type: array
        items: {enum: [conventional, parallel, series, damper_series_k2b, spring_series_cb]}
        minItems: 1
        uniqueItems: true
      bounds:
        type: object
        properties:
          ks: {$ref: "#/definitions/range"}
          cs: {$ref: "#/definitions/range"}
          b_kg: {$ref: "#/definitions/range"}
          k2: {$ref: "#/definitions/range"}
        required: [ks, cs, b_kg, k2]
        additionalProperties: false
      starts:
        type: object
        properties:
          fn_hz: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
          gamma: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
          b_kg: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
          k2: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
        required: [fn_hz, gamma, b_kg, k2]
        additionalProperties: false
      unconstrained_dtl_n: {$ref: "#/definitions/positive"}
      stiffness:
        type: object
        properties:
          ks: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
          gamma: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1}
        required: [ks, gamma]
        additionalProperties: false
    required: [layouts, bounds, starts, unconstrained_dtl_n, stiffness]
    additionalProperties: false
  preview:
    type: object
    properties:
      previews_s: {type: array, items: {$ref: "#/definitions/nonnegative"}, minItems: 1, uniqueItems: true}
      best_previews_s: {type: array, items: {$ref: "#/definitions/positive"}, minItems: 1, uniqueItems: true}
      kernel_points: {type: integer, minimum: 3}
      log_weight_bounds:
        type: object
        properties:
          q1: {$ref: "#/definitions/range"}
          q2: {$ref: "#/definitions/range"}
        required: [q1, q2]
        additionalProperties: false
      search:
        type: object
        properties:
          method: {enum: [slsqp]}
          population: {$ref: "#/definitions/count"}
          spread: {$ref: "#/definitions/positive"}
          polish: {$ref: "#/definitions/count"}
          fd_step: {$ref: "#/definitions/positive"}
          maxiter: {$ref: "#/definitions/count"}
          ftol: {$ref: "#/definitions/positive"}
          seed: {type: integer, minimum: 0}
          select_tol: {$ref: "#/definitions/positive"}
          bound_rtol: {$ref: "#/definitions/positive"}
        required: [method, population, spread, polish, fd_step, maxiter, ftol, seed, select_tol, bound_rtol]
        additionalProperties: false
      claim_preview_s: {$ref: "#/definitions/positive"}
      claim_step_s: {$ref: "#/definitions/positive"}
      claim_gain_pct: {$ref: "#/definitions/positive"}
    required: [previews_s, best_previews_s, kernel_points, log_weight_bounds, search, claim_preview_s, claim_step_s,
               claim_gain_pct]
    additionalProperties: false
required: [outdir, limits, vehicle, road, band, road_profiles, passive]
