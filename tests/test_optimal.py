import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road, evaluate, two_mass
from qsusp.errors import InfeasibleDesignError, UnstableSystemError
from qsusp.io import read_thesis_table
from qsusp import optimal as opt

CAR = QuarterCar(250.0, 50.0, 120000.0)
Q1, Q2 = 40.5e8, 3.35e8
V_THESIS = opt.road_noise_intensity(1e-6, 20.0, pi=3.14)
HAC = dict(alpha=0.005, speed=20.0)  # Hac's road of the "separate" form at the thesis's speed
GTOL = 1e-9  # the config's active.gtol
LAW = dict(noise_intensity=1.0, gtol=GTOL)  # the config's active.noise_intensity and gtol


# --- structural tests (section 2.3) ------------------------------------------------------------

def test_quarter_car_has_one_uncontrollable_and_one_unobservable_mode():
    s = opt.quarter_car_system(CAR)
    assert opt.controllability_rank(s.A, s.B) == 4
    assert opt.observability_rank(s.A, s.C) == 4
    # the road integrator (eigenvalue 0) cannot be moved: the 5-state problem is not stabilisable
    assert not opt.is_stabilizable(s.A, s.B)
    As, Bs, Gs, Cs = opt.thompson_subsystem(s)
    assert opt.controllability_rank(As, Bs) == 4 and opt.observability_rank(As, Cs) == 4
    assert opt.is_stabilizable(As, Bs) and opt.is_detectable(As, Cs)
    assert Gs.ravel() == pytest.approx([-1, -1, 0, 0])
    assert Cs == pytest.approx(np.array([[1, 0, 0, 0], [-1, 1, 0, 0]]))


def test_full_state_law_refuses_problems_without_stabilising_solution():
    s = opt.quarter_car_system(CAR)
    with pytest.raises(UnstableSystemError, match="5-state"):
        opt.full_state_law(s.A, s.B, s.C.T @ s.C, 1.0, name="5-state quarter car")
    # an unstable mode invisible in the index: x' = x, z = 0 * x
    with pytest.raises(UnstableSystemError, match="detectable"):
        opt.full_state_law([[1.0, 0.0], [0.0, -1.0]], [[1.0], [1.0]], np.diag([0.0, 1.0]), 1.0, name="toy")
    with pytest.raises(InfeasibleDesignError):
        opt.full_state_law([[-1.0]], [[1.0]], [[1.0]], 0.0)


def test_scalar_riccati_by_hand():
    # x' = a x + b u: P = (a + sqrt(a^2 + b^2 q / r)) r / b^2, F = b P / r
    a, b, q, r = 0.5, 2.0, 3.0, 0.7
    law = opt.full_state_law([[a]], [[b]], [[q]], [[r]], V=[[2.0]])
    P = (a + np.sqrt(a * a + b * b * q / r)) * r / b**2
    assert law.P[0, 0] == pytest.approx(P, rel=1e-12)
    assert law.F[0, 0] == pytest.approx(b * P / r, rel=1e-12)
    assert law.J == pytest.approx(2.0 * P, rel=1e-12)


# --- full-state law of section 2.4.1 --------------------------------------------------------------

def test_riccati_reproduces_printed_full_state_law():
    law = opt.quarter_car_full_state(CAR, Q1, Q2, 1.0)
    assert law.gains == pytest.approx([30118, -18303, 1204, -3170], abs=1.0)
    assert law.road_relative
    assert np.all(law.eigenvalues.real < 0)


def test_limited_state_with_full_measurement_converges_to_riccati_law():
    # section 2.2.2: with M = I the gradient condition reduces to the Riccati equation
    As, Bs, Gs, Cs = opt.thompson_subsystem(opt.quarter_car_system(CAR))
    Q = Cs.T @ np.diag([Q1, Q2]) @ Cs
    full = opt.full_state_law(As, Bs, Q, 1.0, V=V_THESIS * Gs @ Gs.T)
    problem = opt.LimitedStateProblem(As, Bs, np.eye(4), Q, np.eye(1), V_THESIS * Gs @ Gs.T, name="M = I")
    result = opt.optimise_limited_state(problem, [[-25000, 15000, -1000, 3000]], gtol=GTOL)
    assert result.converged
    assert result.gains == pytest.approx(full.F, rel=1e-6)
    assert result.J == pytest.approx(full.J, rel=1e-10)


