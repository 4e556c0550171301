"""The package: what it exports, and a docstring on every public class, method and property."""

import inspect

import moorsim
import moorsim.plot


def test_version():
    assert moorsim.__version__.count(".") == 2


def test_exports():
    for name in moorsim.__all__:
        assert getattr(moorsim, name) is not None, name


def public_members(cls):
    for name, member in vars(cls).items():
        if name.startswith("_") and name not in ("__init__", "__getitem__", "__contains__"):
            continue
        yield name, member


def test_docstrings_everywhere():
    missing = []
    for name in moorsim.__all__:
        obj = getattr(moorsim, name)
        if inspect.ismodule(obj) or isinstance(obj, str):
            continue
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if inspect.isclass(obj):
            for member_name, member in public_members(obj):
                doc = getattr(member, "__doc__", None) or ""
                # pybind11 puts the signature first; a docstring must say more than that.
                text = "\n".join(l for l in doc.splitlines() if not l.startswith(member_name + "("))
                if not text.strip():
                    missing.append(f"{name}.{member_name}")
    for module in (moorsim, moorsim.errors, moorsim.plot, moorsim.progress):
        if not (module.__doc__ or "").strip():
            missing.append(module.__name__)
    for name in moorsim.plot.__all__:
        if not (getattr(moorsim.plot, name).__doc__ or "").strip():
            missing.append(f"plot.{name}")
    assert not missing, f"no docstring: {missing}"
