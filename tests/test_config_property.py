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
EXAMPLES = 100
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
    fn_ends = sorted(draw(st.lists(_range("passive", "map_fn_hz", "min"), min_size=2, max_size=2)))
    # half the draws are a car and a road near the thesis's (masses and tyre within 2x, the roughness from a quarter
    # to 1.6 times, one of the envelope's speeds up to the thesis's, the exponent as published, few profiles), so that the "runs" side is drawn often: most of the schema's
    # ranges combine into a car too soft or a road too rough for Table 4.1's working spaces, and such a config is
    # refused before any job (check_runnable); the other half draw every value over the schema's whole range
    near = draw(st.booleans())
    band = draw(raw if not near and draw(st.sampled_from([False, False, False, True])) else aligned)
    thesis_car, thesis_road = BASE["vehicle"], BASE["road"]
    body_mass = (thesis_car["body_mass"] * 10.0 ** draw(st.floats(-0.3, 0.3)) if near
                 else draw(_log_range("vehicle", "body_mass")))
    # the wheel as a share of the body (a little beyond the range the validation accepts, so both sides are drawn)
    wheel_share = draw(st.floats(0.06, 0.5) if near else st.floats(0.04, 0.55))
    vehicle = {"body_mass": body_mass, "wheel_mass": min(500.0, max(5.0, body_mass * wheel_share)),
               "tyre_stiffness": (thesis_car["tyre_stiffness"] * 10.0 ** draw(st.floats(-0.3, 0.3)) if near
                                  else draw(_log_range("vehicle", "tyre_stiffness")))}
    if near:
        roughness = thesis_road["roughness"] * 10.0 ** draw(st.floats(-0.6, 0.2))
        speed = draw(st.sampled_from([v for v in BASE["envelope"]["speeds"] if v <= thesis_road["speed"]]))
        exponent = thesis_road["exponent"]
    else:
        roughness, speed = draw(_log_range("road", "roughness", 1.0e-7)), draw(_log_range("road", "speed", 1.0))
        exponent = draw(_range("road", "exponent"))
    mass_ratios = draw(st.lists(_range("passive", "mass_ratios", "[]"), min_size=2, max_size=2))
    absorber_ratio = draw(_range("passive", "absorber_comparison", "absorber_ratio"))
    change = {
        "vehicle": vehicle,
        "road": {"roughness": roughness, "exponent": exponent,
                 "speed": speed},
        # the road's speed is one of the envelope's (a cross-field rule): otherwise every draw would be refused
        "envelope": {"speeds": sorted({*BASE["envelope"]["speeds"], speed})},
        "band": band,
        "road_profiles": {"n_profiles": draw(st.integers(1, 2 if near else 5)), "duration": draw(st.sampled_from([6.0, 10.0])),
                          "sample_rate": draw(st.sampled_from([128.0, 512.0])),
                          "seed": draw(_range("road_profiles", "seed"))},
        "semiactive": {"transient": 2.0, "history_window": [2.0, 4.0]},
        "passive": {"mass_ratios": mass_ratios,
                    "map_fn_hz": {"min": fn_ends[0], "max": fn_ends[1], "points": draw(st.integers(2, 5))},
                    "map_gammas": draw(st.lists(_range("passive", "map_gammas", "[]"), min_size=1, max_size=3)),
                    "absorber_ratios": [0.0, absorber_ratio, 0.5, 1.0],
                    "absorber_comparison": {"mass_ratio": mass_ratios[1], "absorber_ratio": absorber_ratio,
                                            "sws_cm": draw(_range("passive", "absorber_comparison", "sws_cm")
                                                          if not near and draw(st.booleans())
                                                          else st.sampled_from([1.5, 2.0, 2.5]))}},
    }
    config = merge_configs(BASE, change)
    config["passive"]["mass_ratios"] = mass_ratios
    return config


def run_road_and_passive(config, row):
    """The road and passive scripts' library calls on a validated config (see the module docstring), the root
    searches of Tables 4.1 and 4.2 on the ``row``-th row of each (modulo its length; every row's search is
    bracketed already by the validation's ``check_runnable``, and drawing the row keeps an example's cost small)."""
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
        thesis = thesis.iloc[[row % len(thesis)]]
        fns = [fn_for_sws(car, g, s / 100.0, road, band, fn_range=config["passive"]["fn_bracket_hz"])
               for g, s in zip(thesis["gamma"], thesis["sws_cm"])]
        ks = spring_stiffness(np.asarray(fns), mb)
        evaluate(two_mass(car, ks, damping_coefficient(thesis["gamma"].to_numpy(), ks, mb)), road, band)


@pytest.mark.slow
@settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None, phases=[Phase.generate],
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(configs(), st.integers(0, 99))
def test_a_drawn_config_is_refused_naming_a_key_or_runs_road_and_passive(config, row):
    try:
        checked = validate_config(config, SCHEMA, partial=True)
    except ConfigError as error:
        assert re.match(r"^[a-z_]+(\.|\[|:|$)", error.system), error  # a key of the config is named
        COUNTS["refused"] += 1
        return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # the searches probe unstable corners of their space
        run_road_and_passive(checked, row)
    COUNTS["ran"] += 1


def teardown_module():
    print(f"\nproperty test: {COUNTS['refused']} configs refused, {COUNTS['ran']} ran road and passive")
    # both sides drawn often, or the property says nothing about one of them (a new cross-field rule once made
    # every draw a refusal, and the test passed without running a search)
    if sum(COUNTS.values()) == EXAMPLES:
        assert min(COUNTS.values()) >= EXAMPLES // 5, f"too few configs on one side of the property: {COUNTS}"
