"""``qsusp``: the r.m.s. ride comfort, tyre load and working space of a design, from the command line.

Examples
--------
::

    qsusp passive --fn 1.0 1.2 --gamma 0.4
    qsusp passive --ks 9870 --cs 1257 --speed 30 --json
    qsusp active --gains 60526 -53339 1605 -5317 --road-relative
    qsusp semiactive --gains 42714 -44000 1326 -4500 --family limited_state

    qsusp check config.yaml my_car.yaml

Passive and active designs are evaluated in the frequency domain by
:func:`qsusp.linear.evaluate`; semi-active designs are simulated over eq 3.3 road
profiles by :func:`qsusp.semiactive.simulate` and analysed spectrally. Vehicle, road
and band default to the thesis's (or come from a workflow ``--config`` file) and can
be changed one by one. ``--config`` files and options go through the workflow's own
validation (:func:`qsusp.config.validate_config`). Large batches are evaluated in chunks.

Exit status: 0 success; 2 bad input (usage, a non-physical, non-finite or overflowing
value, a bad config file, too much work), one line on stderr naming the option or key;
3 an unstable design (an eigenvalue whose real part exceeds
:data:`qsusp.linear.STABILITY_TOLERANCE` times its magnitude: an undamped design is not
called unstable for rounding noise) or a diverging simulation (naming the step and time);
4 the output could not be written (standard output closed, a broken pipe such as
``| head -c 1``, a full disk), one line on stderr.
"""

from __future__ import annotations

import argparse
import errno
from importlib import resources
import json
import math
import os
import sys
from collections.abc import Sequence

import numpy as np

from .config import load_yaml, merge_configs, validate_config, work_size
from .errors import ConfigError, QsuspError, UnstableSystemError
from .linear import Band, evaluate
from .models import two_mass
from .road import Road, road_profiles
from .vehicle import QuarterCar, damping_coefficient, natural_frequency, damping_ratio, spring_stiffness

__all__ = ["main", "build_parser", "run", "check", "EXIT_BAD_INPUT", "EXIT_UNSTABLE", "EXIT_OUTPUT"]

#: The thesis's study: the workflow's config.yaml, installed beside this module (the defaults of every option).
THESIS_CONFIG = resources.files(__package__) / "thesis_config.yaml"  # package data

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

#: Exit status of bad input (usage, non-physical values, bad config), of an unstable or diverging design, and of
#: output that could not be written (closed stdout, broken pipe, full disk).
EXIT_BAD_INPUT, EXIT_UNSTABLE, EXIT_OUTPUT = 2, 3, 4

#: Largest rate (stiffness or gain per kg, 1/s^2; damping per kg, 1/s, squared) a design may put into the state
#: matrix: natural frequencies up to 1e6 rad/s. Beyond it the eigenvalues and responses are lost to overflow and
#: rounding, so such a value is bad input, not an unstable design.
MAX_RATE = 1.0e12

#: Designs x analysis lines evaluated per call (about 60 MB); larger batches are evaluated in chunks.
CHUNK_ELEMENTS = 100_000

#: Semi-active laws simulated per call (the simulator bounds its own integration memory).
CHUNK_LAWS = 1024

# option -> config key it sets
_OPTIONS = {"body_mass": ("vehicle", "body_mass"), "wheel_mass": ("vehicle", "wheel_mass"),
            "tyre_stiffness": ("vehicle", "tyre_stiffness"), "roughness": ("road", "roughness"),
            "exponent": ("road", "exponent"), "speed": ("road", "speed"), "f_min": ("band", "f_min"),
            "f_max": ("band", "f_max"), "df": ("band", "df"), "profiles": ("road_profiles", "n_profiles"),
            "seed": ("road_profiles", "seed"), "lag": ("semiactive", "lag")}


