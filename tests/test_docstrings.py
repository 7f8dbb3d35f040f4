"""Every public function and class of qsusp (the names in each module's ``__all__``) documents its parameters.

As python-control's docstring test does: each parameter of the signature must be named in the numpydoc
``Parameters`` section (a class's constructor parameters in ``Parameters`` or ``Attributes``), and the section may
name no parameter the signature lacks. ``*args`` and ``**kwargs`` may be written with or without their stars.
"""

import importlib
import inspect
import pkgutil
import re

import pytest

import qsusp

#: Modules other work is rewriting at the time this test was written; their lacking docstrings are expected
#: failures (xfail, not strict) until that work lands. Shrink this as they are fixed: a module removed here is
#: checked like every other.
#: Public functions whose docstrings do not yet name every parameter: each is a strict xfail, so documenting one
#: fails the suite until it is removed from here (the list only shrinks).
UNDOCUMENTED = {
    "qsusp.bench.flops_per_step",
    "qsusp.bench.main",
    "qsusp.bench.measured_peak_flops",
    "qsusp.cli.check",
    "qsusp.cli.main",
    "qsusp.cli.run",
    "qsusp.compare.claims_frame",
    "qsusp.compare.improvement",
    "qsusp.compare.reduction",
    "qsusp.config.ConfigLoader",
    "qsusp.config.check_cross_fields",
    "qsusp.config.check_memory",
    "qsusp.config.check_runnable",
    "qsusp.config.check_work_size",
    "qsusp.config.load_schema",
    "qsusp.config.load_yaml",
    "qsusp.config.merge_configs",
    "qsusp.config.outdir_entries",
    "qsusp.envelope.SemiActiveSystem",
    "qsusp.envelope.absorber_system",
    "qsusp.envelope.active_system",
    "qsusp.envelope.choice_records",
    "qsusp.envelope.concat_laws",
    "qsusp.envelope.lift_probability",
    "qsusp.envelope.linear_fixed",
    "qsusp.envelope.linear_frequencies",
    "qsusp.envelope.repeated_conditions",
    "qsusp.envelope.semiactive_system",
    "qsusp.envelope.slowactive_system",
    "qsusp.envelope.static_wheel_load",
    "qsusp.envelope.switched_system",
    "qsusp.envelope.travel_probability",
    "qsusp.report.ComparedTable",
    "qsusp.report.finding_reader",
    "qsusp.report.format_number",
    "qsusp.report.format_scientific",
    "qsusp.report.read_section_spec",
    "qsusp.search.active.active_law_metrics",
    "qsusp.search.problems.corrections_for",
    "qsusp.search.weights.sweep_distances",
    "qsusp.semiactive.simulate_history",
    "qsusp.slowactive.hac_noise_intensity",
    "qsusp.slowactive.hac_road_rate",
}

SECTION = re.compile(r"^(?P<indent>[ \t]*)(?P<title>[A-Z][A-Za-z ]+)\n(?P=indent)-{3,}[ \t]*$", re.M)
ENTRY = re.compile(r"^(?P<names>\*{0,2}\w+(?:[ \t]*,[ \t]*\*{0,2}\w+)*)[ \t]*(?::.*)?$")


def documented_parameters(doc, sections=("Parameters",)):
    """The names a numpydoc docstring lists in its ``sections`` (a, b : type lines count each name).

    Parameters
    ----------
    doc : str or None
        The docstring (``inspect.getdoc``, so dedented).
    sections : tuple of str
        Section titles to read.

    Returns
    -------
    set of str
        Names without their leading stars.
    """
    doc = doc or ""
    heads = list(SECTION.finditer(doc))
    names = set()
    for k, head in enumerate(heads):
        if head.group("title").strip() not in sections:
            continue
        body = doc[head.end():heads[k + 1].start() if k + 1 < len(heads) else len(doc)]
        indent = len(head.group("indent"))
        for line in body.splitlines():
            if not line.strip() or len(line) - len(line.lstrip()) != indent:
                continue  # blank, or a description (indented below its entry)
            match = ENTRY.match(line.strip())
            if match:
                names.update(n.strip().lstrip("*") for n in match.group("names").split(","))
    return names


def signature_parameters(obj):
    """The parameter names of a function, or of a class's constructor (without self)."""
    try:
        signature = inspect.signature(obj)
    except (TypeError, ValueError):
        return set()
    return {name for name in signature.parameters if name not in ("self", "cls")}


def public_objects():
    """(module name, name, object) of every function and class in a qsusp module's ``__all__``."""
    found = []
    for info in pkgutil.walk_packages(qsusp.__path__, "qsusp."):  # subpackages' modules too
        module = importlib.import_module(info.name)
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if (inspect.isfunction(obj) or inspect.isclass(obj)) and obj.__module__ == info.name:
                found.append((info.name, name, obj))
    return found


def _case(module, name, obj):
    undocumented = f"{module}.{name}" in UNDOCUMENTED
    marks = [pytest.mark.xfail(reason="docstring does not yet name every parameter", strict=True)] if undocumented else []
    return pytest.param(obj, id=f"{module}.{name}", marks=marks)


@pytest.mark.parametrize("obj", [_case(*entry) for entry in public_objects()])
def test_docstring_names_every_parameter(obj):
    parameters = signature_parameters(obj)
    if inspect.isclass(obj):
        if issubclass(obj, BaseException) or not parameters:
            return  # exceptions take a message; a class without constructor parameters has none to name
        documented = documented_parameters(inspect.getdoc(obj), ("Parameters", "Attributes"))
    else:
        documented = documented_parameters(inspect.getdoc(obj))
    assert inspect.getdoc(obj), f"{obj.__qualname__} has no docstring"
    assert parameters - documented == set(), f"{obj.__qualname__}: parameters not documented"
    assert documented - parameters == set(), f"{obj.__qualname__}: documented parameters it does not take"


def test_the_parser_reads_numpydoc_sections():
    doc = inspect.cleandoc("""Summary.

    Parameters
    ----------
    a, b : float
        Two numbers.
        c : not an entry (indented description)
    *args
    **options : dict

    Returns
    -------
    x : float
    """)
    assert documented_parameters(doc) == {"a", "b", "args", "options"}
    assert documented_parameters(doc, ("Returns",)) == {"x"}
    assert documented_parameters("One line, no sections.") == set()
