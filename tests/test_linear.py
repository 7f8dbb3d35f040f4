import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road, UnstableSystemError, evaluate, frequency_response, two_mass
from qsusp.linear import LinearModel, is_stable, output_psd
from qsusp.models import from_second_order

CAR = QuarterCar(250.0, 50.0, 120000.0)
KS, CS = 16000.0, 1200.0


def test_single_degree_of_freedom_base_excitation():
    # m x'' + c (x' - x0') + k (x - x0) = 0: |X/X0|^2 = (k^2 + (c w)^2) / ((k - m w^2)^2 + (c w)^2)
    m, c, k = 100.0, 300.0, 40000.0
    model = from_second_order([[m]], [[c]], [[k]], [k], [c], body=0, wheel=0, tyre_stiffness=k, tyre_damping=c)
    f = np.array([0.3, 1.0, 3.18, 10.0])
    w = 2 * np.pi * f
    h = frequency_response(model, f)
    # output 2 is x1 - x2 = 0 for one dof; acceleration is -w^2 X
    transmissibility = np.sqrt((k**2 + (c * w) ** 2) / ((k - m * w**2) ** 2 + (c * w) ** 2))
    assert np.abs(h[:, 0]) == pytest.approx(w**2 * transmissibility, rel=1e-10)


def test_static_limit():
    # At zero frequency wheel and body follow the road: no working space, no tyre load, no acceleration.
    h = frequency_response(two_mass(CAR, KS, CS), np.array([1e-6]))[0]
    assert np.abs(h) == pytest.approx([0, 0, 0], abs=1e-6)


def test_high_frequency_limit():
    # Far above wheel hop the masses stand still: tyre load -> Kt x0, SWS -> 0.
    h = frequency_response(two_mass(CAR, KS, CS), np.array([1e4]))[0]
    assert np.abs(h[1]) == pytest.approx(CAR.tyre_stiffness, rel=1e-3)
    assert np.abs(h[2]) < 1e-4


def test_white_velocity_mean_squares_match_closed_form():
    # Road with n1 = 2 is white velocity: one-sided velocity PSD 4 pi^2 B U, intensity V = 2 pi^2 B U.
    # Lyapunov closed forms (derived symbolically for states x1-x0, x2-x0, x1', x2'):
    #   E[sws^2] = V (mb + mw) / (2 cs)
    #   E[acc^2] = V (cs^2 kt + ks^2 (mb + mw)) / (2 cs mb^2)
    #   E[F^2]  = V (cs^2 kt M^2 + ks^2 M^3 - 2 ks kt mb mw M + kt^2 mb^2 mw) / (2 cs mb^2),  M = mb + mw
    road = Road(roughness=1e-6, exponent=2.0, speed=20.0)
    V = 2 * np.pi**2 * road.roughness * road.speed
    mb, mw, kt, ks, cs = CAR.body_mass, CAR.wheel_mass, CAR.tyre_stiffness, KS, CS
    M = mb + mw
    expected = {
        "acc": V * (cs**2 * kt + ks**2 * M) / (2 * cs * mb**2),
        "tyre": V * (cs**2 * kt * M**2 + ks**2 * M**3 - 2 * ks * kt * mb * mw * M + kt**2 * mb**2 * mw) / (2 * cs * mb**2),
        "sws": V * M / (2 * cs),
    }
    f = np.geomspace(1e-3, 3e3, 200001)
    h2 = np.abs(frequency_response(two_mass(CAR, ks, cs), f)) ** 2 * road.psd(f)[:, None]
    mean_square = np.trapezoid(h2, f, axis=0)
    assert mean_square == pytest.approx([expected["acc"], expected["tyre"], expected["sws"]], rel=2e-3)
    metrics = evaluate(two_mass(CAR, ks, cs), road, f)
    assert metrics.sws**2 == pytest.approx(expected["sws"], rel=2e-3)
    assert metrics.dtl**2 == pytest.approx(expected["tyre"], rel=2e-3)


def test_batch_equals_one_at_a_time():
    ks = np.array([[8000.0, 16000.0], [24000.0, 30000.0]])
    cs = np.array([[800.0, 1000.0], [1500.0, 2500.0]])
    batch = evaluate(two_mass(CAR, ks, cs), Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25))
    assert batch.rcp.shape == (2, 2)
    for i in range(2):
        for j in range(2):
            one = evaluate(two_mass(CAR, ks[i, j], cs[i, j]), Road(3.14e-6, 2.5, 20.0),
                           Band(0.25, 15.0, 0.25))
            assert batch.rcp[i, j] == pytest.approx(one.rcp, rel=1e-12)
            assert batch.sws[i, j] == pytest.approx(one.sws, rel=1e-12)


