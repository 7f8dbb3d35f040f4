import numpy as np
import pytest

from qsusp import Band, QuarterCar, Road, evaluate, two_mass
from qsusp.search import active_design_for_targets, weights_for_targets
from qsusp.errors import InfeasibleDesignError, UnstableSystemError
from qsusp.optimal import quarter_car_full_state

CAR = QuarterCar(250.0, 50.0, 120000.0)

#: The thesis config's weight-search settings (active.design_tolerance, design_diff_step, q_bounds).
SOLVER = {"rtol": 1e-6, "diff_step": 1e-5}
ACTIVE = {**SOLVER, "q_bounds": (1e4, 1e14), "noise_intensity": 1.0, "gtol": 1e-9}


def test_two_equation_search_on_a_hand_solvable_map():
    # m = (w1 w2, w1 / w2^2): the targets (6, 0.75) are met at w = (3, 2) exactly
    def metrics(lw):
        w1, w2 = np.exp(lw)
        return [w1 * w2, w1 / w2**2]

    res = weights_for_targets(metrics, [6.0, 0.75], [0.0, 0.0], "toy row", **SOLVER)
    assert res.weights == pytest.approx([3.0, 2.0], rel=1e-8)
    assert np.abs(res.residual).max() <= 1e-6
    assert res.evaluations > 0


def test_unreachable_targets_raise_naming_the_row():
    def metrics(lw):  # both metrics equal: (1, 2) can never be met
        v = float(np.exp(lw[0] + lw[1]))
        return [v, v]

    with pytest.raises(InfeasibleDesignError, match="row b3"):
        weights_for_targets(metrics, [1.0, 2.0], [0.0, 0.0], "row b3", **SOLVER)


def test_metric_errors_count_as_failed_trials():
    def metrics(lw):
        if lw[0] > 5:
            raise UnstableSystemError("toy", "unstable")
        return np.exp(lw)

    res = weights_for_targets(metrics, [2.0, 3.0], [0.0, 0.0], "toy", **SOLVER)
    assert res.weights == pytest.approx([2.0, 3.0], rel=1e-8)
    with pytest.raises(InfeasibleDesignError, match="unstable"):
        weights_for_targets(metrics, [1e4, 3.0], [6.0, 0.0], "toy", **SOLVER)


def test_full_state_weights_recovered_from_their_own_performance():
    road, band = Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25)
    law = quarter_car_full_state(CAR, 40.5e8, 3.35e8, 1.0)
    m = evaluate(two_mass(CAR, gains=law.gains, road_relative=True), road, band)
    design = active_design_for_targets(CAR, road, band, float(m.sws), float(m.dtl), np.log([1e9, 1e8]),
                                       kind="full", form="separate", name="Table 5.1 b1", **ACTIVE)
    assert [design.q1, design.q2] == pytest.approx([40.5e8, 3.35e8], rel=1e-4)
    assert design.gains == pytest.approx(law.gains, rel=1e-5)
    assert design.rcp == pytest.approx(float(m.rcp), rel=1e-6)


def test_sweep_matches_single_laws_and_marks_weights_without_minimiser():
    from qsusp.optimal import active_sweep
    from qsusp.optimal import quarter_car_limited_state

    road, band = Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25)
    s = active_sweep(CAR, road, band, [4.05e9], [3.35e8, 3.16e7], kind="limited", form="separate", alpha=0.005,
                     noise_intensity=1.0, gtol=1e-9)
    assert s["ok"].tolist() == [[True, False]]  # (4.05e9, 3.16e7): the gains diverge, no finite optimum
    law = quarter_car_limited_state(CAR, 4.05e9, 3.35e8, "separate", None, 1.0, alpha=0.005, speed=20.0, gtol=1e-9)
    assert s["gains"][0, 0] == pytest.approx(law.gains, rel=1e-6)
    m = evaluate(two_mass(CAR, gains=law.gains), road, band)
    assert s["sws"][0, 0] == pytest.approx(float(m.sws), rel=1e-9)
    assert np.isnan(s["rcp"][0, 1])


@pytest.mark.slow
def test_closest_design_is_flagged_when_targets_are_unreachable():
    # 2.5 cm at 785 N (Table 5.2 row c1) lies beyond every converged limited-state optimum
    design = active_design_for_targets(CAR, Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25), 0.025, 785.0,
                                       np.log([3e9, 1e8]), kind="limited", K0=[-47430, 49386, -739, 9627],
                                       alpha=0.005, closest=True, name="row c1", form="separate",
                                       **ACTIVE)
    assert not design.search.met
    assert np.abs(design.search.residual).max() > 1e-3
