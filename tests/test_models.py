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


def test_three_mass_batch_shapes():
    model = three_mass(CAR, [8000.0, 9000.0], 1000.0, 6.25, 7000.0, 70.0)
    assert model.batch_shape == (2,) and model.n_states == 6
    assert evaluate(model, Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25)).dtl.shape == (2,)
