import numpy as np
import pytest

from qsusp import semiactive as sa
from qsusp.search import semiactive_design_for_targets, semiactive_design_start
from qsusp.io import read_thesis_table
from qsusp.linear import Band, evaluate, frequency_response
from qsusp.models import two_mass
from qsusp.road import Road, random_phases, sine_sum_profiles
from qsusp.vehicle import QuarterCar

FS = 512.0
VEHICLE = QuarterCar(250.0, 50.0, 120000.0)
ROAD = Road(3.14e-6, 2.5, 20.0)
BAND = Band(0.25, 15.0, 0.25)
GAINS_COLUMNS = ["k1", "k2", "k3", "k4"]
TABLES = {1: "full_state", 2: "limited_state", 3: "limited_state_damper"}
#: The thesis config's simulation settings (semiactive.lag, time_constant, substeps, transient).
SIMULATION = {"lag": "gate", "time_constant": 9.764e-3, "substeps": 1, "transient": 2.0}


def simulate(*args, **options):
    """qsusp.semiactive.simulate with the thesis config's settings, unless given."""
    return sa.simulate(*args, **{**SIMULATION, **options})


@pytest.fixture(scope="module")
def profiles():
    f = BAND.frequencies
    t = np.arange(3072) / FS
    return sine_sum_profiles(t, f, ROAD.psd(f), BAND.df, random_phases(5, f.size, 19880601))


def thesis(thesis_dir, n):
    table = read_thesis_table(thesis_dir / f"table_6_{n}.csv")
    return table, sa.semiactive_law(table[GAINS_COLUMNS].to_numpy(), TABLES[n])


def rel(a, b):
    return np.max(np.abs(np.asarray(a) / np.asarray(b) - 1.0))


@pytest.mark.parametrize("family", sa.FAMILIES)
def test_law_split_adds_up_to_the_active_law(family):
    rng = np.random.default_rng(1)
    gains = rng.normal(size=(6, 4)) * [3e4, 3e4, 1e3, 3e3]
    x1, x2, v1, v2, x0 = rng.normal(size=(5, 6))
    law = sa.semiactive_law(gains, family)
    total = law.spring * (x1 - x2) + law.damper * (v1 - v2) + np.einsum("ni,in->n", law.saf, [x1, x2, v1, v2, x0])
    k1, k2, k3, k4 = gains.T
    road = x0 if family == "full_state" else 0.0
    np.testing.assert_allclose(total, k1 * (x1 - road) + k2 * (x2 - road) + k3 * v1 + k4 * v2, rtol=1e-12)
    np.testing.assert_array_equal(law.spring, k1)
    np.testing.assert_array_equal(law.damper, k3 if family == "limited_state_damper" else 0.0)


def test_bad_family_and_lag_raise():
    with pytest.raises(ValueError, match="family"):
        sa.semiactive_law([1, 2, 3, 4], "skyhook")
    law = sa.semiactive_law([1e4, -1e4, 1e3, -1e3], "limited_state")
    with pytest.raises(ValueError, match="lag"):
        sa.always_on_model(VEHICLE, law, lag="valve", time_constant=SIMULATION["time_constant"])


@pytest.mark.parametrize("n, road_relative", [(1, True), (2, False), (3, False)])
def test_always_on_model_is_the_parent_active_system(thesis_dir, n, road_relative):
    table, law = thesis(thesis_dir, n)
    f = BAND.frequencies
    active = two_mass(VEHICLE, 0.0, 0.0, table[GAINS_COLUMNS].to_numpy(), road_relative=road_relative)
    np.testing.assert_allclose(frequency_response(sa.always_on_model(VEHICLE, law, "none", SIMULATION["time_constant"]), f),
                               frequency_response(active, f), rtol=1e-9)


