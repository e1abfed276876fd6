"""Parameter integrity: the guard refuses a monitor set that does not match its records.

A monitor set built from safety-function records (``sim.monitor_set``) carries a
:class:`ParameterIntegrityMonitor`: the limits the records state, per monitor id and config
field, and their fingerprint. At construction the guard asks it to audit the set it was given
(:meth:`ParameterIntegrityMonitor.audit`): a monitor of the records missing from the set, or a
config field whose value differs from the record (a limit raised, a reaction weakened), is a
:class:`ParameterIntegrityError` naming the monitor, the field and both values. Configuration
tampering and a stale deployment (IEC TS 63074: integrity of the safety configuration) are so
found before the first control cycle, never at the demand.

The fingerprint is SHA-256 over the canonical JSON text of the limits (sorted keys, floats as
``repr``), URL-safe base64 without padding: two sets with equal limits have equal fingerprints
whatever their construction order.
"""

from __future__ import annotations

import base64
import dataclasses
import hashlib
import json
import math
from collections.abc import Iterable, Mapping
from enum import Enum
from typing import ClassVar, Protocol, runtime_checkable

from monitors.base import MonitorBase
from monitors.errors import MonitorsError
from monitors.observation import Observation
from monitors.verdict import Reaction, Verdict

#: A limit value as the records state it: a number, a vector of numbers or a name.
LimitValue = float | int | str | tuple[float, ...]
#: The limits of a monitor set: monitor id → config field → value.
Limits = Mapping[str, Mapping[str, LimitValue]]

#: Relative tolerance of a float limit comparison (the records' decimal text and the float
#: the config holds are the same number; only rounding in the last bit may differ).
_RTOL = 1e-12


class ParameterIntegrityError(MonitorsError, ValueError):
    """The monitor set does not match the limits of its records.

    Attributes:
        source: Where the records came from (a records folder).
        problems: One line per difference (monitor removed, field changed).
    """

    def __init__(self, source: str, problems: Iterable[str]) -> None:
        self.source = source
        self.problems = tuple(problems)
        lines = "\n  ".join(self.problems)
        super().__init__(
            f"the monitor set does not match the safety functions of {source} "
            f"(parameter integrity, SF-PARAM-INTEGRITY); the guard refuses it:\n  {lines}"
        )


def _canonical(value: object) -> object:
    if isinstance(value, Enum):
        return value.name.lower()
    if isinstance(value, bool):
        return value
    if isinstance(value, int | float):
        return repr(float(value))
    if isinstance(value, tuple | list):
        return [_canonical(v) for v in value]
    return str(value)


def limits_fingerprint(limits: Limits) -> str:
    """The fingerprint of a monitor set's limits (see the module docstring)."""
    data = {mid: {k: _canonical(v) for k, v in fields.items()} for mid, fields in limits.items()}
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    digest = hashlib.sha256(text.encode()).digest()
    return base64.urlsafe_b64encode(digest).rstrip(b"=").decode()


def _same(actual: object, expected: object) -> bool:
    a, e = _canonical(actual), _canonical(expected)
    if isinstance(a, list) and isinstance(e, list):
        return len(a) == len(e) and all(_same_scalar(x, y) for x, y in zip(a, e, strict=True))
    return _same_scalar(a, e)


def _same_scalar(a: object, e: object) -> bool:
    if isinstance(a, str) and isinstance(e, str):
        try:
            fa, fe = float(a), float(e)
        except ValueError:
            return a == e
        return math.isclose(fa, fe, rel_tol=_RTOL, abs_tol=0.0)
    return a == e


@runtime_checkable
class ConfigurationAuditor(Protocol):
    """A monitor that audits the set it belongs to when the guard is built."""

    def audit(self, monitors: Iterable[object]) -> None:
        """Raise if ``monitors`` is not the configuration it was built for."""
        ...


class ParameterIntegrityMonitor(MonitorBase):
    """SF-PARAM-INTEGRITY: the monitor set is the one its safety-function records define.

    Its runtime check always passes (the monitors' configs are frozen): the function acts at
    the guard's construction, through :meth:`audit`.

    Args:
        limits: Monitor id → config field → value, as the records state them.
        fingerprint: :func:`limits_fingerprint` of ``limits`` when the records were read.
        source: Where the records came from, for the error message.
    """

    monitor_id: ClassVar[str] = "parameter_integrity"
    safety_function_id: ClassVar[str] = "SF-PARAM-INTEGRITY"

    def __init__(self, limits: Limits, fingerprint: str, source: str) -> None:
        self.limits: dict[str, dict[str, LimitValue]] = {k: dict(v) for k, v in limits.items()}
        self.fingerprint = fingerprint
        self.source = source
        self._passed = Verdict(self.monitor_id, self.safety_function_id, Reaction.PASS, 0.0, 0.0)

    def check(self, obs: Observation) -> Verdict:
        """Pass: the configuration was audited at construction."""
        return self._passed

    def quick(self, obs: Observation) -> Verdict | None:
        """Always a pass (``None``)."""
        return None

    def passed(self, obs: Observation) -> Verdict:
        """The pass verdict."""
        return self._passed

    def audit(self, monitors: Iterable[object]) -> None:
        """Compare ``monitors`` with the records' limits.

        Raises:
            ParameterIntegrityError: A monitor of the records is missing, a config field
                differs, or the limits carried no longer match their fingerprint.
        """
        problems: list[str] = []
        if limits_fingerprint(self.limits) != self.fingerprint:
            problems.append(
                f"the limits carried (fingerprint {limits_fingerprint(self.limits)}) are not "
                f"the records' (fingerprint {self.fingerprint})"
            )
        by_id = {getattr(m, "monitor_id", None): m for m in monitors}
        for mid, fields in sorted(self.limits.items()):
            if mid not in by_id:
                problems.append(f"monitor {mid!r} removed (its safety function is active)")
                continue
            config = getattr(by_id[mid], "config", None)
            for name, expected in sorted(fields.items()):
                if config is None or not dataclasses.is_dataclass(config):
                    problems.append(f"monitor {mid!r} has no config to carry {name}")
                    break
                actual = getattr(config, name, None)
                if not _same(actual, expected):
                    problems.append(
                        f"{mid}.{name} = {_canonical(actual)}, the records state "
                        f"{_canonical(expected)}"
                    )
        if problems:
            raise ParameterIntegrityError(self.source, problems)


__all__ = [
    "ConfigurationAuditor",
    "LimitValue",
    "Limits",
    "ParameterIntegrityError",
    "ParameterIntegrityMonitor",
    "limits_fingerprint",
]
