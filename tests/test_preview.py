"""Road-preview control (qsusp.preview): closed forms, tau = 0 against Table 5.1's laws, monotone RCP."""

import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road, evaluate, two_mass
from qsusp.optimal import quarter_car_full_state
from qsusp.preview import (feedforward_transfer, kernel, optimal_preview, preview_law, preview_model,
                           preview_sweep, sampled_transfer)

CAR = QuarterCar(250.0, 50.0, 120000.0, name="thesis car")
ROAD = Road(roughness=3.14e-6, exponent=2.5, speed=20.0)
BAND = Band(0.25, 15.0, 0.25)
WEIGHTS = (4.05e9, 3.35e8)  # the worked example of section 2.4.1


def test_one_state_kernel_against_its_analytic_solution():
    # x' = a x + b u + g w, J = E[q x^2 + r u^2]: P = r (a + sqrt(a^2 + b^2 q / r)) / b^2,
    # A_c = -sqrt(a^2 + b^2 q / r), k(sigma) = -(b / r) P g exp(A_c sigma).
    a, b, g, q, r, tau = 0.7, 2.0, -1.5, 3.0, 0.5, 0.8
    P = r * (a + np.sqrt(a * a + b * b * q / r)) / b ** 2
    ac = -np.sqrt(a * a + b * b * q / r)
    law = optimal_preview([[a]], [[b]], [[g]], [[q]], r, tau)
    assert law.P[0, 0] == pytest.approx(P, rel=1e-12) and law.A_c[0, 0] == pytest.approx(ac, rel=1e-12)
    sigma = np.linspace(0.0, tau, 9)
    assert kernel(law, sigma) == pytest.approx(-(b / r) * P * g * np.exp(ac * sigma), rel=1e-12)
    # T(jw) = jw int_0^tau k e^{jw sigma} = -jw (b/r) P g (e^{(ac + jw) tau} - 1) / (ac + jw)
    f = np.array([0.1, 1.0, 7.0])
    jw = 2j * np.pi * f
    expected = -jw * (b / r) * P * g * (np.exp((ac + jw) * tau) - 1.0) / (ac + jw)
    assert feedforward_transfer(law, f) == pytest.approx(expected, rel=1e-12)


def test_zero_preview_is_the_full_state_law_of_table_5_1():
    law = preview_law(CAR, *WEIGHTS, 0.0)
    assert law.gains == pytest.approx(quarter_car_full_state(CAR, *WEIGHTS, noise_intensity=1.0).gains, rel=1e-9, abs=1e-9)
    m = evaluate(preview_model(CAR, [law]), ROAD, BAND)
    m0 = evaluate(two_mass(CAR, gains=law.gains, road_relative=True), ROAD, BAND)
    assert (m.rcp[0], m.dtl[0], m.sws[0]) == pytest.approx((m0.rcp, m0.dtl, m0.sws), rel=1e-9)


def test_preview_never_rcp_worse_than_none_and_the_index_falls_monotonically():
    # The law minimises J (eq 2.8), not the RCP: J falls strictly with tau (next test, in closed form); the RCP,
    # W2-weighted on the thesis's n = 2.5 spectrum, is never above the law without preview on the sweep's grid but
    # may rise between two short previews (it does, by 0.6 %, from 0.02 to 0.05 s for these weights).
    import pandas as pd

    designs = pd.DataFrame([{"group": "b", "no": 1, "q1": WEIGHTS[0], "q2": WEIGHTS[1]},
                            {"group": "c", "no": 2, "q1": 1.0e9, "q2": 2.0e7}])
    taus = [0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8]
    rows = pd.DataFrame(preview_sweep(CAR, ROAD, BAND, designs, taus))
    for _, part in rows.groupby("no"):
        assert np.all(part["rcp_gain_pct"].to_numpy() >= -1e-9)
        assert part["rcp_gain_pct"].iloc[0] == pytest.approx(0.0, abs=1e-9)
        assert np.all(np.diff(part["rcp"].to_numpy()[3:]) <= 0.0)  # from 0.1 s on, monotone
        assert part["preview_m"].to_numpy() == pytest.approx(20.0 * np.array(taus))


def test_sampled_kernel_reproduces_the_closed_form():
    law = preview_law(CAR, *WEIGHTS, 0.2)
    sigma = np.linspace(0.0, 0.2, 801)
    f = BAND.frequencies
    assert sampled_transfer(sigma, kernel(law, sigma), f) == pytest.approx(feedforward_transfer(law, f), rel=1e-4)


def test_index_falls_by_the_kernel_energy():
    # J(tau) = J(0) - R int_0^tau k(sigma)^2 d sigma per unit road-velocity intensity (the preview's value),
    # J from the evaluator's frequency response: 2 int_0^inf (q1 |x1 - x0|^2 + q2 |x2 - x1|^2 + |u|^2) / w^2 df
    # per unit road displacement, u = mb x2'' (the active car's body carries only the actuator).
    from qsusp.linear import frequency_response

    # log-spaced, as the integrand varies on a log scale: 20,001 lines give the 300,001 linear ones' J to 1e-7
    f = np.geomspace(1e-4, 2000.0, 20001)
    q1, q2 = WEIGHTS
    previous = np.inf
    for tau in (0.0, 0.05, 0.1, 0.2):
        law = preview_law(CAR, q1, q2, tau)
        h = frequency_response(preview_model(CAR, [law]), f)[0]
        integrand = (q1 * np.abs(h[:, 1] / CAR.tyre_stiffness) ** 2 + q2 * np.abs(h[:, 2]) ** 2
                     + np.abs(CAR.body_mass * h[:, 0]) ** 2) / (2 * np.pi * f) ** 2
        J = 2.0 * np.trapezoid(integrand, f)
        sigma = np.linspace(0.0, tau, 4001)
        expected = law.J_feedback - (np.trapezoid(kernel(law, sigma) ** 2, sigma) if tau else 0.0)
        assert J == pytest.approx(expected, rel=2e-3)  # the band's truncation at 2 kHz
        assert J < previous
        previous = J


def test_saturation_and_claim_read_the_tables():
    import pandas as pd

    from qsusp.preview import preview_claim, preview_saturation

    taus = np.array([0.0, 0.1, 0.2, 0.3, 0.4])
    rcp = np.array([1.0, 0.8, 0.75, 0.745, 0.744])  # further 0.1 s: 20, 6.25, 0.67, 0.13 %
    sweep = pd.DataFrame({"preview_s": taus, "preview_m": 20 * taus, "group": "c", "no": 2, "q1": 1.0, "q2": 1.0,
                          "rcp": rcp, "dtl_n": 800.0, "sws_cm": 2.5, "rcp_gain_pct": 100 * (1 - rcp)})
    s = preview_saturation(sweep, 0.1, 1.0).iloc[0]
    assert s["saturation_s"] == pytest.approx(0.2) and s["saturation_m"] == pytest.approx(4.0)
    best = pd.DataFrame({"preview_s": [0.1, 0.1, 0.2], "rcp_gain_pct": [10.0, 20.0, 30.0],
                         "targets_met": [True, True, True]})
    assert preview_claim(best, 0.1) == {"mean_pct": 15.0, "min_pct": 10.0, "max_pct": 20.0, "rows": 2}
