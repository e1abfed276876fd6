"""Guaranteed bounds on the top-event probability of a coherent tree that no exact BDD reaches.

When the BDD exceeds its budget (nus9601 of the Aralia set is one such tree), the cut-set
approximations of :mod:`safety.fta.approximate` give numbers, not bounds: truncation drops
cut sets, so neither the rare-event sum nor the MCUB is known to be above the true value.
This module gives an interval that *provably* holds the exact probability, however large the
tree, by Shannon branch-and-bound:

* the tree is reduced to an AND/OR circuit over independent *leaves*: basic events, sub-modules
  (each with its exact probability from its own BDD) and groups of single-use events of one
  gate (whose probability is exact: Π p or 1 − Π(1 − p)); k-of-n gates become the OR of their
  k-subsets' ANDs (or the threshold recursion when there are too many subsets);
* each node of the search evaluates cheap bounds of every gate under the partial assignment
  (the rules and their source — Harris's inequality — are in :mod:`safety.fta.bounds_kernel`);
* the search conditions on the free event most shared where the gap ``U − L`` is made, and
  closes a branch when its mass times its gap is at most ``delta``; the top's bounds are the
  mass-weighted sums over the closed branches. Rounds run with ``delta`` ten times smaller each
  time, within the time limit; every round's interval is valid, even one stopped by its node
  budget, and their intersection is reported.

A search that closes every branch with equal bounds is an exact Shannon expansion
(``complete``). A lower bound is also taken from cut sets given by the caller (for a coherent
tree, every minimal cut set is an implicant): the second Bonferroni bound
``Σ P(C_i) − Σ_{i<j} P(C_i ∪ C_j)``.

Only coherent trees qualify (no negation left after simplification): Harris's inequality
needs increasing events.
"""

from __future__ import annotations

import itertools
import math
import time
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from safety.fta.approximate import event_graph
from safety.fta.errors import AnalysisError
from safety.fta.formula import Graph
from safety.fta.leaves import LeafReducer
from safety.fta.model import FaultTreeModel

#: Default wall time of the search [s].
DEFAULT_BOUNDS_TIME = 30.0
#: A k-of-n gate with more k-subsets than this uses the threshold recursion instead.
MAX_SUBSETS = 256
#: Most cut sets the Bonferroni lower bound pairs up (the most probable ones).
MAX_BONFERRONI_SETS = 2000