# --- limited state, section 2.4.2 ---------------------------------------------------------------------

def _relative_displacement_problem(v=V_THESIS):
    problem, coordinates = opt.quarter_car_limited_state_problem(CAR, Q1, Q2, "relative_displacement", v)
    assert coordinates == "thompson"
    return problem


def test_initial_estimate_reproduces_printed_eigenvalues_J_and_gradients():
    problem = _relative_displacement_problem()
    K = np.array([[-30000.0, -1000.0, 3000.0]])
    eig = np.linalg.eigvals(problem.A - problem.B @ K @ problem.M)
    eig = eig[np.argsort(eig.real)]
    assert eig.real == pytest.approx([-11.28, -11.28, -4.722, -4.722], abs=5e-3)
    assert np.sort(np.abs(eig.imag)) == pytest.approx([8.967, 8.967, 51.74, 51.74], abs=5e-3)
    J, grad = problem.cost(K)
    assert J == pytest.approx(27588, abs=0.5)
    assert grad.ravel() == pytest.approx([-0.19404, -0.38616, -1.7744], rel=2e-4)
    # with the exact pi the index is 0.05 % higher
    J_pi, _ = _relative_displacement_problem(opt.road_noise_intensity(1e-6, 20.0)).cost(K)
    assert J_pi / J == pytest.approx(np.pi / 3.14, rel=1e-12)


def _random_stable_problem(seed=3, n=5, p=2, m=3):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n)) - 4.0 * np.eye(n)
    B, M = rng.normal(size=(n, p)), rng.normal(size=(m, n))
    G = rng.normal(size=(n, 2))
    Cq = rng.normal(size=(3, n))
    N = 0.1 * rng.normal(size=(n, p))
    R = np.diag([1.0, 2.0])
    return opt.LimitedStateProblem(A, B, M, Cq.T @ Cq + 0.5 * np.eye(n), R, G @ G.T, N=N, name="random"), rng


@pytest.mark.parametrize("which", ["quarter car", "random with cross weight"])
def test_gradient_matches_finite_differences(which):
    if which == "quarter car":
        problem, K = _relative_displacement_problem(), np.array([[-30000.0, -1000.0, 3000.0]])
    else:
        problem, rng = _random_stable_problem()
        K = 0.05 * rng.normal(size=(2, 3))
    J, grad = problem.cost(K)
    fd = np.zeros_like(K)
    for idx in np.ndindex(K.shape):
        h = 1e-6 * max(abs(K[idx]), 1.0)
        d = np.zeros_like(K)
        d[idx] = h
        fd[idx] = (problem.cost(K + d)[0] - problem.cost(K - d)[0]) / (2 * h)
    assert grad == pytest.approx(fd, rel=1e-5, abs=1e-9 * abs(J))


def test_cost_refuses_unstable_gain():
    problem = _relative_displacement_problem()
    with pytest.raises(UnstableSystemError, match="relative_displacement"):
        problem.cost([[30000.0, 1000.0, 3000.0]])


@pytest.mark.parametrize("form,K0,printed", [
    ("relative_displacement", [-30000, -1000, 3000], [-29820, -1008, 4457]),
    ("relative", [-3000, -1000], [-3785, -1320]),
    ("separate", [-30000, 30000, -1000, 3000], [-29293, 30530, -998, 4487]),
])
def test_converged_limited_state_optimum_is_stationary_stable_and_beats_printed_law(form, K0, printed):
    problem, _ = opt.quarter_car_limited_state_problem(CAR, Q1, Q2, form, V_THESIS, **HAC)
    result = opt.optimise_limited_state(problem, [K0], gtol=GTOL)
    assert result.converged and result.relative_grad <= 1e-9
    assert np.all(result.eigenvalues.real < 0)
    J_printed, grad_printed = problem.cost([printed])
    assert result.J < J_printed
    # the printed law is not stationary: its scale-free gradient is orders of magnitude larger
    rel_printed = np.max(np.abs(grad_printed * np.asarray(printed))) / J_printed
    assert rel_printed > 1e-4 > 1e4 * result.relative_grad
    # and the converged optimum does not depend on where the search starts
    again = opt.optimise_limited_state(problem, [1.1 * np.asarray(printed, float)], gtol=GTOL)
    assert again.gains == pytest.approx(result.gains, rel=1e-7)


