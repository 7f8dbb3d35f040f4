order: 30
title: "Chapter 3: Road surface input and system response"
method: |
  <p>The road is a single-slope displacement spectrum, eq 3.2, D(f) = B<sub>1</sub> U<sup>n<sub>1</sub>-1</sup> / f<sup>n<sub>1</sub></sup>
  (one-sided, m<sup>2</sup>/Hz). Profiles are sums of l sine waves (eq 3.3),
  Y(t) = &Sigma;<sub>j</sub> &radic;(2 D(f<sub>j</sub>) df) sin(2&pi; f<sub>j</sub> t + &psi;<sub>j</sub>), with the {{ run.lines }} lines
  {{ config.band.f_min | g }}, {{ (config.band.f_min + config.band.df) | g }}, &hellip;, {{ config.band.f_max | g }} Hz, {{ config.road_profiles.duration | g }} s at {{ config.road_profiles.sample_rate | g }} Hz ({{ run.samples }} samples) and {{ config.road_profiles.n_profiles | words }} sets of phases drawn by numpy's default generator from the
  configured seed (<code>qsusp.road.sine_sum_profiles</code>; the equivalent inverse-FFT synthesis of Cebon and Newland is
  <code>qsusp.road.inverse_fft_profiles</code>). The linear analysis evaluates the frequency response of the state space
  of each model on the same {{ run.lines }} lines, weights the body-acceleration PSD by W2 (Fig 3.2: f/8 below 4 Hz, 0.5 from 4 to 8 Hz,
  32/f<sup>2</sup> above) and integrates each PSD by the trapezoidal rule (eq 3.13).</p>
  <p>The profiles written to <code>road/profiles.csv</code> have r.m.s. values
  {% for c in tables["Road profiles"].columns if c != "t" %}{{ "%.2f" | format(1000 * (tables["Road profiles"][c] ** 2).mean() ** 0.5) }}{{ ", " if not loop.last }}{% endfor %} mm.</p>
tables:
  - name: "Road profiles"
    file: road/profiles.csv
    caption: "first rows of the five eq 3.3 profiles (m)"
    show: [t, profile_1, profile_2, profile_3, profile_4, profile_5]
    max_rows: 6
figures:
  - number: "3.1"
    file: figures/fig_3_1.png
    caption: "Time histories of road surface profiles using different sets of phase angles (first 4 s)."
    rule: road_figures
    script: workflow/scripts/road_figures.py
  - number: "3.2"
    file: figures/fig_3_2.png
    caption: "Weighting function for squared acceleration."
    rule: road_figures
    script: workflow/scripts/road_figures.py
