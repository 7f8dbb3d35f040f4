"""The laws' Riccati and Lyapunov solves against python-control and scipy, to the bit, and without their imports.

``qsusp.optimal`` solves the regulator's Riccati equation as ``control.lqr(..., method="scipy")`` does and the
limited-state index's Lyapunov equations as ``scipy.linalg.solve_continuous_lyapunov`` does, with the same LAPACK
calls and without the import of python-control or the per-call validation; these tests hold the results equal
bit for bit, so the tables do not change.
"""

import subprocess
import sys

import numpy as np
import pytest
from scipy import linalg

from qsusp import QuarterCar
from qsusp import optimal as opt

CAR = QuarterCar(250.0, 50.0, 120000.0)


def _quarter_car_problems():
    """(A, B, Q, R, N) of the thesis's full-state problems: Thompson's subsystem and the Hac road at two speeds."""
    problems = []
    for q1, q2 in ((40.5e8, 3.35e8), (1e8, 3e10), (1e11, 1e6)):
        As, Bs, _, Cs = opt.thompson_subsystem(opt.quarter_car_system(CAR))
        problems.append((As, Bs, Cs.T @ np.diag([q1, q2]) @ Cs, np.eye(1), np.zeros((len(As), 1))))
        for speed in (20.0, 30.0):
            s = opt.quarter_car_system(CAR, alpha=0.005, speed=speed)
            problems.append((s.A, s.B, s.C.T @ np.diag([q1, q2]) @ s.C, np.eye(1), np.zeros((len(s.A), 1))))
    return problems


def _random_problems(count):
    rng = np.random.default_rng(20261217)
    problems = []
    for _ in range(count):
        n, p = rng.integers(2, 7), rng.integers(1, 3)
        A, B = rng.normal(size=(n, n)), rng.normal(size=(n, p))
        C = rng.normal(size=(n, n))
        R = rng.normal(size=(p, p))
        problems.append((A, B, C.T @ C + np.eye(n), R @ R.T + np.eye(p), np.zeros((n, p))))
    return problems


@pytest.mark.parametrize("problem", _quarter_car_problems() + _random_problems(20))
def test_the_riccati_law_is_python_controls_lqr_to_the_bit(problem):
    import control

    A, B, Q, R, N = problem
    F, P, eig = control.lqr(A, B, Q, R, N, method="scipy")
    law = opt.full_state_law(A, B, Q, R, N)
    assert np.array_equal(law.F, F) and np.array_equal(law.P, P) and np.array_equal(law.eigenvalues, eig)


def test_a_cross_weight_gives_python_controls_law_too():
    import control

    A, B, Q, R, _ = _quarter_car_problems()[1]
    j = int(np.argmax(np.diag(Q)))
    N = 0.5 * Q[:, [j]] / np.sqrt(Q[j, j])  # Q - N R^-1 N^T stays non-negative definite (Cauchy-Schwarz, R = 1)
    F, P, eig = control.lqr(A, B, Q, R, N, method="scipy")
    law = opt.full_state_law(A, B, Q, R, N)
    assert np.array_equal(law.F, F) and np.array_equal(law.P, P) and np.array_equal(law.eigenvalues, eig)


def test_an_asymmetric_weight_is_refused_with_the_systems_name():
    A, B, Q, R, N = _quarter_car_problems()[0]
    Q = Q.copy()
    Q[0, 1] += 1.0
    with pytest.raises(opt.InfeasibleDesignError, match="symmetric"):
        opt.full_state_law(A, B, Q, R, N, name="skewed")


def test_the_lyapunov_solves_are_scipys_to_the_bit():
    rng = np.random.default_rng(7)
    for n in (2, 4, 5, 6):
        for _ in range(200):
            a = rng.normal(size=(n, n)) - 2.5 * np.eye(n)
            q = rng.normal(size=(n, n))
            q = q + q.T
            for matrix in (a, a.T):  # the observability equation solves with the transposed closed loop
                assert np.array_equal(opt._lyapunov(matrix, q), linalg.solve_continuous_lyapunov(matrix, q))
            r, u, eig = opt._real_schur(a)
            r_scipy, u_scipy = linalg.schur(a, output="real")
            assert np.array_equal(r, r_scipy) and np.array_equal(u, u_scipy)
            np.testing.assert_allclose(np.sort_complex(eig), np.sort_complex(np.linalg.eigvals(a)), rtol=1e-9,
                                       atol=1e-12)


def test_the_limited_state_cost_is_the_one_of_scipys_lyapunov_solver():
    problem, _ = opt.quarter_car_limited_state_problem(CAR, 40.5e8, 3.35e8, "separate", 1.0, alpha=0.005, speed=20.0)
    law = opt.quarter_car_law(CAR, 40.5e8, 3.35e8, "full", "separate", noise_intensity=1.0, gtol=1e-9)
    K = opt.limited_state_start(law, "separate")
    A, B, M, K, Q, R, V, N = problem.arrays(K)
    KM = K @ M
    Acl = A - B @ KM
    Qcl = Q - N @ KM - KM.T @ N.T + KM.T @ R @ KM
    Wc = linalg.solve_continuous_lyapunov(Acl, -V)
    Wo = linalg.solve_continuous_lyapunov(Acl.T, -0.5 * (Qcl + Qcl.T))
    J, grad = problem.cost(K)
    assert J == float(np.trace(Wo @ V))
    assert np.array_equal(grad, 2.0 * (R @ KM - N.T - B.T @ Wo) @ Wc @ M.T)


def test_designing_a_full_state_law_imports_neither_python_control_nor_scipy_optimize():
    code = ("import sys; from qsusp import QuarterCar; from qsusp.optimal import quarter_car_law; "
            "quarter_car_law(QuarterCar(250.0, 50.0, 120000.0), 4.05e9, 3.35e8, 'full', 'separate', "
            "noise_intensity=1.0, gtol=1e-9); print('control' in sys.modules, 'scipy.optimize' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]
