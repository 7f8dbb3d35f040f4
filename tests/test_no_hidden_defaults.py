"""No numeric default below the config: the library's functions and dataclasses take every vehicle, road, band,
lag, time-step, tolerance, bracket and bound setting from their caller (the config, through the scripts).

The test reads the library's source (``ast``), so it needs no import and checks every function, private ones
included. A default is allowed only where it is not a setting: ``None`` (not given / not applicable), a zero mass,
stiffness or damping (the element is absent: a tyre without a damper), or an entry of ``ALLOWED`` with its reason.
"""

import ast
import re
from pathlib import Path

import pytest

LIBRARY = Path(__file__).resolve().parents[1] / "qsusp"

#: Benchmarks time a fixed synthetic case of their own; they are not part of a study.
EXCLUDED = {"bench.py", "bench_pipeline.py"}

#: Parameter names that are settings of the study (matched anywhere in the name unless anchored).
SETTING = re.compile(
    r"mass|stiffness|damping|tyre|roughness|exponent|speed|waviness|^n0$|nu_break|f_min|f_max|^df$|band"
    r"|lag|time_constant|substeps|^dt$|diff_step|^h$|sample_rate|duration|transient"
    r"|tol|floor|range|bracket|interval|bound|[a-z]_limit"
    r"|noise_intensity|control_weight|gain_scale|^q[0-9]$")

#: An element that may be absent: a zero default means "no such element", not a value of one.
ELEMENT = re.compile(r"mass|stiffness|damping|floor")

#: (module, function or class, parameter) -> why its default is not a setting of the study.
ALLOWED = {
    ("road.py", "two_slope_wavenumber_psd", "nu_break"):
        "the break wavenumber 1/(2 pi) cycles/m is part of the two-slope spectrum's definition",
    ("road.py", "iso_roughness", "waviness"): "ISO 8608 defines its classes at waviness 2",
    ("road.py", "iso_roughness", "n0"): "ISO 8608 defines its classes at n0 = 0.1 cycles/m",
    ("road.py", "gd_n0", "n0"): "ISO 8608 defines its classes at n0 = 0.1 cycles/m",
    ("road.py", "iso_road", "waviness"): "ISO 8608 defines its classes at waviness 2",
    ("envelope.py", "envelope_roads", "waviness"): "ISO 8608 defines its classes at waviness 2",
    ("optimal.py", "_rank", "rtol"): "rank decision of a structural check (it raises or passes, computes no result)",
    ("optimal.py", "controllability_rank", "rtol"): "rank decision of a structural check",
    ("optimal.py", "observability_rank", "rtol"): "rank decision of a structural check",
    ("optimal.py", "is_stabilizable", "rtol"): "eigenvalue-margin decision of a structural check",
    ("optimal.py", "is_detectable", "rtol"): "eigenvalue-margin decision of a structural check",
    ("optimal.py", "_newton_polish", "h"):
        "finite-difference step of the Newton finish, accepted only when the analytic gradient meets gtol",
    ("search/passive.py", "solve_scalar", "xtol"):
        "Brent's termination 1e-10 in log fn or log Cs, four orders below the six digits a table is written with",
    ("envelope.py", "repeated_conditions", "rtol"):
        "two spectra are the same spectrum when equal to rounding (1e-9): a decision of equality, not a setting",
    ("identification.py", "identify", "xtol"):
        "least-squares termination 1e-12, far below the uncertainty of the identified parameters it reports",
}


def _is_none(node):
    return isinstance(node, ast.Constant) and node.value is None


def _is_flag_or_empty(node):
    """A bool (a switch, not a setting) or an empty container (nothing given)."""
    return (isinstance(node, ast.Constant) and isinstance(node.value, bool)) or \
        (isinstance(node, (ast.Tuple, ast.List, ast.Dict)) and not (getattr(node, "elts", None) or
                                                                    getattr(node, "keys", None)))


