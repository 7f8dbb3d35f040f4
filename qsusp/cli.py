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
import yaml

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


class _SemiactiveNames:
    """A name list of :mod:`qsusp.semiactive` (its numba kernels are imported only when a semi-active option
    is parsed or its help shown, so passive and active evaluations start fast)."""

    def __init__(self, attribute):
        self.attribute = attribute

    def _values(self):
        from . import semiactive

        return getattr(semiactive, self.attribute)

    def __contains__(self, value):
        return value in self._values()

    def __iter__(self):
        return iter(self._values())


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
    semi.add_argument("--family", required=True, choices=_SemiactiveNames("FAMILIES"), metavar="FAMILY",
                      help="full_state: eq 6.2 (Table 6.1); limited_state: eq 6.3 (Table 6.2); "
                           "limited_state_damper: eq 6.4 (Table 6.3)")
    semi.add_argument("--lag", choices=_SemiactiveNames("LAGS"), metavar="LAG",
                      help=f"where the switching lag sits: %(choices)s ({semiactive['lag']})")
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
    return {"ks": np.ravel(ks), "cs": np.ravel(cs), "fn_hz": np.ravel(fn), "gamma": np.ravel(gamma)}


def _columns(args):
    """The result columns (name -> array or list, in print order) of the designs of parsed arguments."""
    vehicle, road, band, profiles, semi = _settings(args)
    if args.kind == "passive":
        columns = _passive_design(args, vehicle)
        metrics = evaluate(two_mass(vehicle, columns["ks"], columns["cs"], name="passive design"), road, band)
    else:
        gains = np.asarray(args.gains, dtype=float)
        laws = {f"k{i + 1}": gains[:, i] for i in range(4)}
        n = len(gains)
        if args.kind == "active":
            columns = {"ks": np.full(n, float(args.ks)), "cs": np.full(n, float(args.cs)), **laws}
            model = two_mass(vehicle, args.ks, args.cs, gains=gains, road_relative=args.road_relative,
                             name="active law" + (" (road-relative)" if args.road_relative else ""))
            metrics = evaluate(model, road, band)
        else:
            from . import semiactive as sa

            law = sa.semiactive_law(gains, args.family, name=f"semi-active {args.family} law")
            f = band.frequencies
            t = np.arange(int(round(profiles["duration"] * profiles["sample_rate"]))) / profiles["sample_rate"]
            phases = random_phases(int(profiles["n_profiles"]), f.size, profiles["seed"])
            y = sine_sum_profiles(t, f, road.psd(f), band.df, phases)
            result = sa.simulate(vehicle, law, y, profiles["sample_rate"], lag=semi["lag"],
                                 time_constant=semi["time_constant"], substeps=semi["substeps"],
                                 transient=semi["transient"], band=band)
            metrics = result.metrics
            columns = {"family": [args.family] * n, **laws, "off_fraction": np.ravel(result.off_fraction)}
    n = len(next(iter(columns.values())))
    return {"system": [f"{args.kind} {i + 1}" for i in range(n)], **columns, "rcp": np.ravel(metrics.rcp),
            "dtl_n": np.ravel(metrics.dtl), "sws_cm": np.ravel(metrics.sws_cm)}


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
    import pandas as pd

    return pd.DataFrame(_columns(args))


def _cell(value):
    return f"{value:.5g}" if isinstance(value, float) else str(value)


def _table(columns):
    """The columns as a plain-text table, laid out as pandas' ``to_string(index=False)`` does: right-aligned, one
    space apart, floats to 5 significant digits, a number column at least one wider than its name."""
    cells = {name: [_cell(v.item() if hasattr(v, "item") else v) for v in values] for name, values in columns.items()}
    widths = {name: max([len(name) + (not isinstance(columns[name], list)), *map(len, texts)])
              for name, texts in cells.items()}
    lines = [" ".join(name.rjust(widths[name]) for name in cells)]
    lines += [" ".join(cells[name][i].rjust(widths[name]) for name in cells)
              for i in range(len(next(iter(cells.values()))))]
    return "\n".join(lines)


def _records(columns):
    names = list(columns)
    return [{name: (v.item() if hasattr(v, "item") else v) for name, v in zip(names, row)}
            for row in zip(*columns.values())]


def main(argv=None):
    """Entry point of the ``qsusp`` console script; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        columns = _columns(args)
    except (QsuspError, ValueError) as error:
        print(f"qsusp {args.kind}: {error}", file=sys.stderr)
        return 2
    print(json.dumps(_records(columns), indent=2) if args.json else _table(columns))
    return 0


if __name__ == "__main__":
    sys.exit(main())
