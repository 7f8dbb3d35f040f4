import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road, evaluate, frequency_response, three_mass, two_mass

CAR = QuarterCar(250.0, 31.25, 120000.0)
F = Band(0.25, 15.0, 0.25).frequencies


def test_negligible_absorber_is_the_two_mass_system():
    h2 = frequency_response(two_mass(CAR, 10000.0, 1000.0), F)
    h3 = frequency_response(three_mass(CAR, 10000.0, 1000.0, 1e-9, 1e-3, 1e-6), F)
    assert h3 == pytest.approx(h2, rel=1e-6)


def test_zero_gains_are_passive():
    passive = frequency_response(two_mass(CAR, 10000.0, 1000.0), F)
    active = frequency_response(two_mass(CAR, 10000.0, 1000.0, gains=[0, 0, 0, 0]), F)
    assert active == pytest.approx(passive)


def test_actuator_law_equal_to_spring_and_damper_is_passive():
    # u = Ks (x1 - x2) + Cs (x1' - x2') acting +u on the body and -u on the wheel is the passive suspension.
    ks, cs = 12000.0, 900.0
    passive = frequency_response(two_mass(CAR, ks, cs), F)
    for road_relative in (False, True):  # (x1 - x0) - (x2 - x0) = x1 - x2: the road terms cancel
        active = frequency_response(two_mass(CAR, gains=[ks, -ks, cs, -cs], road_relative=road_relative), F)
        assert active == pytest.approx(passive, rel=1e-10)


def test_road_relative_law_feeds_the_road_through():
    # u = k (x2 - x0) on the body (a spring to the road: a skyhook-type spring) differs from u = k x2.
    k = -5000.0
    absolute = frequency_response(two_mass(CAR, 8000.0, 800.0, gains=[0, k, 0, 0]), F)
    relative = frequency_response(two_mass(CAR, 8000.0, 800.0, gains=[0, k, 0, 0], road_relative=True), F)
    assert not np.allclose(absolute, relative)
    # the relative law has a static equilibrium with the body on the road: zero working space at f -> 0
    assert np.abs(frequency_response(two_mass(CAR, 8000.0, 800.0, gains=[0, k, 0, 0], road_relative=True),
                                     np.array([1e-6]))[0, 2]) < 1e-6


def _three_mass_by_hand(mw, mb, ma, kt, ks, cs, ka, ca):
    """python-control model of eq 4.5 written out here: states (x1, x2, x3, x1', x2', x3') of wheel, body and
    absorber, inputs (x0, x0'), outputs (body acceleration, tyre load Kt (x0 - x1), working space x1 - x2)."""
    import control

    wheel_row = [-(kt + ks + ka) / mw, ks / mw, ka / mw, -(cs + ca) / mw, cs / mw, ca / mw]
    body_row = [ks / mb, -ks / mb, 0, cs / mb, -cs / mb, 0]
    absorber_row = [ka / ma, 0, -ka / ma, ca / ma, 0, -ca / ma]
    A = np.vstack([np.hstack([np.zeros((3, 3)), np.eye(3)]), [wheel_row, body_row, absorber_row]])
    B = [[0, 0]] * 3 + [[kt / mw, 0], [0, 0], [0, 0]]
    C = [body_row, [-kt, 0, 0, 0, 0, 0], [1, -1, 0, 0, 0, 0]]
    D = [[0, 0], [kt, 0], [0, 0]]
    return control.ss(A, B, C, D)


def test_three_mass_batch_against_python_control_and_its_metrics():
    import control

    stiffnesses = [8000.0, 9000.0]
    model = three_mass(CAR, stiffnesses, 1000.0, 6.25, 7000.0, 70.0)
    band, road = Band(0.25, 15.0, 0.25), Road(3.14e-6, 2.5, 20.0)
    h = frequency_response(model, F)
    omega = 2 * np.pi * F
    from qsusp.weighting import comfort_weighting

    metrics = evaluate(model, road, band)
    for k, ks in enumerate(stiffnesses):
        by_hand = control.frequency_response(_three_mass_by_hand(31.25, 250.0, 6.25, 120000.0, ks, 1000.0, 7000.0,
                                                                 70.0), omega).complex
        expected = (by_hand[:, 0, :] + 1j * omega * by_hand[:, 1, :]).T  # (nf, 3) per unit road displacement
        np.testing.assert_allclose(h[k], expected, rtol=1e-9)
        # r.m.s. values by the trapezoidal rule over the band's lines: the road's displacement PSD times |H|^2,
        # the acceleration's weighted by the comfort weighting W2 of the squared acceleration
        weights = np.c_[comfort_weighting(F), np.ones((F.size, 2))]
        mean_square = np.trapezoid(np.abs(expected) ** 2 * road.psd(F)[:, None] * weights, F, axis=0)
        assert [metrics.rcp[k], metrics.dtl[k], metrics.sws[k]] == pytest.approx(np.sqrt(mean_square), rel=1e-9)
    assert metrics.sws[0] > metrics.sws[1]  # the stiffer spring moves less
