"""Approximate top-event probability from truncated cut sets, when no exact BDD is reached.

The minimal cut sets are built bottom-up over the preprocessed graph on a ZDD, each gate's
family truncated to order ≤ ``limit_order`` and minimised (MOCUS done on ZDDs, as SCRAM's
``zbdd`` approximations). Negations are pushed down to the basic events (De Morgan; k-of-n
of the complements for a complemented k-of-n) and the negative literals are then dropped —
the usual convention for the "cut sets" of a non-coherent tree, which over-approximates
its function. From the sets kept (and whose probability is ≥ ``cutoff``):

    P_rare-event = min(1, Σ_C Π_{e∈C} p_e),    P_MCUB = 1 − Π_C (1 − Π_{e∈C} p_e).

Both are *approximations*: neither accounts for the sets dropped by the truncation, and
on a non-coherent tree neither is a bound. The result never carries an exact probability.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from safety.fta.ccf import expand_ccf
from safety.fta.errors import AnalysisError, ModelError
from safety.fta.expressions import EvalContext
from safety.fta.formula import Graph, build_graph, coalesce
from safety.fta.model import FaultTreeModel

EMPTY, BASE = 0, 1  # the empty family and the unit family (safety.fta.zdd's node ids)

#: Default order truncation of the approximation (cut sets of more events are not built).
DEFAULT_APPROX_ORDER = 4


@dataclass(frozen=True)
class Approximation:
    """Rare-event and MCUB approximations of P(top) from truncated cut sets.

    Attributes:
        top_event: Id of the top event.
        probability_rare_event: min(1, Σ P(cut set)) over the sets kept.
        probability_mcub: 1 − Π(1 − P(cut set)) over the sets kept.
        mcs_count: Number of cut sets kept.
        mcs_by_order: Counts per order 1, 2, … (index 0 is order 1).
        cut_sets: The most probable sets kept: (events, probability).
        truncation: ``limit_order``, ``cutoff``, the sets dropped by the cutoff, a note.
        statistics: Sizes and time [s].
    """

    top_event: str
    probability_rare_event: float
    probability_mcub: float
    mcs_count: int
    mcs_by_order: tuple[int, ...]
    cut_sets: tuple[tuple[tuple[str, ...], float], ...]
    truncation: dict[str, Any]
    statistics: dict[str, Any]

    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict: ``probability`` is ``null`` (no exact value), ``approximate`` true."""
        return {
            "top_event": self.top_event,
            "probability": None,
            "approximate": True,
            "probability_rare_event": self.probability_rare_event,
            "probability_mcub": self.probability_mcub,
            "mcs_count": self.mcs_count,
            "mcs_by_order": list(self.mcs_by_order),
            "truncation": self.truncation,
            "cut_sets": [
                {"events": list(ev), "order": len(ev), "probability": q} for ev, q in self.cut_sets
            ],
            "statistics": self.statistics,
        }


class _Families:
    """Per (gate, polarity) minimal-cut-set families of a graph, truncated by order."""

    def __init__(self, graph: Graph, limit: int) -> None:
        from safety.fta.zdd import Zdd

        self.g = graph
        self.limit = limit
        self.z = Zdd()
        self.memo: dict[int, int] = {}

    def prod(self, f: int, g: int) -> int:
        return self.z.minimal(self.z.product(f, g, self.limit))

    def union(self, f: int, g: int) -> int:
        return self.z.minimal(self.z.union(f, g))

    def atleast(self, fams: list[int], k: int) -> int:
        """Minimal sets of "at least k of" families (threshold recursion)."""
        n = len(fams)
        if k <= 0:
            return BASE
        if k > n:
            return EMPTY
        row = [BASE] + [EMPTY] * k
        for i in range(n - 1, -1, -1):
            new = [BASE]
            for j in range(1, k + 1):
                new.append(
                    EMPTY if j > n - i else self.union(self.prod(fams[i], row[j - 1]), row[j])
                )
            row = new
        return row[k]

    def _inputs(self, ref: int) -> list[int]:
        """The signed refs whose families the family of ``ref`` is made of."""
        i = abs(ref) - self.g.nv - 1
        args = self.g.gate_args[i]
        if self.g.gate_op[i] in ("and", "or"):
            return [a if ref > 0 else -a for a in args]
        return [*args, *(-a for a in args)]

    def fam(self, top: int) -> int:
        """Family of a signed ref (negative event literals dropped), children first."""
        nv = self.g.nv
        stack = [top]
        while stack:
            ref = stack[-1]
            if ref in self.memo:
                stack.pop()
                continue
            if abs(ref) <= nv:
                leaf = self.z.var_set(abs(ref) - 1) if ref > 0 else BASE
                self.memo[ref] = leaf
                stack.pop()
                continue
            todo = [a for a in self._inputs(ref) if a not in self.memo]
            if todo:
                stack.extend(todo)
                continue
            stack.pop()
            self.memo[ref] = self._gate(ref)
        return self.memo[top]

    def _gate(self, ref: int) -> int:
        """The family of a gate ref whose inputs' families are known."""
        i = abs(ref) - self.g.nv - 1
        op, args, (k, kmax) = self.g.gate_op[i], self.g.gate_args[i], self.g.gate_k[i]
        pos = ref > 0
        n = len(args)
        fam = self.memo.__getitem__
        if op in ("and", "or"):
            fams = [fam(a if pos else -a) for a in args]
            join: Callable[[int, int], int] = self.prod if (op == "and") == pos else self.union
            r = fams[0]
            for f in fams[1:]:
                r = join(r, f)
            return r
        if op == "xor":  # (P, N) of the parity so far
            p_acc, n_acc = fam(args[0]), fam(-args[0])
            for a in args[1:]:
                pa, na = fam(a), fam(-a)
                p_acc, n_acc = (
                    self.union(self.prod(p_acc, na), self.prod(n_acc, pa)),
                    self.union(self.prod(p_acc, pa), self.prod(n_acc, na)),
                )
            return p_acc if pos else n_acc
        # atleast k (kmax = n) or card k..kmax
        if op == "atleast":
            kmax = n
        p_in = [fam(a) for a in args]
        n_in = [fam(-a) for a in args]
        if pos:
            return self.prod(self.atleast(p_in, k), self.atleast(n_in, n - kmax))
        return self.union(self.atleast(p_in, kmax + 1), self.atleast(n_in, n - k + 1))