def _common(parser):
    group = parser.add_argument_group("vehicle, road and band (defaults: the thesis's, or --config)")
    group.add_argument("--config", help="a workflow config.yaml: take vehicle, road, band and profiles from it")
    group.add_argument("--body-mass", type=float, help="mb, kg (250)")
    group.add_argument("--wheel-mass", type=float, help="mw, kg (50)")
    group.add_argument("--tyre-stiffness", type=float, help="Kt, N/m (120000)")
    group.add_argument("--roughness", type=float, help="road roughness B1 (3.14e-6)")
    group.add_argument("--exponent", type=float, help="road spectral exponent n1 (2.5)")
    group.add_argument("--speed", type=float, help="vehicle speed U, m/s (20)")
    group.add_argument("--f-min", type=float, help="band: lowest line, Hz (0.25)")
    group.add_argument("--f-max", type=float, help="band: highest line, Hz (15)")
    group.add_argument("--df", type=float, help="band: line spacing, Hz (0.25)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``qsusp`` command."""
    parser = argparse.ArgumentParser(prog="qsusp", description="RCP (weighted r.m.s. body acceleration, m/s^2), "
                                     "DTL (r.m.s. dynamic tyre load, N) and SWS (r.m.s. working space, cm) of "
                                     "quarter-car suspension designs on a random road.")
    from . import __version__

    parser.add_argument("--version", action="version", version=f"qsusp {__version__}")
    sub = parser.add_subparsers(dest="kind", required=True)

    passive = sub.add_parser("passive", help="spring and damper: --ks/--cs or --fn/--gamma (several values "
                             "broadcast into a table)")
    passive.add_argument("--ks", type=float, nargs="+", help="spring stiffness, N/m")
    passive.add_argument("--cs", type=float, nargs="+", help="damper coefficient, N s/m")
    passive.add_argument("--fn", type=float, nargs="+", help="body natural frequency sqrt(Ks/mb)/2pi, Hz")
    passive.add_argument("--gamma", type=float, nargs="+", help="damping ratio Cs/(2 sqrt(Ks mb))")
    _common(passive)

    for kind, text in (("active", "actuator law u = k1 s1 + k2 s2 + k3 x1' + k4 x2' (x1 wheel, x2 body), "
                                  "in parallel with an optional spring and damper"),
                       ("semiactive", "semi-active damper delivering the S.A.F. of an active law when it can "
                                      "(eq 6.2-6.4), simulated over road profiles")):
        p = sub.add_parser(kind, help=text)
        p.add_argument("--gains", type=float, nargs=4, action="append", required=True,
                       metavar=("K1", "K2", "K3", "K4"), help="N/m, N/m, N s/m, N s/m; repeat for several laws")
        _common(p)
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
                      help="where the switching lag sits: %(choices)s (the config's, or the thesis's)")
    semi.add_argument("--profiles", type=int, help="number of road profiles averaged (5)")
    semi.add_argument("--seed", type=int, help="phase seed of the road profiles (19880601)")

    check = sub.add_parser("check", help="validate workflow config files merged in order, as snakemake "
                           "--configfile merges them (for example: config.yaml my_car.yaml), before running")
    check.add_argument("configs", nargs="+", help="YAML config files")
    return parser


#: The sections a passive or active evaluation reads (the profiles and the simulator's settings, and so their
#: cross-field rules such as the band on the semi-active record's grid, concern semi-active designs only).
FREQUENCY_DOMAIN_SECTIONS = ("vehicle", "road", "band")


def _defaults(kind="semiactive"):
    """The sections a kind of evaluation reads, from the thesis's config (no value is copied here)."""
    config = load_yaml(THESIS_CONFIG)
    sections = SECTIONS if kind == "semiactive" else FREQUENCY_DOMAIN_SECTIONS
    return {section: dict(config[section]) for section in sections}


def _settings(args):
    """Vehicle, road, band, profile and semi-active settings: defaults < config file < options, validated.

    Raises
    ------
    ConfigError
        Naming the config file and key, or the option, and the reason.
    """
    config = {}
    if args.config:
        config = load_yaml(args.config)
        try:  # the whole file, as the workflow would validate it
            config = validate_config(merge_configs(_defaults(), config), partial=True)
        except ConfigError as error:
            raise ConfigError(f"{args.config}: {error.system}", error.reason) from None
        wanted = _defaults(args.kind)
        config = {section: values for section, values in config.items() if section in wanted}
    options = {}
    for option, (section, key) in _OPTIONS.items():
        value = getattr(args, option, None)
        if value is not None:
            options.setdefault(section, {})[key] = value
    try:
        merged = validate_config(merge_configs(_defaults(args.kind), config, options), partial=True)
    except ConfigError as error:
        names = {f"{section}.{key}": "--" + option.replace("_", "-") for option, (section, key) in _OPTIONS.items()
                 if getattr(args, option, None) is not None}
        raise ConfigError(names.get(error.system, error.system), error.reason) from None
    return (QuarterCar(**merged["vehicle"]), Road(**merged["road"]), Band(**merged["band"]),
            merged.get("road_profiles"), merged.get("semiactive"))