def _is_zero(node):
    return isinstance(node, ast.Constant) and not isinstance(node.value, bool) and node.value == 0


def _field_default(node):
    """The default of a dataclass field: ``x: float = 1.0`` or ``x: float = field(default=1.0)``."""
    if isinstance(node, ast.Call) and getattr(node.func, "id", getattr(node.func, "attr", None)) == "field":
        for keyword in node.keywords:
            if keyword.arg == "default":
                return keyword.value
        return None
    return node


def hidden_defaults(source, module):
    """(module, owner, parameter, default source) of every setting parameter with a default in ``source``."""
    found = []

    def check(owner, name, default):
        if default is None or _is_none(default) or _is_flag_or_empty(default) or not SETTING.search(name):
            return
        if ELEMENT.search(name) and _is_zero(default):
            return
        if (module, owner, name) in ALLOWED:
            return
        found.append((module, owner, name, ast.unparse(default)))

    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            args = node.args
            positional = args.posonlyargs + args.args
            owner = getattr(node, "name", "<lambda>")
            for arg, default in zip(positional[len(positional) - len(args.defaults):], args.defaults):
                check(owner, arg.arg, default)
            for arg, default in zip(args.kwonlyargs, args.kw_defaults):
                check(owner, arg.arg, default)
        elif isinstance(node, ast.ClassDef):
            for statement in node.body:
                if isinstance(statement, ast.AnnAssign) and statement.value is not None:
                    check(node.name, ast.unparse(statement.target), _field_default(statement.value))
    return found


def library_modules():
    return sorted(p for p in LIBRARY.rglob("*.py") if p.name not in EXCLUDED)


def test_the_library_has_no_hidden_default_setting():
    found = [hit for path in library_modules()
             for hit in hidden_defaults(path.read_text(), path.relative_to(LIBRARY).as_posix())]
    assert not found, "settings with a default below the config:\n" + "\n".join(
        f"  {module} {owner}({name}={default})" for module, owner, name, default in found)


@pytest.mark.parametrize("source, expected", [
    ("def f(x, rtol=1e-6): pass", [("m.py", "f", "rtol", "1e-06")]),
    ("def f(x, *, lag='gate'): pass", [("m.py", "f", "lag", "'gate'")]),
    ("def f(x, fn_range=(0.05, 10.0)): pass", [("m.py", "f", "fn_range", "(0.05, 10.0)")]),
    ("class Car:\n    body_mass: float = 250.0", [("m.py", "Car", "body_mass", "250.0")]),
    ("class P:\n    gtol: float = field(default=1e-9)", [("m.py", "P", "gtol", "1e-09")]),
    ("def f(x, substeps=1, transient=2.0): pass", [("m.py", "f", "substeps", "1"), ("m.py", "f", "transient", "2.0")]),
    ("def f(x, tyre_damping=0.0, alpha=None, name='car', rtol=None, limited=False, mass_ratios=()): pass", []),
    ("def f(x, sws_limit=0.04): pass", [("m.py", "f", "sws_limit", "0.04")]),
    ("def f(x, tyre_damping=100.0): pass", [("m.py", "f", "tyre_damping", "100.0")]),
])
def test_the_scan_finds_a_planted_default(source, expected):
    # the walk must see a default wherever one can be written, or the test above could pass by accident
    assert hidden_defaults(source, "m.py") == expected


def test_every_allowed_default_still_exists():
    # an allowance whose default was removed (or whose function was renamed) must be removed too
    present = set()
    for path in library_modules():
        module = path.relative_to(LIBRARY).as_posix()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                args = node.args
                positional = args.posonlyargs + args.args
                named = [a.arg for a in positional[len(positional) - len(args.defaults):]]
                named += [a.arg for a, d in zip(args.kwonlyargs, args.kw_defaults) if d is not None]
                present.update((module, node.name, name) for name in named)
    assert set(ALLOWED) <= present, sorted(set(ALLOWED) - present)
