"""PL verification of the records: safety-related parts → PFHd and PL achieved vs PLr.

For each :class:`~safety.records.SafetyRelatedPart`: per subsystem, the MTTFd of each channel
(parts count, capped, two channels symmetrised), DCavg (estimated; measured when a campaign is
given), the category's requirements (channels, DCavg, MTTFd, CCF, test rate), the PFHd from
the Annex K table (:mod:`safety.pl.annex_k`) and the PL; then the series combination (PFHd
summed; the PL no higher than any subsystem's) and the verdict against the safety function's
PLr and target PFHd.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from safety.pl.annex_k import MTTFD_ROWS, lookup
from safety.pl.bands import (
    CATEGORY_MAX_PL,
    CCF_MIN_POINTS,
    DC_MAX,
    Category,
    DcBand,
    MttfdBand,
    dc_band,
    mttfd_band,
)
from safety.pl.campaign import Campaign, fault_kind_rates, measured_dc
from safety.pl.channel import (
    capped,
    dc_avg,
    mttfd_from_b10d,
    operations_per_year,
    parts_count,
    symmetrise,
)
from safety.pl.results import (
    ChannelResult,
    DcResult,
    FunctionResult,
    FunctionVerdict,
    SubsystemResult,
)
from safety.records import Component, SafetyFunction, SafetyRelatedPart
from safety.records.safety_part import DiagnosticMeasure, Subsystem
from safety.risk import PL, pl_of_pfhd
from safety.store.recordset import RecordSet

TEST_RATE_MIN_RATIO = 100.0
"""Category 2: the test rate must be at least 100 times the demand rate (4.5.4, 6.2.5)."""

_MEDIUM_TOP_ROW = max(m for m in MTTFD_ROWS if m < 30.0)


def component_mttfd(component: Component) -> float:
    """MTTFd [years] of a component: given, or from its B10D and operation data (C.4.2)."""
    if component.mttfd_years is not None:
        return float(component.mttfd_years)
    assert component.b10d is not None and component.operation is not None  # record validator
    op = component.operation
    n_op = operations_per_year(float(op.d_op), float(op.h_op), float(op.t_cycle_s))
    return mttfd_from_b10d(float(component.b10d), n_op)


def _fmea_rates(records: RecordSet) -> dict[str, float]:
    analysis = records.analysis
    if analysis is None:
        return {}
    return fault_kind_rates(
        (e.faults, analysis.failure_rate(e.ratings.occurrence))
        for e in records.fmea_entries
        if e.active
    )


def _dc_of(
    measure: DiagnosticMeasure, campaign: Campaign | None, rates: Mapping[str, float]
) -> DcResult:
    estimated = float(measure.estimated.value) if measure.estimated is not None else None
    measured = None
    notes: list[str] = []
    if measure.measured is not None:
        if campaign is None:
            notes.append(
                "measured DC needs a campaign of this architecture (--campaign); not claimed"
            )
        else:
            value = measured_dc(campaign, measure.measured.fault_kinds, rates)
            measured = value.dc
            notes.extend(value.problems)
            if measured is not None and measured > DC_MAX:
                notes.append(f"measured {measured:.5f} counted as {DC_MAX} (the most claimed)")
                measured = DC_MAX
    if measured is not None:
        return DcResult(measure.id, estimated, measured, measured, "measured", tuple(notes))
    if estimated is not None:
        assert measure.estimated is not None
        basis = f"estimated (ISO 13849-1 Annex E: {measure.estimated.annex_e_measure})"
        return DcResult(measure.id, estimated, None, estimated, basis, tuple(notes))
    return DcResult(measure.id, None, None, 0.0, "none claimed", tuple(notes))


def _subsystem(
    sub: Subsystem,
    records: RecordSet,
    campaign: Campaign | None,
    rates: Mapping[str, float],
) -> SubsystemResult:
    category = sub.category
    dcs = {m.id: _dc_of(m, campaign, rates) for m in sub.diagnostics}
    channels = []
    block_mttfd: list[float] = []
    block_count: list[int] = []
    block_est: list[float] = []
    block_used: list[float] = []
    for channel in sub.channels:
        mttfds = []
        for block in channel.blocks:
            component = records.records.get(block.component.uid)
            if not isinstance(component, Component):
                raise LookupError(f"no component {block.component.uid}")
            mttfds.append(component_mttfd(component))
            dc = dcs[block.diagnostic] if block.diagnostic is not None else None
            estimated = dc.estimated if dc is not None else None
            block_est.append(estimated if estimated is not None else 0.0)
            block_used.append(dc.used if dc is not None else 0.0)
        counts = [b.count for b in channel.blocks]
        block_mttfd.extend(mttfds)
        block_count.extend(counts)
        mttfd = parts_count(mttfds, counts)
        channels.append(ChannelResult(channel.name, mttfd, capped(mttfd, category)))
    if len(channels) == 2:
        mttfd = symmetrise(channels[0].capped_years, channels[1].capped_years)
    else:
        mttfd = channels[0].capped_years
    dc_est = dc_avg(block_est, block_mttfd, block_count)
    dc_used = dc_avg(block_used, block_mttfd, block_count)
    dc_measured = dc_used if any(d.measured is not None for d in dcs.values()) else None
    band = mttfd_band(mttfd)
    dband = dc_band(min(dc_used, 0.999))
    issues = _requirements(sub, band, dband)
    pfhd = row = column_key = None
    level = None
    source = ""
    if not issues and band is not None:
        used = mttfd
        if category is Category.B and band is MttfdBand.HIGH:
            used = _MEDIUM_TOP_ROW  # Table K.1 has category B rows for MTTFd low/medium only
        read = lookup(category, _column_dc(category, dband), used)
        pfhd, row, column_key, source = read.pfhd, read.row, read.column.key, read.source
        found = pl_of_pfhd(pfhd)
        cap = CATEGORY_MAX_PL[category]
        level = None if found is None else (cap if found.rank > cap.rank else found)
    return SubsystemResult(
        name=sub.name,
        role=sub.role,
        category=category,
        channels=tuple(channels),
        mttfd_years=mttfd,
        mttfd_band=band,
        diagnostics=tuple(dcs.values()),
        dc_avg_estimated=dc_est,
        dc_avg_measured=dc_measured,
        dc_avg=dc_used,
        dc_band=dband,
        ccf_points=sub.ccf_points,
        pfhd=pfhd,
        table_row=row,
        table_column=column_key,
        pl=level,
        source=source,
        issues=tuple(issues),
    )


def _column_dc(category: Category, band: DcBand) -> DcBand:
    """The DCavg column of Table K.1 a subsystem is read in (a higher DC counts as the column's)."""
    if category in (Category.B, Category.ONE):
        return DcBand.NONE
    if category is Category.FOUR:
        return DcBand.HIGH
    return DcBand.MEDIUM if band in (DcBand.MEDIUM, DcBand.HIGH) else DcBand.LOW


def _requirements(sub: Subsystem, band: MttfdBand | None, dband: DcBand) -> list[str]:
    category = sub.category
    issues = []
    if band is None:
        issues.append("MTTFd below 3 years: the subsystem reaches no PL (Table 4)")
    if category is Category.ONE:
        if band is not MttfdBand.HIGH:
            issues.append("category 1 needs MTTFd high (6.2.4)")
        if not sub.well_tried:
            issues.append("category 1 needs well-tried components (6.2.4)")
    if category in (Category.TWO, Category.THREE) and dband is DcBand.NONE:
        issues.append(f"category {category.value} needs DCavg ≥ low (6.2.5-6); it is none")
    if category is Category.FOUR:
        if dband is not DcBand.HIGH:
            issues.append(f"category 4 needs DCavg high (6.2.7); it is {dband.value}")
        if band is not MttfdBand.HIGH:
            issues.append("category 4 needs MTTFd high (6.2.7)")
    if not sub.ccf_sufficient:
        issues.append(
            f"CCF score {sub.ccf_points} < {CCF_MIN_POINTS} required for category "
            f"{category.value} (Annex F)"
        )
    if category is Category.TWO and sub.test_rate is not None:
        ratio = sub.test_rate.test_rate_per_h / sub.test_rate.demand_rate_per_h
        if ratio < TEST_RATE_MIN_RATIO:
            issues.append(
                f"category 2 test rate is {ratio:.3g}× the demand rate; needs ≥ "
                f"{TEST_RATE_MIN_RATIO:.0f}× (4.5.4)"
            )
    return issues


def verify_part(
    part: SafetyRelatedPart, records: RecordSet, campaign: Campaign | None = None
) -> FunctionResult:
    """Verify one architecture of one safety function."""
    function = records.records.get(part.function.uid)
    if not isinstance(function, SafetyFunction):
        raise LookupError(f"{part.uid}: no safety function {part.function.uid}")
    rates = _fmea_rates(records)
    subs = tuple(_subsystem(s, records, campaign, rates) for s in part.subsystems)
    issues = tuple(f"{s.name}: {text}" for s in subs for text in s.issues)
    pfhd: float | None = None
    level: PL | None = None
    if all(s.pfhd is not None for s in subs):
        pfhd = sum(s.pfhd for s in subs if s.pfhd is not None)
        level = pl_of_pfhd(pfhd)
        for s in subs:
            if level is None or s.pl is None:
                level = None
                break
            if s.pl.rank < level.rank:
                level = s.pl
    meets_plr = level is not None and level.rank >= function.plr.rank
    meets_target = pfhd is not None and pfhd <= function.target_pfhd
    return FunctionResult(
        part=part.uid,
        function=function.uid,
        title=function.title,
        architecture=part.architecture,
        implemented=part.implemented,
        plr=function.plr,
        target_pfhd=function.target_pfhd,
        subsystems=subs,
        pfhd=pfhd,
        pl=level,
        meets_plr=meets_plr,
        meets_target=meets_target,
        issues=issues,
        what_would_meet=part.what_would_meet,
    )


def function_verdicts(
    records: RecordSet, results: tuple[FunctionResult, ...]
) -> tuple[FunctionVerdict, ...]:
    """Per active safety function: passed when all of its *implemented* parts pass.

    A function without an implemented safety-related part fails (its PL is not verified).
    """
    verdicts = []
    for function in records.safety_functions:
        if not function.active:
            continue
        mine = [r for r in results if r.function == function.uid]
        built = [r for r in mine if r.implemented]
        words = [
            f"{'as implemented' if r.implemented else 'design'} {r.part} PL "
            f"{r.pl.value if r.pl else 'none'} ({r.verdict})"
            for r in mine
        ]
        if not built:
            words.insert(0, "no implemented safety-related parts: PL not verified")
        summary = f"PLr {function.plr.value}; " + "; ".join(words)
        passed = bool(built) and all(r.passed for r in built)
        verdicts.append(FunctionVerdict(function.uid, passed, summary))
    return tuple(verdicts)


def achieved_levels(results: tuple[FunctionResult, ...]) -> dict[str, PL | None]:
    """Safety-function uid → PL achieved as implemented (the lowest of its implemented parts).

    ``None`` for a function that has no implemented part, or one whose implemented part reaches
    no PL (its PL is not verified); a function with no safety-related part at all is absent.
    """
    built: dict[str, list[PL | None]] = {}
    for r in results:
        levels = built.setdefault(r.function, [])
        if r.implemented:
            levels.append(r.pl)
    return {
        uid: None
        if not levels or any(level is None for level in levels)
        else min((lv for lv in levels if lv is not None), key=lambda lv: lv.rank)
        for uid, levels in built.items()
    }


def safety_parts(records: RecordSet) -> tuple[SafetyRelatedPart, ...]:
    """The active safety-related parts, by uid."""
    return tuple(r for r in records if isinstance(r, SafetyRelatedPart) and r.active)


def verify(
    records: RecordSet, campaign: Campaign | Sequence[Campaign] | None = None
) -> tuple[FunctionResult, ...]:
    """Verify every active safety-related part, ordered by function then part uid.

    ``campaign`` is one campaign or several of different architectures: each part takes its
    measured DC from the campaign of its own architecture (none: estimated DC only).

    Raises:
        LookupError: Two campaigns of the same architecture.
    """
    given = () if campaign is None else (campaign,) if isinstance(campaign, Campaign) else campaign
    by_arch: dict[str, Campaign] = {}
    for c in given:
        if c.architecture in by_arch:
            raise LookupError(f"two campaigns of the {c.architecture} architecture given")
        by_arch[c.architecture] = c
    results = [verify_part(p, records, by_arch.get(p.architecture)) for p in safety_parts(records)]
    return tuple(sorted(results, key=lambda r: (r.function, r.part)))


__all__ = [
    "TEST_RATE_MIN_RATIO",
    "ChannelResult",
    "DcResult",
    "FunctionResult",
    "FunctionVerdict",
    "SubsystemResult",
    "achieved_levels",
    "component_mttfd",
    "function_verdicts",
    "safety_parts",
    "verify",
    "verify_part",
]
