"""``analyze(model)``: exact probability, minimal cut sets, bounds and importance.

Pipeline: CCF expansion → preprocessing (:mod:`~safety.fta.formula`) → one BDD per module
(:mod:`~safety.fta.bdd`) → exact probability (:mod:`~safety.fta.probability`) → minimal cut
sets on a compiled ZDD truncated by order (:mod:`~safety.fta.zdd`), counted, summed and the
most probable listed on the ZDD itself (:mod:`~safety.fta.cut_sets`) → importance from the
BDD (:mod:`~safety.fta.importance`).

Conventions (SCRAM 0.16 / Open-PSA MEF): mission time 8760 h; limit order 20; rare-event
= Σ P(cut set) **capped at 1**; MCUB = 1 − Π(1 − P(cut set)); a cut set's probability is the
product of its (positive) events'; on non-coherent trees the "cut sets" are the minimal
solutions (negative literals dropped). The exact probability is always over the whole BDD,
never over the truncated products. Every cut set is counted (exactly, on the ZDD, never
listed one by one); the output lists the ``top_cut_sets`` most probable.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from safety.fta.bdd import DEFAULT_TIME_LIMIT, CompiledBdd, compile_bdd
from safety.fta.ccf import expand_ccf
from safety.fta.errors import AnalysisError, BudgetExceededError, ModelError
from safety.fta.expressions import EvalContext
from safety.fta.formula import build_graph, coalesce
from safety.fta.importance import exact_importance, rare_event_importance
from safety.fta.model import FaultTreeModel
from safety.fta.probability import module_probabilities
from safety.fta.progress import Progress
from safety.fta.result import Importance, Result

if TYPE_CHECKING:
    from safety.fta.zdd import Zdd


@dataclass
class Prepared:
    """A model compiled for repeated analysis (probabilities, Monte Carlo, time curves)."""

    model: FaultTreeModel
    expanded: FaultTreeModel
    compiled: CompiledBdd

    @property
    def var_names(self) -> list[str]:
        """Basic-event id per variable."""
        return self.compiled.graph.var_names

    def event_probabilities(self, ctx: EvalContext | None = None) -> np.ndarray | None:
        """Per-variable probabilities, shape (nv,) or (nv, n); ``None`` if one is missing.

        Raises:
            ModelError: A probability evaluates outside [0, 1] or is not finite.
        """
        ctx = ctx or EvalContext(self.expanded.parameters, self.expanded.mission_time)
        vals = []
        for name in self.var_names:
            expr = self.expanded.basic_events[name].expression
            if expr is None:
                return None
            v = np.asarray(expr.evaluate(ctx), dtype=float)
            if not np.all(np.isfinite(v)) or np.any(v < 0.0) or np.any(v > 1.0):
                bad = float(np.ravel(v)[0]) if v.size else math.nan
                where = f"{self.model.name}: " if self.model.name else ""
                raise ModelError(f"{where}event {name!r}", f"probability {bad:g} outside [0, 1]")
            vals.append(v)
        if not vals:
            return np.zeros((0,))
        shape = np.broadcast_shapes(*(v.shape for v in vals))
        return np.stack([np.broadcast_to(v, shape) for v in vals])

    def top_probability(self, p_var: np.ndarray) -> np.ndarray:
        """Exact P(top) for per-variable probabilities (vectorised over the last axis)."""
        return module_probabilities(self.compiled, p_var)[0]


def prepare(
    model: FaultTreeModel,
    *,
    use_modules: bool = True,
    keep_bdd: bool = False,
    time_limit: float = DEFAULT_TIME_LIMIT,
    node_limit: int = 0,
) -> Prepared:
    """Expand CCF groups, preprocess and compile the BDDs of a model.

    Args:
        model: The model.
        use_modules: One BDD per independent module.
        keep_bdd: Keep the CUDD manager (prime implicants).
        time_limit: Wall-time budget of the BDD construction [s]; 0: unbounded.
        node_limit: Node budget of its last attempt; 0: unbounded.

    Raises:
        BudgetExceededError: A budget was exhausted (names the top event); use
            :func:`safety.fta.approximate.approximate` for bounds from truncated cut sets.
    """
    expanded = expand_ccf(model)
    graph = coalesce(build_graph(expanded))
    try:
        compiled = compile_bdd(
            graph, use_modules, keep_top=keep_bdd, time_limit=time_limit, node_limit=node_limit
        )
    except BudgetExceededError as exc:
        raise BudgetExceededError(
            model.top, exc.time_limit, exc.node_limit, exc.nodes, exc.elapsed
        ) from None
    return Prepared(model, expanded, compiled)


def cut_set_zdd(prep: Prepared, limit_order: int) -> tuple[Zdd, int]:
    """The ZDD of the minimal cut sets of order ≤ limit_order (variables are BDD levels)."""
    from safety.fta.zdd import BASE, EMPTY, Zdd

    comp = prep.compiled
    zdd = Zdd()
    if comp.constant is not None:
        return zdd, BASE if comp.constant else EMPTY
    weight = [1] * len(comp.level_kind)
    level_of_module = {idx: lev for lev, (k, idx) in enumerate(comp.level_kind) if k == "module"}
    family: dict[int, int] = {}
    root = EMPTY
    for mod in comp.modules:
        f = zdd.minsol(mod, weight, limit_order)
        proxies = sorted(
            {lev for lev in mod.level[1:] if comp.level_kind[lev][0] == "module"}, reverse=True
        )
        for lev in proxies:
            f = zdd.substitute(f, lev, family[comp.level_kind[lev][1]], limit_order)
        family[mod.gate] = f
        root = f
        proxy = level_of_module.get(mod.gate)
        if proxy is not None:
            weight[proxy] = max(1, zdd.min_order(f))
    return zdd, root


def analyze(
    model: FaultTreeModel,
    *,
    limit_order: int = 20,
    cutoff: float = 0.0,
    top_cut_sets: int = 20,
    importance: bool = True,
    approximation: str = "exact",
    prime_implicants: bool = False,
    prepared: Prepared | None = None,
    time_limit: float = DEFAULT_TIME_LIMIT,
    node_limit: int = 0,
    progress: Progress | None = None,
) -> Result:
    """Analyse a fault tree.

    Args:
        model: The model.
        limit_order: Keep cut sets of at most this many events (SCRAM default 20).
        cutoff: Drop cut sets whose probability is below this from the count, the
            rare-event sum and the MCUB (stated in ``truncation``); the exact probability
            is never truncated.
        top_cut_sets: How many of the most probable cut sets to list (0: all); every cut set
            is counted either way.
        importance: Compute importance measures.
        approximation: ``"exact"`` (importance over the BDD) or ``"rare-event"`` (importance
            over the cut sets, as SCRAM's ``--rare-event``).
        prime_implicants: Also compute the prime implicants (non-coherent trees; SCRAM's
            ``--prime-implicants``): listed under ``prime_implicants``, and importance
            occurrences then count them.
        prepared: A :func:`prepare` result to reuse.
        time_limit: Wall-time budget of the BDD construction [s] (without ``prepared``);
            0: unbounded.
        node_limit: Node budget of its last attempt (without ``prepared``); 0: unbounded.
        progress: Where to report the steps (a line on stderr for a slow one).

    Raises:
        ModelError: Bad probabilities or a bad model.
        BudgetExceededError: The exact BDD was not reached within the budget.
        AnalysisError: Bad arguments.
    """
    from safety.fta.cut_sets import summarise

    if limit_order < 0:
        raise AnalysisError(f"limit_order must be >= 0 (got {limit_order})")
    if not 0.0 <= cutoff <= 1.0:
        raise AnalysisError(f"cutoff must be within [0, 1] (got {cutoff})")
    if approximation not in ("exact", "rare-event"):
        raise AnalysisError(
            f"approximation must be 'exact' or 'rare-event' (got {approximation!r})"
        )
    if top_cut_sets < 0:
        raise AnalysisError(f"top_cut_sets must be >= 0 (got {top_cut_sets})")
    steps = progress or Progress(None)
    t0 = time.perf_counter()
    with steps.step("BDD"):
        prep = prepared or prepare(model, time_limit=time_limit, node_limit=node_limit)
    t1 = time.perf_counter()
    comp = prep.compiled
    p_var = prep.event_probabilities()
    p_level: np.ndarray | None = None
    prob: float | None = None
    if p_var is not None:
        ptop, p_level = module_probabilities(comp, p_var)
        prob = float(ptop)
    t2 = time.perf_counter()
    with steps.step(f"minimal cut sets of order <= {limit_order}"):
        zdd, root = cut_set_zdd(prep, limit_order)
    names = [prep.var_names[idx] if kind == "var" else f"<{idx}>" for kind, idx in comp.level_kind]
    nlev = len(comp.level_kind)
    unity = zdd.has_empty(root)  # the empty product: the top event always occurs
    p_or_one = p_level if p_level is not None else np.ones(nlev)
    with steps.step("counting and ranking the cut sets"):
        summary = summarise(zdd, root, p_or_one, nlev, cutoff, top_cut_sets)
    by_order = list(summary.by_order)
    while len(by_order) > 1 and by_order[-1] == 0:
        by_order.pop()
    t4 = time.perf_counter()
    imp: dict[str, Importance] = {}
    if importance and p_level is not None and prob is not None:
        with steps.step("importance"):
            if approximation == "exact":
                imp = exact_importance(comp, p_level, prob, summary.occurrence, names)
            else:
                imp = rare_event_importance(
                    summary.rare_event, summary.others, p_level, summary.occurrence, names
                )
    extra: dict[str, Any] = {}
    if prime_implicants:
        extra, imp = _prime_implicants(model, limit_order, top_cut_sets, p_var is not None, imp)
    t5 = time.perf_counter()
    name_of = names.__getitem__
    cut_sets = tuple(
        (tuple(map(name_of, s)), (q if p_level is not None else None)) for s, q in summary.listed
    )
    has_p = p_level is not None
    log_mcub = summary.log_mcub_complement
    listed = "all" if top_cut_sets == 0 else f"the {top_cut_sets} most probable"
    return Result(
        top_event=model.top,
        probability=prob,
        probability_rare_event=min(1.0, summary.rare_event) if has_p else None,
        probability_mcub=(-math.expm1(log_mcub) if log_mcub > -math.inf else 1.0)
        if has_p
        else None,
        mcs_count=summary.count,
        mcs_by_order=tuple(by_order[1:]) if not unity else (),
        truncation={
            "limit_order": limit_order,
            "cutoff": cutoff,
            "dropped_by_cutoff": summary.dropped,
            "counted": f"every minimal cut set of order <= {limit_order}"
            + (f" with P >= {cutoff:g}" if cutoff > 0.0 else ""),
            "listed": f"{listed} ({len(cut_sets)} of {summary.count})",
            "note": "cut sets of order > limit_order are not computed; the exact probability "
            "is over the whole BDD",
        },
        cut_sets=cut_sets,
        importance=imp,
        statistics={
            "basic_events": comp.graph.nv,
            "gates_after_preprocessing": len(comp.graph.gate_op),
            "modules": len(comp.modules),
            "bdd_nodes": comp.size,
            "variable_order": comp.order_kind,
            "zdd_nodes": zdd.size,
            "time_s": {
                "compile": t1 - t0,
                "probability": t2 - t1,
                "cut_sets": t4 - t2,
                "importance": t5 - t4,
                "total": t5 - t0,
            },
        },
        unity=unity,
        extra=extra,
    )


def _prime_implicants(
    model: FaultTreeModel,
    limit_order: int,
    top_cut_sets: int,
    with_p: bool,
    imp: dict[str, Importance],
) -> tuple[dict[str, Any], dict[str, Importance]]:
    """``prime_implicants`` and ``prime_implicant_count``; importance occurrences count them."""
    from safety.fta.prime import literal_names
    from safety.fta.prime import prime_implicants as find_pis

    pprep, pis = find_pis(model, limit_order)
    occ_pi: dict[str, int] = {}
    listed = []
    pe = pprep.event_probabilities() if with_p else None
    pv = {} if pe is None else {n: float(x) for n, x in zip(pprep.var_names, pe, strict=True)}
    for prod in pis:
        lits = literal_names(pprep, prod)
        for lit in lits:
            ev = lit.removeprefix("not ")
            occ_pi[ev] = occ_pi.get(ev, 0) + 1
        q_pi: float | None = None
        if pv:
            q_pi = math.prod(1.0 - pv[x[4:]] if x.startswith("not ") else pv[x] for x in lits)
        listed.append({"literals": list(lits), "probability": q_pi})
    extra = {"prime_implicant_count": len(pis), "prime_implicants": listed[: top_cut_sets or None]}
    imp = {
        k: Importance(occ_pi.get(k, 0), v.mif, v.cif, v.dif, v.raw, v.rrw) for k, v in imp.items()
    }
    return extra, imp


__all__ = ["Importance", "Prepared", "Result", "analyze", "cut_set_zdd", "prepare"]