def test_rcp_applies_the_weighting_to_the_acceleration_psd():
    f = Band(0.25, 15.0, 0.25).frequencies
    model = two_mass(CAR, KS, CS)
    unweighted = np.abs(frequency_response(model, f)[:, 0]) ** 2 * Road(3.14e-6, 2.5, 20.0).psd(f)
    weighted = output_psd(model, Road(3.14e-6, 2.5, 20.0), f)[:, 0]
    assert weighted[f < 4] == pytest.approx(unweighted[f < 4] * f[f < 4] / 8)


def test_unstable_design_is_named():
    # A negative damper makes the body mode unstable.
    model = two_mass(CAR, np.array([KS, KS]), np.array([CS, -CS]), name="test car")
    assert list(is_stable(model)) == [True, False]
    with pytest.raises(UnstableSystemError, match=r"test car\[1\]"):
        evaluate(model, Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25))
    metrics = evaluate(model, Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25), require_stable=False)
    assert np.isfinite(metrics.rcp[0]) and np.isnan(metrics.rcp[1])


def test_band_lines():
    f = Band(0.25, 15.0, 0.25).frequencies
    assert f.size == 60 and f[0] == 0.25 and f[-1] == 15.0
    with pytest.raises(ValueError):
        Band(1.0, 1.0, 0.25)


def _two_mass_by_hand(mw, mb, kt, ct, ks, cs):
    """python-control model of eq 4.1 written out here: states (x1, x2, x1', x2'), inputs (x0, x0'),
    outputs (body acceleration x2'', tyre load Kt (x0 - x1) + Ct (x0' - x1'), working space x1 - x2)."""
    import control

    wheel_row = [-(kt + ks) / mw, ks / mw, -(ct + cs) / mw, cs / mw]
    body_row = [ks / mb, -ks / mb, cs / mb, -cs / mb]
    A = [[0, 0, 1, 0], [0, 0, 0, 1], wheel_row, body_row]
    B = [[0, 0], [0, 0], [kt / mw, ct / mw], [0, 0]]
    C = [body_row, [-kt, 0, -ct, 0], [1, -1, 0, 0]]
    D = [[0, 0], [kt, ct], [0, 0]]
    return control.ss(A, B, C, D)


def _per_unit_road_displacement(system, f):
    """(nf, 3) response to x0 = 1 (so x0' = j w) from python-control's frequency response of ``system``."""
    import control

    omega = 2 * np.pi * np.asarray(f)
    h = control.frequency_response(system, omega).complex  # (outputs, inputs, nf)
    return (h[:, 0, :] + 1j * omega * h[:, 1, :]).T


@pytest.mark.parametrize("tyre_damping", [0.0, 150.0])
def test_frequency_response_and_dc_gain_against_python_control(tyre_damping):
    import control

    car = QuarterCar(250.0, 50.0, 120000.0, tyre_damping)
    f = Band(0.25, 15.0, 0.25).frequencies
    by_hand = _two_mass_by_hand(50.0, 250.0, 120000.0, tyre_damping, KS, CS)
    model = two_mass(car, KS, CS)
    np.testing.assert_allclose(frequency_response(model, f), _per_unit_road_displacement(by_hand, f),
                               rtol=1e-9, atol=1e-12)
    # the exported StateSpace is the same system (inputs x0, x0'; outputs acceleration, tyre load, SWS)
    exported = model.to_statespace()
    assert (exported.ninputs, exported.noutputs) == (2, 3) and isinstance(model, LinearModel)
    np.testing.assert_allclose(_per_unit_road_displacement(exported, f), _per_unit_road_displacement(by_hand, f),
                               rtol=1e-9, atol=1e-12)
    # statically the car follows the road: no acceleration, tyre load or working space per metre of road
    # displacement; a constant road velocity x0' = 1 m/s ramps both masses and leaves Ct (x0' - x1') = 0
    np.testing.assert_allclose(control.dcgain(exported), np.zeros((3, 2)), atol=1e-9)
