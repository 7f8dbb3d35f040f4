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


@pytest.mark.parametrize("obj", [pytest.param(obj, id=f"{module}.{name}") for module, name, obj in public_objects()])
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