def test_fixed_entries_are_held_and_the_free_ones_are_stationary():
    problem, _ = _random_stable_problem()
    free = np.array([[True, False, True], [False, True, True]])
    K0 = np.array([[0.0, 0.3, 0.0], [-0.2, 0.0, 0.0]])
    held = opt.LimitedStateProblem(**{**problem.__dict__, "free": free})
    result = opt.optimise_limited_state(held, K0, gtol=GTOL)
    assert result.converged
    assert result.gains[~free] == pytest.approx(K0[~free])
    assert np.abs(result.grad[free]).max() <= 1e-6 * result.J
    full = opt.optimise_limited_state(problem, K0, gtol=GTOL)
    assert full.J <= result.J


def test_unstable_start_is_refused():
    problem = _relative_displacement_problem()
    with pytest.raises(UnstableSystemError, match="starting gain"):
        opt.optimise_limited_state(problem, [[30000.0, 1000.0, 3000.0]], gtol=GTOL)


def test_printed_gains_conversion():
    assert opt.printed_gains([1, 2, 3, 4], "thompson") == pytest.approx([1, 2, 3, 4])
    assert opt.printed_gains([0, 1, 2, 3, 4], "original") == pytest.approx([1, 2, 3, 4])
    with pytest.raises(ValueError):
        opt.printed_gains([5, 1, 2, 3, 4], "original")


def test_limited_state_law_wrapper_matches_frequency_model():
    law = opt.quarter_car_limited_state(CAR, Q1, Q2, "relative_displacement", [-30000, -1000, 3000], 1.0, gtol=GTOL)
    assert law.gains[0] == pytest.approx(-law.gains[1])
    model = opt.law_model(CAR, law)
    # the state-space closed loop of the optimisation and the frequency-domain model share eigenvalues
    assert np.sort_complex(np.linalg.eigvals(model.A)) == pytest.approx(np.sort_complex(law.eigenvalues), rel=1e-9)


# --- forward checks of Tables 5.1 and 5.2 --------------------------------------------------------------

@pytest.mark.parametrize("table,road_relative", [("table_5_1", True), ("table_5_2", False)])
def test_published_gains_reproduce_tables(thesis_dir, table, road_relative):
    t = read_thesis_table(thesis_dir / f"{table}.csv")
    if table == "table_5_1":
        t = t[~((t.group == "a") & (t.no == 3))]  # erratum: row a3's printed DTL (826) is not its gains' (862)
    m = evaluate(two_mass(CAR, gains=t[["k1", "k2", "k3", "k4"]].to_numpy(float), road_relative=road_relative),
                 Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25))
    assert m.rcp == pytest.approx(t.rcp.to_numpy(), rel=0.01)
    assert m.dtl == pytest.approx(t.dtl_n.to_numpy(), rel=0.01)
    assert m.sws_cm == pytest.approx(t.sws_cm.to_numpy(), rel=0.0125)


def test_stationary_weights_recover_the_weights_of_a_converged_law_and_flag_printed_ones():
    law = opt.quarter_car_limited_state(CAR, Q1, Q2, "separate", [-30000, 30000, -1000, 3000], 1.0, **HAC, gtol=GTOL)
    q, rel, _ = opt.stationary_weights(CAR, law.gains, "separate", **HAC)
    assert q == pytest.approx([Q1, Q2], rel=1e-5)
    assert np.abs(rel).max() < 1e-8
    _, rel_printed, _ = opt.stationary_weights(CAR, [29293, -30530, 998, -4487], "separate", **HAC)
    assert np.abs(rel_printed).max() > 1e-3  # the printed law of section 2.4.2 is not an optimum