def _require(name, values, *, positive=True, allow_zero=False):
    """Refuse design values that are non-finite, or not positive (``allow_zero``: negative)."""
    for value in map(float, np.ravel(np.asarray(values, dtype=float))):
        if not math.isfinite(value):
            raise ConfigError(name, f"must be a finite number, got {value!r}")
        if positive and (value < 0 or (value == 0 and not allow_zero)):
            raise ConfigError(name, f"must be {'non-negative' if allow_zero else 'positive'}, got {value!r}")


def _require_evaluable(name, values, vehicle, unit, per=1):
    """Refuse design values too large to evaluate (:data:`MAX_RATE`); ``per`` 2 for damping-like values."""
    values = np.abs(np.ravel(np.asarray(values, dtype=float)))
    if not np.isfinite(values).all():
        raise ConfigError(name, f"gives a non-finite {unit} (overflow): {float(values[~np.isfinite(values)][0])!r}")
    rate = (values / vehicle.wheel_mass) ** (2 / per) if per == 2 else values / vehicle.wheel_mass
    if values.size and rate.max() > MAX_RATE:
        worst = float(values[np.argmax(rate)])
        raise ConfigError(name, f"gives a {unit} of {worst:.4g}, too large to evaluate on this car (over "
                                f"{MAX_RATE:g} 1/s^2 per kg of the wheel, natural frequencies above 1e6 rad/s)")


def _chunks(n, size):
    return [slice(i, min(n, i + size)) for i in range(0, n, max(1, size))]


