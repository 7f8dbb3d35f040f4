"""Property: a config drawn from the schema's ranges is either refused before any job (a key named) or runs the
road and passive chapters' computations without an error.

The computations are the library calls of ``workflow/scripts/road_profiles.py``, ``passive_map.py`` and
``passive_tables.py`` (the root searches of Tables 4.1 and 4.2), on the drawn config with the map and profile
sizes drawn small. The absorber searches of ``passive_absorber.py`` (Nelder-Mead and SLSQP, seconds per car) are
left out to keep the test within a minute.
"""

import re
import warnings
from pathlib import Path

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, Phase, given, settings, strategies as st  # noqa: E402

from qsusp import Band, QuarterCar, Road, damping_coefficient, evaluate, spring_stiffness, two_mass  # noqa: E402
from qsusp.config import load_schema, load_yaml, merge_configs, validate_config  # noqa: E402
from qsusp.errors import ConfigError  # noqa: E402
from qsusp.io import read_thesis_table  # noqa: E402
from qsusp.road import road_profiles  # noqa: E402
from qsusp.search import fn_for_sws  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = load_schema()
BASE = load_yaml(ROOT / "config.yaml")
THESIS = ROOT / "workflow" / "resources" / "thesis"
EXAMPLES = 200
COUNTS = {"refused": 0, "ran": 0}


def _resolve(schema):
    while "$ref" in schema:
        schema = SCHEMA["definitions"][schema["$ref"].split("/")[-1]]
    return schema


def _range(*path):
    """A strategy of the numbers the schema admits at ``path`` (its bounds, nothing narrower)."""
    node = SCHEMA
    for key in path:
        node = _resolve(node)
        node = node["items"] if key == "[]" else node["properties"][key]
    node = _resolve(node)
    low = node.get("minimum", node.get("exclusiveMinimum"))
    high = node.get("maximum", node.get("exclusiveMaximum"))
    if node["type"] == "integer":
        return st.integers(low, high if high is not None else low + 10 ** 6)
    assert low is not None and high is not None, f"{'.'.join(path)} has no range to draw from"
    return st.floats(low, high, exclude_min="exclusiveMinimum" in node, exclude_max="exclusiveMaximum" in node,
                     allow_nan=False)


def _log_range(*path_and_floor):
    """Numbers within the schema's range at ``path`` spread evenly in their logarithm (from ``floor`` when the
    schema's lower end is open)."""
    *path, floor = path_and_floor if isinstance(path_and_floor[-1], float) else (*path_and_floor, None)
    node = SCHEMA
    for key in path:
        node = _resolve(node)["properties"][key]
    low = floor if floor is not None else node.get("minimum")
    return st.floats(np.log10(low), np.log10(node["maximum"])).map(lambda x: min(node["maximum"], max(low, 10.0 ** x)))


