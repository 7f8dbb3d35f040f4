"""Every public function of qsusp (the functions in each module's ``__all__``) annotates its parameters and return.

The modules postpone annotations (``from __future__ import annotations``) and import the names used only in
annotations under ``if TYPE_CHECKING:``, so that annotating costs no import at run time (the command line imports
no pandas; a rule's hashed modules stay the modules it runs). Each annotation is therefore evaluated here in the
module's namespace with its ``TYPE_CHECKING`` imports run: a misspelt or unimported name fails, as it would for a
type checker.
"""

import ast
import importlib
import inspect
from functools import lru_cache
from pathlib import Path

from test_docstrings import public_objects

PUBLIC_FUNCTIONS = [(module, name, obj) for module, name, obj in public_objects() if inspect.isfunction(obj)]


def missing_annotations(function):
    """The parameters of ``function`` without an annotation, and ``"return"`` if its return has none.

    Parameters
    ----------
    function : callable

    Returns
    -------
    list of str
    """
    signature = inspect.signature(function)
    missing = [name for name, p in signature.parameters.items() if p.annotation is inspect.Parameter.empty]
    return missing + (["return"] if signature.return_annotation is inspect.Signature.empty else [])


@lru_cache
def _type_checking_namespace(module_name):
    """The module's globals with the imports of its top-level ``if TYPE_CHECKING:`` blocks run (once a module)."""
    module = importlib.import_module(module_name)
    namespace = dict(vars(module))
    tree = ast.parse(Path(module.__file__).read_text())
    for node in tree.body:
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            block = ast.Module(body=[n for n in node.body if isinstance(n, (ast.Import, ast.ImportFrom))],
                               type_ignores=[])
            namespace["__package__"] = module.__package__
            exec(compile(block, module.__file__, "exec"), namespace)
    return namespace


def unresolved_annotations(function, namespace):
    """(name, annotation, error) of each annotation of ``function`` that does not evaluate in ``namespace``."""
    found = []
    for name, annotation in function.__annotations__.items():
        if isinstance(annotation, str):
            try:
                eval(annotation, namespace)  # noqa: S307 (the library's own annotation text)
            except Exception as error:  # noqa: BLE001 (any failure is the finding)
                found.append((name, annotation, f"{type(error).__name__}: {error}"))
    return found


def test_the_public_api_is_found():
    modules = {module for module, _, _ in PUBLIC_FUNCTIONS}
    assert len(PUBLIC_FUNCTIONS) > 200 and {"qsusp.linear", "qsusp.search.best", "qsusp.cli"} <= modules


def annotation_failures(functions, namespace_of=lambda function: _type_checking_namespace(function.__module__)):
    """One line for each function of ``functions`` ((module, name, function) triples) that leaves a parameter or
    its return unannotated, or whose annotation text does not evaluate in its module's namespace
    (``namespace_of(function)``, by default the module's globals with its ``TYPE_CHECKING`` imports run)."""
    failures = []
    for module, name, function in functions:
        missing = missing_annotations(function)
        if missing:
            failures.append(f"{module}.{name}: not annotated: {', '.join(missing)}")
        for parameter, annotation, error in unresolved_annotations(function, namespace_of(function)):
            failures.append(f"{module}.{name}: {parameter}: {annotation!r} does not evaluate ({error})")
    return failures


def test_every_public_function_is_annotated():
    """One pass over the whole public API (a case per function cost the suite more than the checks), naming
    every failure."""
    failures = annotation_failures(PUBLIC_FUNCTIONS)
    assert not failures, f"{len(failures)} annotation failures:\n" + "\n".join(failures)


def test_the_checks_see_a_missing_or_misspelt_annotation():
    namespace = {"__name__": "example"}
    exec("from __future__ import annotations\n"
         "def bare(a, b: int): ...\n"
         "def unreturned(a: int): ...\n"
         "def misspelt(a: Bnad) -> int: ...\n"
         "def complete(a: int | None, *args: float, **kw: str) -> list[int]: ...\n", namespace)
    assert missing_annotations(namespace["bare"]) == ["a", "return"]
    assert missing_annotations(namespace["unreturned"]) == ["return"]
    assert missing_annotations(namespace["complete"]) == []
    assert [a for a, _, _ in unresolved_annotations(namespace["misspelt"], namespace)] == ["a"]
    assert unresolved_annotations(namespace["complete"], namespace) == []
    assert annotation_failures([("example", name, namespace[name]) for name in ("bare", "misspelt", "complete")],
                               lambda function: namespace) == [
        "example.bare: not annotated: a, return",
        "example.misspelt: a: 'Bnad' does not evaluate (NameError: name 'Bnad' is not defined)"]
