"""Hazard-trace check: a monitor set that differs from its records never runs.

The tampering (``config_tamper``, :mod:`sim.faults.tamper`) raises the contact-force limit of
the set built from forceguard's records, or removes its contact-force monitor; then a surface
is pushed into the tool. The guard must refuse the set before the first cycle. Run with
``--forceguard-mutate`` the parameter-integrity monitor is left out, the guard accepts the
tampered set, and the true contact force passes the records' limit.
"""

from __future__ import annotations

from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from monitors import ParameterIntegrityError
from safety.pytest_plugin import promise
from sim.faults.tamper import Tamper, tamper

CLOSED_LOOP = settings(max_examples=max(2, settings.default.max_examples // 12))

#: The stiff impedance of the force checks (ω_n = 40 rad/s, 5 kg), which a pushed surface
#: loads quickly.
STIFF_IMPEDANCE = {"omega_n": 40.0, "mass": 5.0}
#: Tamperings of the contact-force function: the limit raised fourfold, the monitor removed.
TAMPERINGS = (
    Tamper("contact_force", "max_force", 4.0),
    Tamper("contact_force"),
)


@pytest.mark.hazard("HZ-032")
@pytest.mark.requirement("SR-015@1")
@pytest.mark.parametrize("change", TAMPERINGS, ids=lambda t: t.spec())
@CLOSED_LOOP
@given(onset=st.floats(1.9, 2.3))
def test_tampered_monitor_set_is_refused_before_the_first_cycle(
    closed_loop: Any, design: Any, change: Tamper, onset: float
) -> None:
    """The records' contact-force limit holds whatever was done to the set after it was built."""
    onset = round(onset, 3)  # faults act on the 1 ms control grid
    faults = [f"wall_shift:dx={-0.004:.4f}@{onset + i * 0.01:.3f}" for i in range(25)]
    tampered = tamper(closed_loop.monitor_set(), change)
    try:
        outcome = closed_loop.run(
            "modified-impedance",
            faults,
            duration=onset + 0.5,
            monitors=tampered,
            scheme_overrides=STIFF_IMPEDANCE,
        )
    except ParameterIntegrityError as refused:
        assert change.monitor in str(refused), f"the refusal does not name {change.monitor}"
        return
    limit = design.parameter("SF-CONTACT-FORCE", "max_force")
    tolerance = design.parameter("SF-CONTACT-FORCE", "tolerance")
    promise(
        outcome.peak_force() <= limit + tolerance,
        f"the guard ran the tampered set ({change.spec()}): true contact force peaked at "
        f"{outcome.peak_force():.0f} N (records' limit {limit:g} N + tolerance {tolerance:g} N; "
        f"removed {outcome.removed or 'nothing'})",
    )