def test_one_sided_psd_of_a_line():
    t = np.arange(2048) / FS
    x = 0.3 * np.sin(2 * np.pi * 2.5 * t + 0.7)
    psd = sa.one_sided_psd(x, FS, [2.25, 2.5, 2.75])
    np.testing.assert_allclose(psd, [0.0, 0.3**2 / (2 * 0.25), 0.0], atol=1e-12)
    with pytest.raises(ValueError, match="multiples"):
        sa.one_sided_psd(x, FS, [2.6])


def test_refine_road_is_exact_for_the_periodic_profile(profiles):
    f = BAND.frequencies
    phases = random_phases(5, f.size, 19880601)
    y, ydot = sa.refine_road(profiles, FS, 4, period=2048)
    t_fine = np.arange(y.shape[-1]) / (4 * FS)
    exact = sine_sum_profiles(t_fine, f, ROAD.psd(f), BAND.df, phases)
    np.testing.assert_allclose(y, exact, atol=1e-12 * np.max(np.abs(exact)))
    # velocity: the sine sum shifted by a quarter period per line, times 2 pi f
    exact_dot = sine_sum_profiles(t_fine, f, ROAD.psd(f) * (2 * np.pi * f) ** 2, BAND.df, phases + np.pi / 2)
    np.testing.assert_allclose(ydot, exact_dot, atol=1e-10 * np.max(np.abs(exact_dot)))
    # a record that does not repeat falls back to a spline (still close, not exact)
    y_spline, _ = sa.refine_road(profiles[:, :3000], FS, 4, period=2048)
    assert 0 < np.max(np.abs(y_spline - exact[:, : y_spline.shape[-1]])) < 1e-3 * np.max(np.abs(exact))


@pytest.mark.parametrize("n, lag", [(1, "none"), (1, "force"), (2, "gate"), (3, "command")])
def test_never_switching_law_equals_frequency_domain(thesis_dir, profiles, n, lag):
    _, law = thesis(thesis_dir, n)
    sim = simulate(VEHICLE, law, profiles, FS, band=BAND, lag=lag, switching=False)
    lin = evaluate(sa.always_on_model(VEHICLE, law, lag, SIMULATION["time_constant"]), ROAD, BAND)
    for a, b in ((sim.metrics.rcp, lin.rcp), (sim.metrics.dtl, lin.dtl), (sim.metrics.sws, lin.sws)):
        assert rel(a, b) < 0.005
    assert np.all(sim.off_fraction == 0.0)


def test_zero_saf_is_the_passive_system_and_always_off(profiles):
    ks, cs = 15000.0, 1200.0
    law = sa.semiactive_law([ks, -ks, cs, -cs], "limited_state_damper")
    sim = simulate(VEHICLE, law, profiles, FS, band=BAND, lag="gate")
    lin = evaluate(two_mass(VEHICLE, ks, cs), ROAD, BAND)
    assert rel(sim.metrics.rcp, lin.rcp) < 0.005 and rel(sim.metrics.sws, lin.sws) < 0.005
    assert sim.off_fraction == 1.0


@pytest.mark.parametrize("lag", ["gate", "force"])
def test_step_convergence(thesis_dir, profiles, lag):
    _, law = thesis(thesis_dir, 2)
    coarse = simulate(VEHICLE, law, profiles, FS, band=BAND, lag=lag, substeps=1).metrics
    fine = simulate(VEHICLE, law, profiles, FS, band=BAND, lag=lag, substeps=8).metrics
    for a, b in ((coarse.rcp, fine.rcp), (coarse.dtl, fine.dtl), (coarse.sws, fine.sws)):
        assert rel(a, b) < 2e-3  # far below the 4 % target and the ~2 % ensemble scatter


# numpy lanes against numba lanes: tests/test_simulator_determinism.py, byte for byte, for every lag with and without
# switching (a close match of Table 6.3's laws here added nothing to it)