def test_diverging_limited_state_search_is_reported_as_having_no_minimiser():
    with pytest.raises(InfeasibleDesignError, match="no finite minimiser"):
        opt.quarter_car_limited_state(CAR, 3e9, 3.16e7, "separate", None, 1.0, **HAC, gtol=GTOL)


def test_table_5_1_row_a3_printed_dtl_has_transposed_digits(thesis_dir):
    t = read_thesis_table(thesis_dir / "table_5_1.csv")
    a3 = t[(t.group == "a") & (t.no == 3)][["k1", "k2", "k3", "k4"]].to_numpy(float)
    m = evaluate(two_mass(CAR, gains=a3, road_relative=True), Road(3.14e-6, 2.5, 20.0),
                 Band(0.25, 15.0, 0.25))
    assert float(m.dtl[0]) == pytest.approx(862, rel=1e-3)  # printed 826
    assert float(m.rcp[0]) == pytest.approx(1.390, rel=1e-3)


# --- the road's speed reaches the laws that depend on it ------------------------------------------

def test_full_state_law_on_hac_road_at_30_m_s_is_lqr_of_the_30_m_s_problem():
    import control

    Qz = np.diag([Q1, Q2])
    laws = {}
    for speed in (20.0, 30.0):
        s = opt.quarter_car_system(CAR, alpha=0.005, speed=speed)
        assert s.A[0, 0] == pytest.approx(-2 * np.pi * speed * 0.005)
        laws[speed] = opt.full_state_law(s.A, s.B, s.C.T @ Qz @ s.C, 1.0, name=f"Hac road {speed} m/s").F
        K, _, _ = control.lqr(s.A, s.B, s.C.T @ Qz @ s.C, np.eye(1), method="scipy")
        np.testing.assert_allclose(laws[speed], K, rtol=1e-8)
    # the road-state gain depends on U alpha; a 20 m/s design is not the 30 m/s optimum
    assert abs(laws[30.0][0, 0] / laws[20.0][0, 0] - 1) > 1e-3


def test_thompson_full_state_law_does_not_depend_on_the_speed():
    # integrated white noise (alpha = 0): the speed only scales the noise intensity, never the gains (2.3.1)
    import control

    As, Bs, _, Cs = opt.thompson_subsystem(opt.quarter_car_system(CAR))
    K, _, _ = control.lqr(As, Bs, Cs.T @ np.diag([Q1, Q2]) @ Cs, np.eye(1), method="scipy")
    law = opt.quarter_car_law(CAR, Q1, Q2, kind="full", form="separate", **LAW)
    np.testing.assert_allclose(law.K, K, rtol=1e-8)


def test_separate_form_limited_state_law_is_designed_for_the_given_speed():
    laws = {U: opt.quarter_car_law(CAR, Q1, Q2, "limited", "separate", alpha=0.005, speed=U, **LAW) for U in (20.0, 30.0)}
    assert np.max(np.abs(laws[30.0].gains / laws[20.0].gains - 1)) > 1e-3
    # each is stationary for its own road and not for the other's
    _, rel_own, _ = opt.stationary_weights(CAR, laws[30.0].gains, "separate", alpha=0.005, speed=30.0)
    _, rel_other, _ = opt.stationary_weights(CAR, laws[30.0].gains, "separate", alpha=0.005, speed=20.0)
    assert np.abs(rel_own).max() < 1e-6 < np.abs(rel_other).max()
    with pytest.raises(ValueError, match="configured speed"):
        opt.quarter_car_law(CAR, Q1, Q2, "limited", "separate", alpha=0.005, **LAW)


def test_active_sweep_designs_its_limited_state_laws_at_the_road_speed():
    from qsusp.optimal import active_sweep

    band = Band(0.25, 15.0, 0.25)
    for U in (20.0, 30.0):
        s = active_sweep(CAR, Road(3.14e-6, 2.5, U), band, [Q1], [Q2], kind="limited", form="separate", alpha=0.005,
                         **LAW)
        law = opt.quarter_car_law(CAR, Q1, Q2, "limited", "separate", alpha=0.005, speed=U, **LAW)
        np.testing.assert_allclose(s["gains"][0, 0], law.gains, rtol=1e-6)
