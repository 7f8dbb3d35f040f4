"""The system-type registry (qsusp.systems): the thesis's types through it are the chapters' own models and labels."""

import numpy as np
import pandas as pd
import pytest

from qsusp import Band, QuarterCar, Road, damping_coefficient, evaluate, spring_stiffness, two_mass
from qsusp.systems import (SYSTEM_TYPES, THESIS_TYPES, bounds_for, build_model, fixed_designs, get_system,
                           structure, table_labels)

ROAD = Road(roughness=3.14e-6, exponent=2.5, speed=20.0)
BAND = Band(0.25, 15.0, 0.25)


def test_chapter_8_labels_come_from_the_registry_unchanged():
    from qsusp.compare import SYSTEM_TABLES

    assert SYSTEM_TABLES == {
        "table_4_1": "passive, mw/mb = 0.2", "table_4_2": "passive, mw/mb = 0.125",
        "table_5_1": "active, full state", "table_5_2": "active, limited state",
        "table_6_1": "semi-active, full state", "table_6_2": "semi-active, limited state",
        "table_6_3": "semi-active, limited state + damper", "table_7_1": "slow-active (4 Hz)"}
    assert list(SYSTEM_TABLES) == [get_system(t).table for t in THESIS_TYPES]
    assert list(table_labels(THESIS_TYPES).values()) == [get_system(t).label for t in THESIS_TYPES]


def test_table_4_1_through_the_registry_is_bit_identical(thesis_dir):
    thesis = pd.read_csv(thesis_dir / "table_4_1.csv", comment="#")
    car = QuarterCar(250.0, 50.0, 120000.0, name="mw/mb=0.2")
    ks = spring_stiffness(thesis["fn_hz"].to_numpy(), 250.0)
    cs = damping_coefficient(thesis["gamma"].to_numpy(), ks, 250.0)
    direct = evaluate(two_mass(car, ks, cs, name=car.name), ROAD, BAND)
    registry = evaluate(build_model("passive", car, ks=ks, cs=cs), ROAD, BAND)
    for a, b in zip((direct.rcp, direct.dtl, direct.sws), (registry.rcp, registry.dtl, registry.sws)):
        assert np.array_equal(a, b)
    # the inerter chapter's conventional layout is the same model
    inerter = evaluate(build_model("inerter_parallel", car, ks=ks, cs=cs, b_kg=0.0), ROAD, BAND)
    assert inerter.rcp == pytest.approx(direct.rcp, rel=1e-12)


def test_every_linear_type_builds_a_batch_and_a_search_structure():
    car = QuarterCar(250.0, 50.0, 120000.0)
    values = {"ks": [1.0e4, 2.0e4], "cs": [1.0e3, 1.5e3], "b_kg": [20.0, 50.0], "k2": [5.0e4, 1.0e5],
              "k1": [30118.0, 24205.0], "k3": [1205.0, 1280.0], "k4": [-3170.0, -1505.0],
              "q1": [4.05e9, 4.05e9], "q2": [3.35e8, 3.35e8], "preview_s": [0.0, 0.1]}
    for name, t in SYSTEM_TYPES.items():
        if t.build is None:
            with pytest.raises(ValueError, match="no registered linear model"):
                build_model(name, car)
            continue
        params = {p: np.array(values[p]) for p in t.parameter_names}
        if name == "active_full" or name == "active_limited":
            params["k2"] = np.array([-18303.0, -3873.0])
        model = build_model(name, car, **params)
        assert model.batch_shape == (2,)
        m = evaluate(model, ROAD, BAND)
        assert np.all(np.isfinite(m.rcp))
    config = {"inerter": {"bounds": {"ks": {"min": 5e3, "max": 1e5}, "cs": {"min": 1e2, "max": 1e4},
                                     "b_kg": {"min": 0.01, "max": 300.0}, "k2": {"min": 1e3, "max": 5e5}}}}
    b = bounds_for("inerter_damper_series_k2b", config)
    assert b.names == ("ks", "cs", "b_kg", "k2") and b.upper[2] == 300.0
    X = np.array([[1.0e4, 1.0e3, 50.0, 1.0e5]])
    m = structure("inerter_damper_series_k2b", car, ROAD, BAND)(X)
    assert m.rcp.shape == (1,) and np.isfinite(m.rcp[0])
    with pytest.raises(ValueError, match="unknown system type"):
        get_system("hydropneumatic")


def test_fixed_designs_read_a_types_rows():
    frame = pd.DataFrame({"layout": ["conventional", "parallel", "parallel"], "group": ["c", "c", "c"],
                          "no": [0, 0, 2], "ks": [5e3, 6e3, 7e3], "cs": [1e3, 1.1e3, 1.2e3],
                          "b_kg": [np.nan, 20.0, 30.0], "k2": [np.nan] * 3, "targets_met": [True, True, False]})
    designs = fixed_designs("inerter_parallel", frame)
    assert designs == [("inerter strut ks || cs || b (c)0", {"ks": 6e3, "cs": 1.1e3, "b_kg": 20.0})]
    assert fixed_designs("inerter_parallel", frame, rows=[("c", 2)]) == []
