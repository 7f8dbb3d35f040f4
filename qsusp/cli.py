"""``qsusp``: the r.m.s. ride comfort, tyre load and working space of a design, from the command line.

Examples
--------
::

    qsusp passive --fn 1.0 1.2 --gamma 0.4
    qsusp passive --ks 9870 --cs 1257 --speed 30 --json
    qsusp active --gains 60526 -53339 1605 -5317 --road-relative
    qsusp semiactive --gains 42714 -44000 1326 -4500 --family limited_state

Passive and active designs are evaluated in the frequency domain by
:func:`qsusp.linear.evaluate`; semi-active designs are simulated over eq 3.3 road
profiles by :func:`qsusp.semiactive.simulate` and analysed spectrally. Vehicle, road
and band default to the thesis's (or come from a workflow ``--config`` file) and can
be changed one by one.
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from . import semiactive as sa
from .errors import QsuspError
from .linear import Band, evaluate
from .models import two_mass
from .road import Road, random_phases, sine_sum_profiles
from .vehicle import QuarterCar, damping_coefficient, natural_frequency, damping_ratio, spring_stiffness

__all__ = ["main", "build_parser", "run"]

#: The thesis's study: the workflow's config.yaml, installed beside this module (the defaults of every option).
THESIS_CONFIG = Path(__file__).with_name("thesis_config.yaml")
#: The config sections the command reads.
SECTIONS = ("vehicle", "road", "band", "road_profiles", "semiactive")


def _thesis_config():
    config = yaml.safe_load(THESIS_CONFIG.read_text())
    return {section: dict(config[section]) for section in SECTIONS}


def _common(parser, thesis):
    v, r, b = thesis["vehicle"], thesis["road"], thesis["band"]
    group = parser.add_argument_group("vehicle, road and band (defaults: the thesis's, or --config)")
    group.add_argument("--config", help="a workflow config.yaml: take vehicle, road, band and profiles from it")
    group.add_argument("--body-mass", type=float, help=f"mb, kg ({v['body_mass']:g})")
    group.add_argument("--wheel-mass", type=float, help=f"mw, kg ({v['wheel_mass']:g})")
    group.add_argument("--tyre-stiffness", type=float, help=f"Kt, N/m ({v['tyre_stiffness']:g})")
    group.add_argument("--roughness", type=float, help=f"road roughness B1 ({r['roughness']:g})")
    group.add_argument("--exponent", type=float, help=f"road spectral exponent n1 ({r['exponent']:g})")
    group.add_argument("--speed", type=float, help=f"vehicle speed U, m/s ({r['speed']:g})")
    group.add_argument("--f-min", type=float, help=f"band: lowest line, Hz ({b['f_min']:g})")
    group.add_argument("--f-max", type=float, help=f"band: highest line, Hz ({b['f_max']:g})")
    group.add_argument("--df", type=float, help=f"band: line spacing, Hz ({b['df']:g})")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def build_parser():
    """The argument parser of the ``qsusp`` command."""
    parser = argparse.ArgumentParser(prog="qsusp", description="RCP (weighted r.m.s. body acceleration, m/s^2), "
                                     "DTL (r.m.s. dynamic tyre load, N) and SWS (r.m.s. working space, cm) of "
                                     "quarter-car suspension designs on a random road.")
    from . import __version__

    thesis = _thesis_config()
    profiles, semiactive = thesis["road_profiles"], thesis["semiactive"]
    parser.add_argument("--version", action="version", version=f"qsusp {__version__}")
    sub = parser.add_subparsers(dest="kind", required=True)

    passive = sub.add_parser("passive", help="spring and damper: --ks/--cs or --fn/--gamma (several values "
                             "broadcast into a table)")
    passive.add_argument("--ks", type=float, nargs="+", help="spring stiffness, N/m")
    passive.add_argument("--cs", type=float, nargs="+", help="damper coefficient, N s/m")
    passive.add_argument("--fn", type=float, nargs="+", help="body natural frequency sqrt(Ks/mb)/2pi, Hz")
    passive.add_argument("--gamma", type=float, nargs="+", help="damping ratio Cs/(2 sqrt(Ks mb))")
    _common(passive, thesis)

    for kind, text in (("active", "actuator law u = k1 s1 + k2 s2 + k3 x1' + k4 x2' (x1 wheel, x2 body), "
                                  "in parallel with an optional spring and damper"),
                       ("semiactive", "semi-active damper delivering the S.A.F. of an active law when it can "
                                      "(eq 6.2-6.4), simulated over road profiles")):
        p = sub.add_parser(kind, help=text)
        p.add_argument("--gains", type=float, nargs=4, action="append", required=True,
                       metavar=("K1", "K2", "K3", "K4"), help="N/m, N/m, N s/m, N s/m; repeat for several laws")
        _common(p, thesis)
    active = sub.choices["active"]
    active.add_argument("--road-relative", action="store_true",
                        help="s1, s2 = x1 - x0, x2 - x0 (full-state law of section 2.3.1); default x1, x2")
    active.add_argument("--ks", type=float, default=0.0, help="passive spring in parallel, N/m (0)")
    active.add_argument("--cs", type=float, default=0.0, help="passive damper in parallel, N s/m (0)")
    semi = sub.choices["semiactive"]
    semi.add_argument("--family", required=True, choices=sa.FAMILIES,
                      help="full_state: eq 6.2 (Table 6.1); limited_state: eq 6.3 (Table 6.2); "
                           "limited_state_damper: eq 6.4 (Table 6.3)")
    semi.add_argument("--lag", choices=sa.LAGS, help=f"where the switching lag sits ({semiactive['lag']})")
    semi.add_argument("--profiles", type=int, help=f"number of road profiles averaged ({profiles['n_profiles']})")
    semi.add_argument("--seed", type=int, help=f"phase seed of the road profiles ({profiles['seed']})")
    return parser


def _settings(args):
    """Vehicle, road, band, profile and semi-active settings: the thesis's config < config file < options."""
    settings = _thesis_config()
    given = yaml.safe_load(Path(args.config).read_text()) if args.config else {}
    for section in SECTIONS:  # a variant file only needs the keys it changes, as for the workflow
        settings[section].update(given.get(section) or {})
    vehicle, road, band = settings["vehicle"], settings["road"], settings["band"]
    profiles, semi = settings["road_profiles"], settings["semiactive"]
    for target, key, option in ((vehicle, "body_mass", "body_mass"), (vehicle, "wheel_mass", "wheel_mass"),
                                (vehicle, "tyre_stiffness", "tyre_stiffness"), (road, "roughness", "roughness"),
                                (road, "exponent", "exponent"), (road, "speed", "speed"),
                                (band, "f_min", "f_min"), (band, "f_max", "f_max"), (band, "df", "df")):
        if getattr(args, option) is not None:
            target[key] = getattr(args, option)
    if getattr(args, "profiles", None) is not None:
        profiles["n_profiles"] = args.profiles
    if getattr(args, "seed", None) is not None:
        profiles["seed"] = args.seed
    if getattr(args, "lag", None) is not None:
        semi["lag"] = args.lag
    road = Road(road["roughness"], road["exponent"], road["speed"])
    return QuarterCar(**vehicle), road, Band(band["f_min"], band["f_max"], band["df"]), profiles, semi


