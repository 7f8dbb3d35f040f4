"""qsusp.search re-exports every public name of its submodules, each from the module that defines it."""

import importlib
import pkgutil

import qsusp.search as search


def test_every_public_name_of_a_submodule_is_reexported_from_its_module():
    for info in pkgutil.iter_modules(search.__path__):
        module = importlib.import_module(f"qsusp.search.{info.name}")
        for name in module.__all__:
            assert name in search.__all__, f"qsusp.search does not re-export {info.name}.{name}"
            assert getattr(search, name) is getattr(module, name)


def test_an_unknown_name_is_an_attribute_error():
    try:
        search.no_such_search
    except AttributeError as error:
        assert "no_such_search" in str(error)
    else:
        raise AssertionError("qsusp.search.no_such_search did not raise")