@pytest.mark.slow
def test_batch_shape_and_history(thesis_dir, profiles):
    table, law = thesis(thesis_dir, 2)
    gains = table[GAINS_COLUMNS].to_numpy().reshape(3, 3, 4)
    res = simulate(VEHICLE, sa.semiactive_law(gains, "limited_state"), profiles, FS, band=BAND)
    assert res.metrics.rcp.shape == (3, 3) and res.ensemble.dtl.shape == (3, 3, 5) and res.psd.shape == (3, 3, 60, 3)
    hist = sa.simulate_history(VEHICLE, law, profiles[:1], FS, **SIMULATION)
    assert hist.sws.shape == (9, 1, 3072)
    np.testing.assert_allclose(hist.road[0, 0], profiles[0], atol=1e-12)
    # the gate lag scales the demand by a gate in [0, 1]; it decays while the damper is off
    assert np.all(np.abs(hist.delivered) <= np.abs(hist.demanded) * (1 + 1e-9) + 1e-9)
    off = hist.on == 0
    assert 0 < np.mean(off) < 0.5
    off &= hist.demanded != 0
    gate = hist.delivered[off] / hist.demanded[off]
    assert np.median(gate) < 0.5


@pytest.mark.parametrize("n, tolerance", [(1, {"rcp": 0.04, "dtl": 0.04, "sws": 0.04}),
                                          (2, {"rcp": 0.04, "dtl": 0.04, "sws": 0.045}),
                                          (3, {"rcp": 0.04, "dtl": 0.04, "sws": 0.08})])
def test_published_tables_with_the_gate_lag(thesis_dir, profiles, n, tolerance):
    """Tables 6.1-6.3 from their printed gains (Table 6.3 group (a) SWS is the known outlier)."""
    table, law = thesis(thesis_dir, n)
    m = simulate(VEHICLE, law, profiles, FS, band=BAND, lag="gate").metrics
    assert rel(m.rcp, table.rcp) < tolerance["rcp"]
    assert rel(m.dtl, table.dtl_n) < tolerance["dtl"]
    assert rel(m.sws_cm, table.sws_cm) < tolerance["sws"]


def test_lag_on_the_force_does_not_fit_table_6_1(thesis_dir, profiles):
    table, law = thesis(thesis_dir, 1)
    gate = simulate(VEHICLE, law, profiles, FS, band=BAND, lag="gate").metrics
    force = simulate(VEHICLE, law, profiles, FS, band=BAND, lag="force").metrics
    assert rel(gate.rcp, table.rcp) < 0.03 < np.min(force.rcp / table.rcp - 1.0)


@pytest.mark.slow
def test_design_recovers_the_weights_of_a_simulated_law(profiles):
    """A full-state law's semi-active (SWS, DTL) as targets: the search from a perturbed start finds its weights."""
    from qsusp.optimal import quarter_car_full_state

    q = np.array([2.0e9, 3.0e8])
    law = sa.semiactive_law(quarter_car_full_state(VEHICLE, *q, 1.0).gains, "full_state")
    target = simulate(VEHICLE, law, profiles, FS, band=BAND).metrics
    design = semiactive_design_for_targets(VEHICLE, "full_state", profiles, FS, float(target.sws), float(target.dtl),
                                   np.log(q) + [0.3, -0.3], speed=ROAD.speed, form="separate", gtol=1e-6, rtol=1e-3, diff_step=1e-2,
                                   noise_intensity=1.0, band=BAND, **SIMULATION)
    assert rel(design.result.metrics.sws, target.sws) < 1e-3 and rel(design.result.metrics.dtl, target.dtl) < 1e-3
    np.testing.assert_allclose([design.q1, design.q2], q, rtol=0.05)