def _evaluate_chunked(make_model, n, road, band):
    """Metrics of n designs, evaluated CHUNK_ELEMENTS design-lines at a time; ``make_model(rows)`` builds a batch."""
    parts = [evaluate(make_model(rows), road, band) for rows in _chunks(n, CHUNK_ELEMENTS // band.frequencies.size)]
    return tuple(np.concatenate([np.ravel(getattr(m, k)) for m in parts]) for k in ("rcp", "dtl", "sws_cm"))


def _passive_design(args, vehicle):
    with np.errstate(over="ignore", invalid="ignore"):  # an overflowing value is refused by name below
        return _passive_design_values(args, vehicle)


def _passive_design_values(args, vehicle):
    given = {k for k in ("ks", "cs", "fn", "gamma") if getattr(args, k) is not None}
    if given == {"ks", "cs"}:
        _require("--ks", args.ks)
        _require("--cs", args.cs, allow_zero=True)
        ks, cs = np.broadcast_arrays(np.asarray(args.ks), np.asarray(args.cs))
        fn, gamma = natural_frequency(ks, vehicle.body_mass), damping_ratio(cs, ks, vehicle.body_mass)
    elif given == {"fn", "gamma"}:
        _require("--fn", args.fn)
        _require("--gamma", args.gamma, allow_zero=True)
        fn, gamma = np.broadcast_arrays(np.asarray(args.fn), np.asarray(args.gamma))
        ks = spring_stiffness(fn, vehicle.body_mass)
        cs = damping_coefficient(gamma, ks, vehicle.body_mass)
    else:
        raise ConfigError("design", "give either --ks and --cs, or --fn and --gamma")
    ks, cs = np.asarray(ks, dtype=float), np.asarray(cs, dtype=float)
    spring, damper = ("--ks", "--cs") if given == {"ks", "cs"} else ("--fn", "--gamma")
    _require_evaluable(spring, ks, vehicle, "spring stiffness (N/m)")
    _require_evaluable(damper if given == {"ks", "cs"} else "--fn and --gamma", cs, vehicle,
                       "damper coefficient (N s/m)", per=2)
    return {"ks": np.ravel(ks), "cs": np.ravel(cs), "fn_hz": np.ravel(fn), "gamma": np.ravel(gamma)}


def _simulate_chunked(vehicle, gains, family, road, band, profiles, semi):
    t = np.arange(int(round(profiles["duration"] * profiles["sample_rate"]))) / profiles["sample_rate"]
    y = road_profiles(road, band, t, int(profiles["n_profiles"]), profiles["seed"])
    from . import semiactive as sa

    parts = []
    for rows in _chunks(len(gains), CHUNK_LAWS):
        law = sa.semiactive_law(gains[rows], family, name=f"semi-active {family} law")
        result = sa.simulate(vehicle, law, y, profiles["sample_rate"], **sa.simulation_settings(semi, band))
        parts.append(result)
    metrics = tuple(np.concatenate([getattr(r.metrics, k) for r in parts]) for k in ("rcp", "dtl", "sws_cm"))
    return metrics, np.concatenate([r.off_fraction for r in parts])


def run(args: argparse.Namespace) -> dict[str, np.ndarray | list]:
    """Evaluate the designs of parsed arguments.

    Parameters
    ----------
    args : argparse.Namespace
        The options of one design command (``passive``, ``active`` or ``semiactive``), as
        :func:`build_parser` parses them.

    Returns
    -------
    dict
        Column name -> one value per design, in order: its parameters, then ``rcp`` (m/s^2), ``dtl_n`` (N) and
        ``sws_cm`` (cm) (semi-active designs also ``off_fraction``, the share of time the damper is off).

    Raises
    ------
    ConfigError
        For a bad config file or option, a non-physical or non-finite value, or too much work.
    UnstableSystemError
        For an unstable passive or active design (naming its eigenvalue) or a diverging
        semi-active simulation (:class:`qsusp.errors.SimulationDivergedError`).
    """
    vehicle, road, band, profiles, semi = _settings(args)
    if args.kind == "passive":
        columns = _passive_design(args, vehicle)
        ks, cs = columns["ks"], columns["cs"]
        n = len(ks)
        metrics = _evaluate_chunked(lambda rows: two_mass(vehicle, ks[rows], cs[rows], name="passive design"),
                                    n, road, band)
    else:
        gains = np.asarray(args.gains, dtype=float)
        _require("--gains", gains, positive=False)
        _require_evaluable("--gains", gains[:, :2], vehicle, "displacement gain (N/m)")
        _require_evaluable("--gains", gains[:, 2:], vehicle, "velocity gain (N s/m)", per=2)
        n = len(gains)
        columns = {name: gains[:, i] for i, name in enumerate(("k1", "k2", "k3", "k4"))}
        if args.kind == "active":
            _require("--ks", args.ks, allow_zero=True)
            _require("--cs", args.cs, allow_zero=True)
            _require_evaluable("--ks", args.ks, vehicle, "spring stiffness (N/m)")
            _require_evaluable("--cs", args.cs, vehicle, "damper coefficient (N s/m)", per=2)
            columns = {"ks": np.full(n, float(args.ks)), "cs": np.full(n, float(args.cs)), **columns}
            name = "active law" + (" (road-relative)" if args.road_relative else "")
            metrics = _evaluate_chunked(lambda rows: two_mass(vehicle, args.ks, args.cs, gains=gains[rows],
                                                              road_relative=args.road_relative, name=name),
                                        n, road, band)
        else:
            metrics, off = _simulate_chunked(vehicle, gains, args.family, road, band, profiles, semi)
            columns = {"family": [args.family] * n, **columns, "off_fraction": off}
    rcp, dtl, sws_cm = metrics
    return {"system": [f"{args.kind} {i + 1}" for i in range(n)], **columns, "rcp": rcp, "dtl_n": dtl,
            "sws_cm": sws_cm}


def _cell(value):
    """A plain Python value of a column's cell (numpy floats as float)."""
    return value if isinstance(value, str) else float(value)


def _records(columns):
    """The designs as JSON records, one mapping per design (non-finite numbers as null)."""
    names = list(columns)
    return [{name: _strict(_cell(columns[name][i])) for name in names} for i in range(len(columns[names[0]]))]


def _text_table(columns):
    """The designs as a text table: each column right-aligned, numbers to 5 significant digits, NaN as ``NaN``.

    The layout is pandas' ``to_string(index=False)`` (a number column's width leaves one space before its
    header), written out so that the command needs no pandas to print.
    """
    cells, widths = {}, {}
    for name, values in columns.items():
        text = [value if isinstance(value, str) else ("NaN" if math.isnan(value) else f"{value:.5g}")
                for value in values]
        numeric = not all(isinstance(value, str) for value in values)
        cells[name] = text
        widths[name] = max([len(name) + numeric, *map(len, text)])
    rows = len(next(iter(cells.values())))
    lines = [" ".join(name.rjust(widths[name]) for name in cells)]
    lines += [" ".join(cells[name][i].rjust(widths[name]) for name in cells) for i in range(rows)]
    return "\n".join(lines)


def _strict(value):
    """A JSON value: non-finite floats become null (strict JSON has no NaN or Infinity)."""
    return None if isinstance(value, float) and not math.isfinite(value) else value


def check(paths: Sequence[str | os.PathLike]) -> str:
    """Validate workflow config files merged in order; return one line describing the work they ask for.

    Parameters
    ----------
    paths : sequence of str or path-like
        YAML config files, each merged over the previous (as Snakemake merges ``--configfile`` files).

    Returns
    -------
    str
        The files, ``valid``, the output folder, and the largest analysis, profile and batch sizes they ask for.

    Raises
    ------
    ConfigError
    """
    config = merge_configs({}, *(load_yaml(path) for path in paths))
    config = validate_config(config)
    sizes = work_size(config)
    largest = max((size for what, size, key in sizes if key == "max_batch_elements"), default=0)
    lines = max((size for what, size, key in sizes if key == "max_lines"), default=0)
    samples = next((size for what, size, key in sizes if key == "max_profile_samples"), 0)
    return (f"{' + '.join(map(str, paths))}: valid; outdir {config['outdir']}; at most {lines:,} analysis lines, "
            f"{samples:,} profile samples, largest batch {largest:,} elements")


class _OutputError(Exception):
    """The result could not be written to standard output."""


def _emit(text):
    """Write the result and flush it, so that a closed stdout, a broken pipe or a full disk is found here.

    Raises
    ------
    _OutputError
        With the reason, after pointing standard output at the null device (so that the interpreter's own
        flush at exit finds nothing left to write and prints no second error).
    """
    if sys.stdout is None:
        raise _OutputError("standard output is closed")
    try:
        sys.stdout.write(text + "\n")
        sys.stdout.flush()
    except (OSError, ValueError) as error:
        reason = "standard output is closed" if isinstance(error, ValueError) else (
            "broken pipe (the reader stopped reading)" if getattr(error, "errno", None) == errno.EPIPE
            else f"{os.strerror(error.errno) if getattr(error, 'errno', None) else error}")
        try:
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, sys.stdout.fileno())
            os.close(null)
        except (OSError, ValueError):
            pass
        raise _OutputError(reason) from None


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``qsusp`` console script; returns the exit status (see the module docstring).

    Parameters
    ----------
    argv : sequence of str, optional
        The command's arguments (``sys.argv[1:]`` when None).

    Returns
    -------
    int
        0, or the exit status of the failure (bad input, an unstable design, output not writable).
    """
    args = build_parser().parse_args(argv)
    try:
        if args.kind == "check":
            _emit(check(args.configs))
            return 0
        columns = run(args)
        if args.json:
            _emit(json.dumps(_records(columns), indent=2, allow_nan=False))
        else:
            _emit(_text_table(columns))
    except _OutputError as error:
        print(f"qsusp {args.kind}: cannot write the output: {error}", file=sys.stderr)
        return EXIT_OUTPUT
    except UnstableSystemError as error:
        print(f"qsusp {args.kind}: {error}", file=sys.stderr)
        return EXIT_UNSTABLE
    except (QsuspError, ValueError) as error:
        print(f"qsusp {args.kind}: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0


if __name__ == "__main__":
    sys.exit(main())
