"""Attribute access on foglab's results: ``r.half_width_deg_per_h`` is ``r.to_dict()["half_width_deg_per_h"]``.

The names, units and values are the JSON keys of the CLI's ``--json`` (the C++ results' visit()); nested objects read
as attributes too (``r.fit.lower_deg_per_h``) and arrays of numbers as numpy arrays (copies: ``r.trace`` holds the
zero-copy views of the run's arrays).
"""

import numpy as np


class ResultView:
    """A nested object of a result: its keys as attributes, ``to_dict()`` for the plain dict."""

    __slots__ = ("_d",)

    def __init__(self, d):
        object.__setattr__(self, "_d", d)

    def __getattr__(self, name):
        try:
            return view(self._d[name])
        except KeyError:
            raise AttributeError(f"no field {name!r} (fields: {', '.join(self._d)})") from None

    def __setattr__(self, name, value):
        raise AttributeError("foglab results are read-only")

    def __dir__(self):
        return list(self._d)

    def __getitem__(self, key):
        return view(self._d[key])

    def keys(self):
        return self._d.keys()

    def to_dict(self):
        import copy

        return copy.deepcopy(self._d)

    def __repr__(self):
        return f"ResultView({', '.join(self._d)})"


def view(value):
    """A JSON value as an attribute: objects as ResultView, arrays of numbers as numpy arrays."""
    if isinstance(value, dict):
        return ResultView(value)
    if isinstance(value, list):
        if value and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in value):
            return np.array(value, dtype=np.int64 if all(isinstance(x, int) for x in value) else np.float64)
        return [view(x) for x in value]
    return value


def _fields(self):
    d = self.__dict__.get("_foglab_fields")
    if d is None:
        d = self.__dict__["_foglab_fields"] = self.to_dict()
    return d


def result_getattr(self, name):
    if name.startswith("__"):
        raise AttributeError(name)
    d = _fields(self)
    try:
        return view(d[name])
    except KeyError:
        raise AttributeError(f"{type(self).__name__} has no field {name!r} (fields: {', '.join(d)})") from None


def result_dir(self):
    return sorted(set(object.__dir__(self)) | set(_fields(self)))


def result_getitem(self, key):
    return view(_fields(self)[key])


def result_keys(self):
    return _fields(self).keys()


def result_repr(self):
    d = _fields(self)
    scalars = [f"{k}={v!r}" for k, v in d.items() if isinstance(v, (int, float, str, bool))][:6]
    return f"foglab.{type(self).__name__}({', '.join(scalars)}, ...)"


def install(cls):
    """Gives a result class its attribute access by JSON key."""
    cls.__getattr__ = result_getattr
    cls.__dir__ = result_dir
    cls.__getitem__ = result_getitem
    cls.keys = result_keys
    cls.__repr__ = result_repr
