import numpy as np
import pytest

from qsusp.vehicle import QuarterCar, damping_coefficient, damping_ratio, natural_frequency, spring_stiffness


def test_fn_gamma_round_trip():
    ks = spring_stiffness([0.5, 1.0, 2.0], 250.0)
    assert np.allclose(natural_frequency(ks, 250.0), [0.5, 1.0, 2.0])
    cs = damping_coefficient(0.4, ks, 250.0)
    assert np.allclose(damping_ratio(cs, ks, 250.0), 0.4)


def test_one_hertz_body_by_hand():
    # Ks = mb (2 pi)^2 for fn = 1 Hz; critical damping 2 sqrt(Ks mb) = 4 pi mb
    assert spring_stiffness(1.0, 250.0) == pytest.approx(250.0 * 4 * np.pi**2)
    assert damping_coefficient(1.0, spring_stiffness(1.0, 250.0), 250.0) == pytest.approx(4 * np.pi * 250.0)


@pytest.mark.parametrize("field", ["body_mass", "wheel_mass", "tyre_stiffness"])
def test_non_positive_parameters_are_refused(field):
    with pytest.raises(ValueError, match=field):
        QuarterCar(**{"body_mass": 250.0, "wheel_mass": 50.0, "tyre_stiffness": 120000.0, field: 0.0})


def test_mass_ratio():
    assert QuarterCar(250.0, 31.25, 120000.0).mass_ratio == pytest.approx(0.125)


def test_with_mass_ratio_keeps_body_and_tyre():
    car = QuarterCar(300.0, 60.0, 150000.0, 80.0).with_mass_ratio(0.125)
    assert (car.body_mass, car.wheel_mass, car.tyre_stiffness, car.tyre_damping) == (300.0, 37.5, 150000.0, 80.0)
    assert car.name == "mw/mb=0.125"