@dataclass(frozen=True)
class Bounds:
    """A guaranteed interval [lower, upper] holding the exact top-event probability.

    Attributes:
        top_event: Id of the top event.
        lower: Lower bound.
        upper: Upper bound.
        complete: The search closed every branch exactly (lower = upper up to rounding).
        lower_source: ``"search"`` or ``"cut sets"`` (the Bonferroni bound was higher).
        statistics: Leaves and gates of the circuit, rounds, nodes, time [s].
    """

    top_event: str
    lower: float
    upper: float
    complete: bool
    lower_source: str
    statistics: dict[str, Any]

    @property
    def relative_width(self) -> float:
        """(upper − lower) / upper (0 when both are 0)."""
        return 0.0 if self.upper <= 0.0 else (self.upper - self.lower) / self.upper

    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict."""
        return {
            "lower": self.lower,
            "upper": self.upper,
            "relative_width": self.relative_width,
            "guaranteed": True,
            "complete": self.complete,
            "lower_source": self.lower_source,
            "method": "Shannon branch-and-bound with Harris-inequality gate bounds",
            "statistics": self.statistics,
        }


@dataclass
class Circuit:
    """A coherent AND/OR circuit over independent leaves (see the module docstring).

    Attributes:
        p: Leaf probabilities.
        op: Per gate, 0 = AND, 1 = OR (children before parents).
        ptr: CSR offsets of the gates' children.
        idx: Children: a leaf ``< nv``, gate ``i`` as ``nv + i``.
        top: The top node (a leaf or a gate).
        rank: Per leaf, the number of gates in which two children share it (the branching
            preference).
        inlined_modules: Modules kept inline (their own BDD was out of reach).
    """

    p: np.ndarray
    op: np.ndarray
    ptr: np.ndarray
    idx: np.ndarray
    top: int
    rank: np.ndarray
    inlined_modules: int = 0

    @property
    def nv(self) -> int:
        """Number of leaves."""
        return int(self.p.shape[0])


class _CircuitBuilder(LeafReducer):
    def __init__(self, graph: Graph, p_var: Sequence[float]) -> None:
        super().__init__(graph, p_var)
        self.gates: list[tuple[int, tuple[int, ...]]] = []
        self.hashcons: dict[tuple[int, tuple[int, ...]], int] = {}

    # leaves are 0, 1, …; gates are −(gate index + 1) until build_circuit renumbers them
    def new_leaf(self) -> int:
        return len(self.probability_of)

    def gate(self, op: int, kids: list[int]) -> int:
        args = tuple(sorted(set(kids)))
        if len(args) == 1:
            return args[0]
        key = (op, args)
        if key not in self.hashcons:
            self.gates.append(key)
            self.hashcons[key] = -len(self.gates)
        return self.hashcons[key]

    def node(self, ref: int, top: int) -> int:
        out = self.known(ref, top)
        if out is not None:
            return out
        g = self.g
        i = g.gate_index(ref)
        op = g.gate_op[i]
        if op in ("and", "or"):  # (coherence was checked: every input is positive)
            kids = self.reduced_inputs(ref, lambda a: self.node(a, top))
            out = self.gate(0 if op == "and" else 1, kids)
        else:  # atleast
            kids = [self.node(a, top) for a in g.gate_args[i]]
            out = self.at_least(kids, g.gate_k[i][0])
        self.memo[ref] = out
        return out

    def at_least(self, kids: list[int], k: int) -> int:
        if math.comb(len(kids), k) <= MAX_SUBSETS:
            return self.gate(1, [self.gate(0, list(s)) for s in itertools.combinations(kids, k)])
        # T(i, j) = (x_i ∧ T(i+1, j−1)) ∨ T(i+1, j): at least j of kids[i:]
        n = len(kids)
        row: list[int | bool] = [True, *([False] * k)]
        for i in range(n - 1, -1, -1):
            new: list[int | bool] = [True]
            for j in range(1, k + 1):
                if j > n - i:
                    new.append(False)
                    continue
                take, skip = row[j - 1], row[j]
                with_x: int | bool = (
                    kids[i]
                    if take is True
                    else (False if take is False else self.gate(0, [kids[i], take]))
                )
                if with_x is False:
                    new.append(skip)
                elif skip is False:
                    new.append(with_x)
                else:
                    new.append(self.gate(1, [int(with_x), int(skip)]))
            row = new
        out = row[k]
        assert not isinstance(out, bool)  # k <= n here
        return out


def build_circuit(graph: Graph, p_var: Sequence[float], top_event: str) -> Circuit:
    """The leaf circuit of a coherent graph (see the module docstring).

    Raises:
        AnalysisError: The graph is not coherent (a negation, XOR or cardinality gate), or
            its top is constant.
    """
    if isinstance(graph.top, bool):
        raise AnalysisError(f"top event {top_event!r} is constant: nothing to bound")
    for i, op in enumerate(graph.gate_op):
        if op not in ("and", "or", "atleast") or any(a < 0 for a in graph.gate_args[i]):
            raise AnalysisError(
                f"top event {top_event!r}: guaranteed bounds need a coherent tree, and a "
                f"{'negated input' if op in ('and', 'or', 'atleast') else op!r} remains "
                "after simplification"
            )
    if graph.top < 0:
        raise AnalysisError(f"top event {top_event!r}: the top is negated (not coherent)")
    b = _CircuitBuilder(graph, p_var)
    top = b.node(graph.top, graph.top)
    nv = len(b.probability_of)

    def enc(x: int) -> int:
        return x if x >= 0 else nv + (-x - 1)

    ops = np.array([op for op, _ in b.gates], dtype=np.int8)
    ptr = np.zeros(len(b.gates) + 1, dtype=np.int64)
    flat: list[int] = []
    rank = np.zeros(nv, dtype=np.int64)
    support: list[set[int]] = []
    for gi, (_, kids) in enumerate(b.gates):
        seen: Counter[int] = Counter()
        for c in kids:
            e = enc(c)
            flat.append(e)
            seen.update([e] if e < nv else support[e - nv])
        support.append(set(seen))
        for v, n in seen.items():
            if n > 1:
                rank[v] += 1
        ptr[gi + 1] = len(flat)
    return Circuit(
        np.array([b.probability_of[i] for i in range(nv)], dtype=float),
        ops,
        ptr,
        np.asarray(flat, dtype=np.int64),
        enc(top),
        rank,
        b.inlined_modules,
    )


def bonferroni_lower(cut_sets: Sequence[Sequence[str]], p_event: dict[str, float]) -> float:
    """The second Bonferroni bound Σ P(C_i) − Σ_{i<j} P(C_i ∪ C_j), never below 0.

    Over at most :data:`MAX_BONFERRONI_SETS` of the sets, the most probable: a lower bound of
    P(∪ C_i), hence of a coherent top event whose implicants they are.
    """
    sets = [frozenset(c) for c in cut_sets]
    probs = [math.prod(p_event[e] for e in c) for c in sets]
    order = sorted(range(len(sets)), key=lambda i: -probs[i])[:MAX_BONFERRONI_SETS]
    total = sum(probs[i] for i in order)
    pairs = 0.0
    for a, i in enumerate(order):
        for j in order[a + 1 :]:
            pairs += math.prod(p_event[e] for e in sets[i] | sets[j])
    return max(0.0, total - pairs)


def certified_bounds(
    model: FaultTreeModel,
    *,
    time_limit: float = DEFAULT_BOUNDS_TIME,
    node_limit: int = 0,
    delta: float | None = None,
    cut_sets: Sequence[Sequence[str]] = (),
) -> Bounds:
    """Guaranteed bounds on P(top) of a coherent tree (see the module docstring).

    Args:
        model: The model (every basic event needs a probability).
        time_limit: Wall time of the search [s] (> 0).
        node_limit: Most search nodes over all rounds (0: no limit but the time).
        delta: Run a single round with this branch-closing threshold (``0``: close a branch
            only when its bounds are equal — an exact Shannon expansion, for small trees)
            instead of the shrinking rounds.
        cut_sets: Known minimal cut sets (event ids) for the Bonferroni lower bound.

    Raises:
        AnalysisError: Not coherent, constant top, a cut set naming an event the tree does
            not use, or bad arguments.
        ModelError: A basic event has no probability, or one outside [0, 1].
    """
    if not time_limit > 0:
        raise AnalysisError(f"time_limit must be > 0 (got {time_limit})")
    if node_limit < 0:
        raise AnalysisError(f"node_limit must be >= 0 (got {node_limit})")
    if delta is not None and not delta >= 0:
        raise AnalysisError(f"delta must be >= 0 (got {delta})")
    t0 = time.perf_counter()
    _, graph, p_var = event_graph(model)
    circuit = build_circuit(graph, p_var, model.top)
    stats: dict[str, Any] = {
        "leaves": circuit.nv,
        "gates": int(circuit.op.shape[0]),
        "inlined_modules": circuit.inlined_modules,
        "build_time_s": round(time.perf_counter() - t0, 3),
    }
    lower, upper, complete, rounds, nodes = _search(circuit, t0 + time_limit, node_limit, delta)
    stats.update(rounds=rounds, nodes=nodes, time_s=round(time.perf_counter() - t0, 3))
    source = "search"
    if cut_sets:
        p_event = dict(zip(graph.var_names, p_var, strict=True))
        for c in cut_sets:
            unknown = [e for e in c if e not in p_event]
            if unknown:
                raise AnalysisError(
                    f"top event {model.top!r}: cut set {list(c)} names events the tree does "
                    f"not use: {unknown}"
                )
        bonf = bonferroni_lower(cut_sets, p_event)
        if bonf > lower:
            lower, source = min(bonf, upper), "cut sets"
    return Bounds(model.top, lower, upper, complete, source, stats)


def _search(
    c: Circuit, deadline: float, node_limit: int, delta: float | None
) -> tuple[float, float, bool, int, int]:
    """Rounds of the compiled search; returns (lower, upper, complete, rounds, nodes)."""
    if c.top < c.nv:  # the top is a single leaf: exact
        q = float(c.p[c.top])
        return q, q, True, 0, 0
    from safety.fta.bounds_kernel import search

    args = (c.nv, c.op, c.ptr, c.idx, c.p, c.top, c.rank)
    budget = node_limit or (1 << 62)
    lo, up, nodes, _, inexact, hit = search(*args, math.inf, 1)  # the root's bounds
    best = (lo, up, inexact == 0)
    total, rounds = nodes, 0
    deltas = [delta] if delta is not None else [up * 10.0 ** -(k + 3) for k in range(40)]
    rate = None  # seconds per node, measured
    for d in deltas:
        left = deadline - time.perf_counter()
        if left <= 0 or total >= budget:
            break
        cap = budget - total
        if rate is not None:
            cap = min(cap, max(1, int(left / rate)))
        t = time.perf_counter()
        lo, up, nodes, _, inexact, hit = search(*args, float(d), int(cap))
        rate = (time.perf_counter() - t) / max(nodes, 1)
        total += nodes
        rounds += 1
        # every round's interval holds the exact value: keep their intersection
        best = (max(best[0], lo), min(best[1], up), best[2] or (inexact == 0 and not hit))
        if inexact == 0 and not hit:
            break
    lo, up, complete = best
    lo, up = max(0.0, lo), min(1.0, up)
    return min(lo, up), up, complete, rounds, total  # (lo > up only by rounding)


__all__ = ["Bounds", "Circuit", "bonferroni_lower", "build_circuit", "certified_bounds"]