def event_graph(model: FaultTreeModel) -> tuple[FaultTreeModel, Graph, list[float]]:
    """The CCF-expanded model, its preprocessed graph, and each graph variable's probability.

    The common start of the methods that need point probabilities without a BDD (the
    approximation, :mod:`safety.fta.bounds`, :mod:`safety.fta.wmc`).

    Raises:
        ModelError: A basic event has no probability, or one outside [0, 1].
    """
    expanded = expand_ccf(model)
    graph = coalesce(build_graph(expanded))
    return expanded, graph, _probabilities(expanded, graph.var_names)


def _probabilities(expanded: FaultTreeModel, names: list[str]) -> list[float]:
    ctx = EvalContext(expanded.parameters, expanded.mission_time)
    out = []
    for name in names:
        expr = expanded.basic_events[name].expression
        if expr is None:
            raise ModelError(name, "no probability: this computation needs every event's")
        v = float(expr.evaluate(ctx))
        if not (math.isfinite(v) and 0.0 <= v <= 1.0):
            raise ModelError(f"event {name!r}", f"probability {v:g} outside [0, 1]")
        out.append(v)
    return out


def approximate(
    model: FaultTreeModel,
    *,
    limit_order: int = DEFAULT_APPROX_ORDER,
    cutoff: float = 0.0,
    top_cut_sets: int = 20,
) -> Approximation:
    """Rare-event and MCUB approximations from cut sets truncated by order and probability.

    Args:
        model: The model (every basic event needs a probability).
        limit_order: Build cut sets of at most this many events.
        cutoff: Drop cut sets whose probability is below this.
        top_cut_sets: How many of the most probable sets to list (0: all).

    Raises:
        AnalysisError: Bad arguments.
        ModelError: A basic event has no probability, or one outside [0, 1].
    """
    if limit_order < 1:
        raise AnalysisError(f"limit_order must be >= 1 for an approximation (got {limit_order})")
    if not 0.0 <= cutoff <= 1.0:
        raise AnalysisError(f"cutoff must be within [0, 1] (got {cutoff})")
    from safety.fta.cut_sets import summarise

    t0 = time.perf_counter()
    _, graph, p = event_graph(model)
    fams = _Families(graph, limit_order)
    root = (BASE if graph.top else EMPTY) if isinstance(graph.top, bool) else fams.fam(graph.top)
    got = summarise(fams.z, root, np.asarray(p, dtype=float), graph.nv, cutoff, top_cut_sets)
    by_order = list(got.by_order) + [0] * (limit_order + 1 - len(got.by_order))
    log_mcub = got.log_mcub_complement
    names = graph.var_names
    return Approximation(
        top_event=model.top,
        probability_rare_event=min(1.0, got.rare_event),
        probability_mcub=-math.expm1(log_mcub) if log_mcub > -math.inf else 1.0,
        mcs_count=got.count,
        mcs_by_order=tuple(by_order[1:]),
        cut_sets=tuple((tuple(names[v] for v in s), q) for s, q in got.listed),
        truncation={
            "limit_order": limit_order,
            "cutoff": cutoff,
            "dropped_by_cutoff": got.dropped,
            "note": "APPROXIMATE: cut sets of order > limit_order or probability < cutoff are "
            "not counted; negative literals dropped; no exact probability",
        },
        statistics={
            "basic_events": graph.nv,
            "zdd_nodes": fams.z.size,
            "time_s": {"total": time.perf_counter() - t0},
        },
    )


__all__ = ["DEFAULT_APPROX_ORDER", "Approximation", "approximate"]
