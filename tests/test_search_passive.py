import numpy as np
import pandas as pd
import pytest

from qsusp import Band, InfeasibleDesignError, QuarterCar, Road, damping_coefficient, evaluate, spring_stiffness, two_mass
from qsusp.search import cs_for_sws, fn_for_sws, optimal_absorber, solve_scalar

ROAD, BAND = Road(3.14e-6, 2.5, 20.0), Band(0.25, 15.0, 0.25)
MB = 250.0
FN_BRACKET = (0.05, 10.0)  # the config's passive.fn_bracket_hz
# Table 4.2 c1's printed fn gives 2.487 cm, not 2.5 cm (an erratum of the report): checked forward instead.
PRINTED_AT_OTHER_SWS = {("table_4_2", "c", 1)}


def car(ratio):
    return QuarterCar(MB, ratio * MB, 120000.0)


@pytest.mark.parametrize("table, ratio", [("table_4_1", 0.2), ("table_4_2", 0.125)])
def test_tables_4_1_and_4_2_within_one_percent(thesis_dir, table, ratio):
    thesis = pd.read_csv(thesis_dir / f"{table}.csv", comment="#")
    for row in thesis.itertuples():
        if (table, row.group, row.no) in PRINTED_AT_OTHER_SWS:
            continue
        fn = fn_for_sws(car(ratio), row.gamma, row.sws_cm / 100, ROAD, BAND, fn_range=FN_BRACKET)
        ks = spring_stiffness(fn, MB)
        m = evaluate(two_mass(car(ratio), ks, damping_coefficient(row.gamma, ks, MB)), ROAD, BAND)
        assert m.sws_cm == pytest.approx(row.sws_cm, rel=1e-6)
        assert fn == pytest.approx(row.fn_hz, rel=0.01), (table, row.group, row.no)
        assert m.rcp == pytest.approx(row.rcp, rel=0.01), (table, row.group, row.no)
        assert m.dtl == pytest.approx(row.dtl_n, rel=0.01), (table, row.group, row.no)


def test_table_4_2_c1_forward_from_its_printed_fn(thesis_dir):
    row = pd.read_csv(thesis_dir / "table_4_2.csv", comment="#").query("group == 'c' and no == 1").iloc[0]
    ks = spring_stiffness(row.fn_hz, MB)
    m = evaluate(two_mass(car(0.125), ks, damping_coefficient(row.gamma, ks, MB)), ROAD, BAND)
    assert m.rcp == pytest.approx(row.rcp, rel=0.005)
    assert m.dtl == pytest.approx(row.dtl_n, rel=0.005)
    assert m.sws_cm == pytest.approx(2.487, abs=0.002)  # not the 2.5 cm the row is listed under


def test_cs_for_sws_meets_target():
    cs = cs_for_sws(car(0.2), 16000.0, 0.02, ROAD, BAND, cs_range=(10.0, 1e5))
    assert evaluate(two_mass(car(0.2), 16000.0, cs), ROAD, BAND).sws == pytest.approx(0.02, rel=1e-8)


def test_unreachable_target_is_infeasible_and_named():
    with pytest.raises(InfeasibleDesignError, match="gamma=0.4"):
        fn_for_sws(car(0.2), 0.4, 1.0, ROAD, BAND, fn_range=(0.5, 3.0))
    with pytest.raises(InfeasibleDesignError, match="demo"):
        solve_scalar(lambda x: 1.0 + x**2, -1.0, 1.0, name="demo")


def test_least_dtl_absorber_is_a_minimum_and_gives_the_published_gains():
    vehicle = car(0.125)
    design = optimal_absorber(vehicle, 0.2 * vehicle.wheel_mass, ROAD, BAND, start=(5000, 1200, 7000, 70))
    assert design.converged
    # any 2 % step in any parameter raises the DTL (a local minimum)
    from qsusp.models import three_mass
    base = np.array([design.ks, design.cs, design.ka, design.ca])
    for i in range(4):
        for step in (0.98, 1.02):
            p = base.copy()
            p[i] *= step
            assert evaluate(three_mass(vehicle, *p[:2], design.absorber_mass, *p[2:]), ROAD, BAND).dtl > design.dtl
    # against system (3) of Table 4.2 (2.5 cm): the thesis reports 9 % comfort and 4 % tyre-load gains
    fn = fn_for_sws(vehicle, 0.4, 0.025, ROAD, BAND, fn_range=FN_BRACKET)
    ks = spring_stiffness(fn, MB)
    two = evaluate(two_mass(vehicle, ks, damping_coefficient(0.4, ks, MB)), ROAD, BAND)
    assert 100 * (two.rcp - design.rcp) / design.rcp == pytest.approx(9.0, abs=1.0)
    assert 100 * (two.dtl - design.dtl) / design.dtl == pytest.approx(4.0, abs=1.0)
    assert 100 * design.sws == pytest.approx(2.5, abs=0.05)


def test_constrained_absorber_meets_its_working_space():
    vehicle = car(0.125)
    design = optimal_absorber(vehicle, 6.25, ROAD, BAND, start=(5000, 1200, 7000, 70), sws_target=0.025)
    assert design.sws == pytest.approx(0.025, rel=1e-6)


def test_two_mass_optimum_when_absorber_is_zero():
    design = optimal_absorber(car(0.125), 0.0, ROAD, BAND, start=(5000, 1200, 0, 0))
    assert design.ka == 0.0 and design.converged
    for ks, cs in ((design.ks * 1.03, design.cs), (design.ks, design.cs * 1.03)):
        assert evaluate(two_mass(car(0.125), ks, cs), ROAD, BAND).dtl > design.dtl