def _passive_design(args, vehicle):
    given = {k for k in ("ks", "cs", "fn", "gamma") if getattr(args, k) is not None}
    if given == {"ks", "cs"}:
        ks, cs = np.broadcast_arrays(np.asarray(args.ks), np.asarray(args.cs))
        fn, gamma = natural_frequency(ks, vehicle.body_mass), damping_ratio(cs, ks, vehicle.body_mass)
    elif given == {"fn", "gamma"}:
        fn, gamma = np.broadcast_arrays(np.asarray(args.fn), np.asarray(args.gamma))
        ks = spring_stiffness(fn, vehicle.body_mass)
        cs = damping_coefficient(gamma, ks, vehicle.body_mass)
    else:
        raise SystemExit("qsusp passive: give either --ks and --cs, or --fn and --gamma")
    return pd.DataFrame({"ks": np.ravel(ks), "cs": np.ravel(cs), "fn_hz": np.ravel(fn), "gamma": np.ravel(gamma)})


def run(args):
    """Evaluate the designs of parsed arguments.

    Returns
    -------
    DataFrame
        One row per design: its parameters, then ``rcp`` (m/s^2), ``dtl_n`` (N) and ``sws_cm`` (cm)
        (semi-active designs also ``off_fraction``, the share of time the damper is off).

    Raises
    ------
    QsuspError
        For an unstable passive or active design (naming it) and the like.
    """
    vehicle, road, band, profiles, semi = _settings(args)
    if args.kind == "passive":
        frame = _passive_design(args, vehicle)
        metrics = evaluate(two_mass(vehicle, frame["ks"].to_numpy(), frame["cs"].to_numpy(), name="passive design"),
                           road, band)
    else:
        gains = np.asarray(args.gains, dtype=float)
        frame = pd.DataFrame(gains, columns=["k1", "k2", "k3", "k4"])
        if args.kind == "active":
            frame.insert(0, "cs", args.cs)
            frame.insert(0, "ks", args.ks)
            model = two_mass(vehicle, args.ks, args.cs, gains=gains, road_relative=args.road_relative,
                             name="active law" + (" (road-relative)" if args.road_relative else ""))
            metrics = evaluate(model, road, band)
        else:
            law = sa.semiactive_law(gains, args.family, name=f"semi-active {args.family} law")
            f = band.frequencies
            t = np.arange(int(round(profiles["duration"] * profiles["sample_rate"]))) / profiles["sample_rate"]
            phases = random_phases(int(profiles["n_profiles"]), f.size, profiles["seed"])
            y = sine_sum_profiles(t, f, road.psd(f), band.df, phases)
            result = sa.simulate(vehicle, law, y, profiles["sample_rate"], lag=semi["lag"],
                                 time_constant=semi["time_constant"], substeps=semi["substeps"],
                                 transient=semi["transient"], band=band)
            metrics = result.metrics
            frame.insert(0, "family", args.family)
            frame["off_fraction"] = result.off_fraction
    frame.insert(0, "system", [f"{args.kind} {i + 1}" for i in range(len(frame))])
    return frame.assign(rcp=np.ravel(metrics.rcp), dtl_n=np.ravel(metrics.dtl), sws_cm=np.ravel(metrics.sws_cm))


def main(argv=None):
    """Entry point of the ``qsusp`` console script; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        frame = run(args)
    except (QsuspError, ValueError) as error:
        print(f"qsusp {args.kind}: {error}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(frame.to_dict(orient="records"), indent=2))
    else:
        print(frame.to_string(index=False, float_format=lambda v: f"{v:.5g}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
