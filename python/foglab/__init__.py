"""foglab: a laboratory for digital closed-loop fiber-optic gyroscopes, from Python.

The functions are the CLI's commands, calling the same C++ library with the same options, defaults and messages:

    import foglab
    g = foglab.Gyro.load("examples/chen2020.toml")
    r = foglab.deadband(g, method="injected")        # the self-test: r.half_width_deg_per_h == 0.0581...
    r.to_dict()                                       # exactly `foglab deadband ... --json`
    r.report("deadband.html")                         # the page of `--report`
    foglab.simulate(g.with_(**{"crosstalk.k": 2e-7}), rate=0.2, duration=100).trace["rate_rad_per_s"]

Rates are numbers in deg/h or strings with a unit ("3e-5deg/s", "0.01lsb"); durations numbers in seconds or strings
("10min"). Bad input raises foglab.InputError (a ValueError) with the CLI's one-line message; a broken invariant
foglab.InternalError. The engines run with the GIL released: threads run them in parallel. Studies over many gyros
on Dask: foglab.study (``python3 -m foglab study STUDY.toml``, docs/studies.md).
"""

from . import _attrs
from ._foglab import (  # noqa: F401
    AdaptiveSearchResult,
    AllanResult,
    AnalyzeResult,
    BoardResult,
    CharacterizeResult,
    DeadbandResult,
    FirmwareSelftestResult,
    Gyro,
    GyroInfo,
    InjectResult,
    InputError,
    InternalError,
    PlanResult,
    SimulateResult,
    SuppressionResult,
    __version__,
    allan,
    analyze,
    board,
    characterize,
    deadband,
    inject,
    plan,
    simulate,
    suppression,
)
from ._foglab import _toml_value

__all__ = [
    "Gyro", "InputError", "InternalError", "simulate", "deadband", "inject", "characterize", "allan", "analyze",
    "board", "suppression", "plan", "__version__",
]

for _cls in (SimulateResult, DeadbandResult, AdaptiveSearchResult, FirmwareSelftestResult, CharacterizeResult, InjectResult, AllanResult,
             AnalyzeResult, BoardResult, SuppressionResult, GyroInfo, PlanResult):
    _attrs.install(_cls)


def _dict_to_toml(d):
    """A config dict (Gyro.to_dict()'s shape) as TOML text: top-level scalars, then one table per section."""
    lines = []
    tables = []
    for key, value in d.items():
        if isinstance(value, dict):
            tables.append((key, value))
        else:
            lines.append(f"{key} = {_toml_value(value)}")
    for name, section in tables:
        lines.append(f"\n[{name}]")
        for key, value in section.items():
            if isinstance(value, dict):
                raise InputError(f"{name}.{key}: a config value must be a bool, a number or a string")
            lines.append(f"{key} = {_toml_value(value)}")
    return "\n".join(lines) + "\n"


def _from_dict(d, source="<dict>"):
    """A Gyro from a dict shaped like Gyro.to_dict() (or a parsed TOML file): {"name": ..., "optics": {...}, ...}.

    Checked exactly as a TOML file is: unknown keys, wrong types and out-of-range values raise InputError naming
    the key."""
    return Gyro.from_toml(_dict_to_toml(d), source)


def _with(self, **changes):
    """A changed copy: g.with_(**{"crosstalk.k": 2e-7, "noise.arw_deg_per_sqrt_h": 3e-4}), keys as in the TOML
    ("section.key", or "name"). The copy is checked as a TOML file would be (InputError naming the key)."""
    d = self.to_dict()
    for key, value in changes.items():
        section, dot, field = key.partition(".")
        if not dot:
            d[key] = value
        else:
            d.setdefault(section, {})[field] = value
    source = self.source_file or "<gyro>"
    return Gyro.from_toml(_dict_to_toml(d), f"{source} with {', '.join(changes)}")


Gyro.from_dict = staticmethod(_from_dict)
Gyro.with_ = _with