@st.composite
def configs(draw):
    """A variant of the thesis's config: vehicle, road, band, profiles and the passive chapter drawn."""
    # bands on the semi-active record's grid (multiples of 0.25 Hz) three times in four, so most draws reach the
    # searches, else anywhere in the schema's range
    aligned = st.builds(lambda lo, n, k: {"f_min": 0.25 * lo, "f_max": 0.25 * lo + 0.25 * k * n, "df": 0.25 * k},
                        st.integers(1, 8), st.integers(1, 60), st.integers(1, 4))
    raw = st.builds(lambda ends, df: {"f_min": min(ends), "f_max": max(ends), "df": df},
                    st.lists(_range("band", "f_min"), min_size=2, max_size=2), _range("band", "df"))
    band = draw(raw if draw(st.sampled_from([False, False, False, True])) else aligned)
    fn_ends = sorted(draw(st.lists(_range("passive", "map_fn_hz", "min"), min_size=2, max_size=2)))
    body_mass = draw(_log_range("vehicle", "body_mass"))
    # the wheel as a share of the body (a little beyond the range the validation accepts, so both sides are drawn)
    vehicle = {"body_mass": body_mass, "wheel_mass": min(500.0, max(5.0, body_mass * draw(st.floats(0.04, 0.55)))),
               "tyre_stiffness": draw(_log_range("vehicle", "tyre_stiffness"))}
    mass_ratios = draw(st.lists(_range("passive", "mass_ratios", "[]"), min_size=2, max_size=2))
    absorber_ratio = draw(_range("passive", "absorber_comparison", "absorber_ratio"))
    change = {
        "vehicle": vehicle,
        "road": {"roughness": draw(_log_range("road", "roughness", 1.0e-7)), "exponent": draw(_range("road", "exponent")),
                 "speed": draw(_log_range("road", "speed", 1.0))},
        "band": band,
        "road_profiles": {"n_profiles": draw(st.integers(1, 5)), "duration": draw(st.sampled_from([6.0, 10.0])),
                          "sample_rate": draw(st.sampled_from([128.0, 512.0])),
                          "seed": draw(_range("road_profiles", "seed"))},
        "semiactive": {"transient": 2.0, "history_window": [2.0, 4.0]},
        "passive": {"mass_ratios": mass_ratios,
                    "map_fn_hz": {"min": fn_ends[0], "max": fn_ends[1], "points": draw(st.integers(2, 5))},
                    "map_gammas": draw(st.lists(_range("passive", "map_gammas", "[]"), min_size=1, max_size=3)),
                    "absorber_ratios": [0.0, absorber_ratio, 0.5, 1.0],
                    "absorber_comparison": {"mass_ratio": mass_ratios[1], "absorber_ratio": absorber_ratio,
                                            "sws_cm": draw(_range("passive", "absorber_comparison", "sws_cm")
                                                          if draw(st.sampled_from([False, False, False, True]))
                                                          else st.sampled_from([1.5, 2.0, 2.5]))}},
    }
    config = merge_configs(BASE, change)
    config["passive"]["mass_ratios"] = mass_ratios
    return config


def run_road_and_passive(config):
    """The road and passive scripts' library calls on a validated config (see the module docstring)."""
    p = config["road_profiles"]
    road, band = Road(**config["road"]), Band(**config["band"])
    t = np.arange(int(round(p["duration"] * p["sample_rate"]))) / p["sample_rate"]
    profiles = road_profiles(road, band, t, p["n_profiles"], p["seed"])
    assert np.isfinite(profiles).all()
    vc, passive = config["vehicle"], config["passive"]
    mb = vc["body_mass"]
    fn = np.geomspace(passive["map_fn_hz"]["min"], passive["map_fn_hz"]["max"], passive["map_fn_hz"]["points"])
    for table, ratio in zip(("table_4_1", "table_4_2"), passive["mass_ratios"]):
        car = QuarterCar(mb, ratio * mb, vc["tyre_stiffness"], name=f"mw/mb={ratio:g}")
        fn_grid, gamma_grid = np.meshgrid(fn, passive["map_gammas"], indexing="ij")
        ks = spring_stiffness(fn_grid, mb)
        evaluate(two_mass(car, ks, damping_coefficient(gamma_grid, ks, mb)), road, band)
        thesis = read_thesis_table(THESIS / f"{table}.csv")
        fns = [fn_for_sws(car, g, s / 100.0, road, band, fn_range=config["passive"]["fn_bracket_hz"])
               for g, s in zip(thesis["gamma"], thesis["sws_cm"])]
        ks = spring_stiffness(np.asarray(fns), mb)
        evaluate(two_mass(car, ks, damping_coefficient(thesis["gamma"].to_numpy(), ks, mb)), road, band)


@pytest.mark.slow
@settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None, phases=[Phase.generate],
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(configs())
def test_a_drawn_config_is_refused_naming_a_key_or_runs_road_and_passive(config):
    try:
        checked = validate_config(config, SCHEMA, partial=True)
    except ConfigError as error:
        assert re.match(r"^[a-z_]+(\.|\[|:|$)", error.system), error  # a key of the config is named
        COUNTS["refused"] += 1
        return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # the searches probe unstable corners of their space
        run_road_and_passive(checked)
    COUNTS["ran"] += 1


def teardown_module():
    print(f"\nproperty test: {COUNTS['refused']} configs refused, {COUNTS['ran']} ran road and passive")
