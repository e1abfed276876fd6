"""Running the guard's monitors on one observation: every verdict, at the least cost.

The guard needs every monitor's verdict each step, but almost every step is a pass of every
monitor. :class:`MonitorRunner` gets the same verdicts cheaply:

1. the finite-value check first: for a non-finite observation only it is run (nothing else
   can be computed), unless the guard's finite check is switched off (then every ``check``);
2. the monitors with history (and any monitor the screen does not know) are called through
   ``quick`` — ``None`` for a pass, else the very verdict ``check`` returns;
3. the stateless monitors the :class:`~monitors.screen.PassScreen` covers are settled by the
   screen in one call; only when it does not pass are their ``quick`` methods called.

A pass is kept as data (``None``); :meth:`MonitorRunner.verdicts` builds the pass verdicts
(each monitor's ``passed``) only when someone reads them.
"""

from __future__ import annotations

from collections.abc import Sequence

from monitors.base import Monitor
from monitors.observation import Observation
from monitors.screen import PassScreen
from monitors.verdict import Verdict

#: One result per monitor (``None``: a pass whose verdict is built on demand).
Results = list[Verdict | None]


class MonitorRunner:
    """Runs ``monitors`` (finite-value check first) on observations.

    Args:
        monitors: The guard's monitors, the finite-value check first when there is one.
        finite: The finite-value monitor (``monitors[0]``), or None when the guard's finite
            check is off.
    """

    def __init__(self, monitors: Sequence[Monitor], finite: Monitor | None) -> None:
        self.monitors = tuple(monitors)
        self._finite = finite
        self._checks = [m.check for m in self.monitors]
        quicks = [getattr(m, "quick", m.check) for m in self.monitors]
        screen = PassScreen(self.monitors)
        covered = set(screen.covered)
        self._screen = screen if covered else None
        #: (index, quick) of the monitors the screen stands for, and of all the others
        self._covered = [(i, quicks[i]) for i in sorted(covered)]
        self._called = [i for i in range(len(quicks)) if i not in covered]
        self._called_quicks = [quicks[i] for i in self._called]
        self._all_quicks = quicks

    def run(self, obs: Observation) -> Results | None:
        """Every monitor's result on ``obs``; ``None`` when every one passed (the usual step).

        Otherwise one entry per monitor run, in monitor order (``None`` for a pass); for a
        non-finite observation just the finite-value check's verdict (or, with the finite
        check off, every monitor's ``check``).
        """
        if not obs.finite:
            if self._finite is None:  # (finite_check off) every monitor, on the full path
                return [check(obs) for check in self._checks]
            return [self._finite.check(obs)]
        screen = self._screen
        if screen is None:
            every = [quick(obs) for quick in self._all_quicks]
            return None if every.count(None) == len(every) else every
        quicks = self._called_quicks
        if len(quicks) == 3:  # (the default set: force rate, torque limit, sensor sanity)
            a, b, c = quicks
            called = [a(obs), b(obs), c(obs)]  # (no comprehension frame)
        else:
            called = [quick(obs) for quick in quicks]
        passed = screen(obs)
        if passed and called.count(None) == len(called):
            return None
        results: Results = [None] * len(self.monitors)
        if not passed:  # something is near a limit: the covered monitors' exact path
            for i, quick in self._covered:
                results[i] = quick(obs)
        for i, r in zip(self._called, called, strict=True):
            results[i] = r
        return results

    def verdicts(self, results: Results | None, obs: Observation) -> tuple[Verdict, ...]:
        """The verdicts of a :meth:`run` on ``obs`` (pass verdicts built now)."""
        if results is None:
            return tuple([getattr(m, "passed", m.check)(obs) for m in self.monitors])
        return tuple([
            getattr(m, "passed", m.check)(obs) if r is None else r
            for m, r in zip(self.monitors, results, strict=False)
        ])  # fmt: skip


__all__ = ["MonitorRunner", "Results"]