def test_design_start_interpolates_inside_and_falls_back_outside():
    log_q = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
    sws = np.exp(log_q[:, 0])  # log SWS = log q1, log DTL = log q2: the identity map
    dtl = np.exp(log_q[:, 1])
    start, inside, _ = semiactive_design_start(log_q, sws, dtl, np.exp(0.25), np.exp(0.5))
    assert inside
    np.testing.assert_allclose(start, [0.25, 0.5])
    start, inside, nearest = semiactive_design_start(log_q, sws, dtl, np.exp(3.0), np.exp(-1.0))
    assert not inside and nearest == 1
    np.testing.assert_allclose(start, [1.0, 0.0])


def test_profile_arrays_from_the_road_table(profiles):
    import pandas as pd

    frame = pd.DataFrame({"t": np.arange(3072) / FS, **{f"profile_{k + 1}": y for k, y in enumerate(profiles)}})
    y, rate = sa.profile_arrays(frame)
    assert rate == pytest.approx(FS) and y.shape == (5, 3072)
    np.testing.assert_array_equal(y, profiles)
    with pytest.raises(ValueError, match="evenly"):
        sa.profile_arrays(frame.iloc[[0, 1, 3]])


def test_a_diverging_law_is_reported_not_returned():
    from qsusp.errors import SimulationDivergedError, UnstableSystemError

    f = Band(0.25, 15.0, 0.25).frequencies
    y = sine_sum_profiles(np.arange(3072) / 512.0, f, Road(3.14e-6, 2.5, 20.0).psd(f), 0.25, random_phases(2, f.size, 7))
    gains = [[42714.0, -44000.0, 1326.0, -4500.0], [-42714.0, 44000.0, -1326.0, 4500.0]]  # a1, then a negative spring
    with pytest.raises(SimulationDivergedError, match=r"negative spring\[1\]: the simulation diverges on road "
                                                      r"profile 1: .* at sample \d+ \(t = [0-9.]+ s") as caught:
        simulate(QuarterCar(250.0, 50.0, 120000.0), sa.semiactive_law(gains, "limited_state", name="negative spring"), y, 512.0, band=Band(0.25, 15.0, 0.25))
    assert isinstance(caught.value, UnstableSystemError)
    # the stable law alone still simulates, with finite metrics
    result = simulate(QuarterCar(250.0, 50.0, 120000.0), sa.semiactive_law(gains[:1], "limited_state"), y, 512.0, band=Band(0.25, 15.0, 0.25))
    assert np.isfinite(result.metrics.rcp).all()


def test_a_diverging_law_in_a_search_batch_gives_nan_and_the_rest_is_unchanged():
    f = Band(0.25, 15.0, 0.25).frequencies
    y = sine_sum_profiles(np.arange(3072) / 512.0, f, Road(3.14e-6, 2.5, 20.0).psd(f), 0.25, random_phases(2, f.size, 7))
    gains = [[42714.0, -44000.0, 1326.0, -4500.0], [-42714.0, 44000.0, -1326.0, 4500.0]]
    law = sa.semiactive_law(gains, "limited_state")
    batch = simulate(QuarterCar(250.0, 50.0, 120000.0), law, y, 512.0, diverged="nan", band=Band(0.25, 15.0, 0.25))
    alone = simulate(QuarterCar(250.0, 50.0, 120000.0), sa.semiactive_law(gains[:1], "limited_state"), y, 512.0, band=Band(0.25, 15.0, 0.25))
    assert np.isnan([batch.metrics.rcp[1], batch.metrics.dtl[1], batch.metrics.sws[1]]).all()
    assert batch.metrics.rcp[0] == alone.metrics.rcp[0] and batch.metrics.sws[0] == alone.metrics.sws[0]
    structure = sa.law_structure(QuarterCar(250.0, 50.0, 120000.0), "limited_state", y, 512.0, band=Band(0.25, 15.0, 0.25),
                                 **SIMULATION)
    assert np.isnan(structure(np.array(gains)).rcp[1])
    with pytest.raises(ValueError, match="diverged must be"):
        simulate(QuarterCar(250.0, 50.0, 120000.0), law, y, 512.0, diverged="ignore", band=Band(0.25, 15.0, 0.25))
