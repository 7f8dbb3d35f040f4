"""qsusp: quarter-car suspension studies (passive, active, semi-active, slow-active).

A library reproducing *Fundamental studies of passive, active and semi-active
automotive suspension systems*; the Snakemake workflow at the repository root
calls it to regenerate every table and figure.

The public names below are imported from their modules on first use (PEP 562), so
``import qsusp.road`` loads the road module and what it imports, nothing else: the
workflow hashes exactly the modules a script runs as its rerun trigger
(:func:`qsusp.provenance.library_modules` reads the ``_DEFINED_IN`` table).
"""

import importlib

__version__ = "0.1.0"

#: public name -> the submodule defining it, imported when the name is first used
_DEFINED_IN = {
    "ConfigError": "errors", "InfeasibleDesignError": "errors", "QsuspError": "errors",
    "UnstableSystemError": "errors",
    "Band": "linear", "LinearModel": "linear", "Metrics": "linear", "evaluate": "linear",
    "frequency_response": "linear", "output_psd": "linear",
    "three_mass": "models", "two_mass": "models",
    "Road": "road",
    "QuarterCar": "vehicle", "damping_coefficient": "vehicle", "spring_stiffness": "vehicle",
}

__all__ = sorted(_DEFINED_IN)


def __getattr__(name):
    """A public name (from its module) or a submodule (``qsusp.linear`` after a bare ``import qsusp``)."""
    if name in _DEFINED_IN:
        value = getattr(importlib.import_module(f".{_DEFINED_IN[name]}", __name__), name)
    elif not name.startswith("__"):
        try:
            value = importlib.import_module(f".{name}", __name__)
        except ModuleNotFoundError as error:
            if error.name != f"{__name__}.{name}":
                raise
            raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_DEFINED_IN))
