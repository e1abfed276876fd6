"""Exact top-event probability by weighted model counting, for trees no BDD reaches.

The BDD is the engine's exact method, but some trees have no BDD of any practical size under
any order found here (nus9601 of the Aralia set: tree-width ≈ 42, the large sub-DAGs sharing
almost all of their events). Their exact probability is still a weighted model count:

    P(top) = Σ_{x ⊨ top} Π_i p_i^{x_i} (1 − p_i)^{1 − x_i},

which a model counter with dynamic decomposition, component caching and tree-decomposition
guided branching computes without a global variable order. forceguard uses Ganak (Sharma, Roy,
Soos, Meel, IJCAI 2019; the ``pyganak`` bindings, MIT licence), with MPFR arithmetic at 128
bits (about 38 significant digits, returned as a double).

The formula handed to it is built here:

* the preprocessed graph of :mod:`safety.fta.formula` (CCF expanded, house events folded,
  NOT as signed edges, gates coalesced and hash-consed);
* every module below the top replaced by one weighted leaf whose probability is that module's
  exact BDD probability (a module whose BDD is itself out of reach stays inline), and the
  single-use events of each AND/OR gate replaced by one leaf (Π q or 1 − Π(1 − q), q the
  literal's probability);
* the Tseitin encoding of the rest: one variable per gate (weight 1 for both polarities:
  gate variables are determined by the leaves, so each leaf assignment counts once), XOR as a
  chain of two-input parities, k-of-n and cardinality gates by the threshold recursion
  T(i, j) = ite(x_i, T(i+1, j−1), T(i+1, j)); the top as a unit clause; the leaves as the
  sampling set.

Only the probability comes out: no BDD means no cut sets or importance from it
(:func:`safety.fta.approximate.approximate` gives truncated cut sets beside it). The count is
one C++ call that cannot be interrupted, so under a time limit it runs in a forked child
killed at the deadline (:mod:`safety.fta.isolate`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from safety.fta.approximate import event_graph
from safety.fta.errors import AnalysisError, BudgetExceededError
from safety.fta.formula import Graph
from safety.fta.isolate import ChildError, DeadlineError, can_fork, run_forked
from safety.fta.leaves import LeafReducer
from safety.fta.model import FaultTreeModel

#: MPFR precision of the count [bits].
PRECISION = 128


@dataclass(frozen=True)
class WmcResult:
    """The exact top-event probability from a weighted model count.

    Attributes:
        top_event: Id of the top event.
        probability: P(top), exact up to the 128-bit arithmetic's rounding.
        statistics: Leaves, gates, CNF variables and clauses, modules, time [s].
    """

    top_event: str
    probability: float
    statistics: dict[str, Any]


@dataclass
class Cnf:
    """A CNF with literal weights (variables 1-based, as DIMACS).

    Attributes:
        n_vars: Number of variables.
        clauses: The clauses.
        weights: Per leaf variable, P(variable true).
        top_constant: The top's value when it is constant (then the CNF is empty).
    """

    n_vars: int = 0
    clauses: list[list[int]] = field(default_factory=list)
    weights: dict[int, float] = field(default_factory=dict)
    top_constant: bool | None = None


class _Encoder(LeafReducer):
    """Tseitin encoding of a graph, with module and single-use leaves (module docstring)."""

    def __init__(self, graph: Graph, p_var: Sequence[float]) -> None:
        super().__init__(graph, p_var)
        self.clauses: list[list[int]] = []
        self.n_vars = 0
        self._true = 0

    def new_var(self) -> int:
        self.n_vars += 1
        return self.n_vars

    def new_leaf(self) -> int:
        return self.new_var()

    def true(self) -> int:
        if not self._true:
            self._true = self.new_var()
            self.clauses.append([self._true])
        return self._true

    def literal(self, ref: int, top: int) -> int:
        lit = self.node(abs(ref), top)
        return lit if ref > 0 else -lit

    def node(self, ref: int, top: int) -> int:
        out = self.known(ref, top)
        if out is not None:
            return out
        g = self.g
        i = g.gate_index(ref)
        op = g.gate_op[i]
        if op in ("and", "or"):
            out = self.and_or(op, self.reduced_inputs(ref, lambda a: self.literal(a, top)))
        elif op == "xor":
            ins = [self.literal(a, top) for a in g.gate_args[i]]
            out = ins[0]
            for x in ins[1:]:
                out = self.xor2(out, x)
        else:  # atleast / card
            ins = [self.literal(a, top) for a in g.gate_args[i]]
            k, k_max = g.gate_k[i]
            out = self.at_least(ins, k)
            if op == "card":
                out = self.and_or("and", [out, -self.at_least(ins, k_max + 1)])
        self.memo[ref] = out
        return out

    def and_or(self, op: str, ins: list[int]) -> int:
        o = self.new_var()
        if op == "and":
            self.clauses.extend([-o, x] for x in ins)
            self.clauses.append([o] + [-x for x in ins])
        else:
            self.clauses.extend([o, -x] for x in ins)
            self.clauses.append([-o, *ins])
        return o

    def xor2(self, a: int, b: int) -> int:
        o = self.new_var()
        self.clauses.extend([[-o, a, b], [-o, -a, -b], [o, -a, b], [o, a, -b]])
        return o

    def ite(self, c: int, t: int, e: int) -> int:
        o = self.new_var()
        self.clauses.extend([[-c, -t, o], [-c, t, -o], [c, -e, o], [c, e, -o]])
        return o

    def at_least(self, ins: list[int], k: int) -> int:
        """A literal for "at least k of ins" (k ≥ 1; more than len(ins): false)."""
        n = len(ins)
        t = self.true()
        row = [t] + [-t] * k  # row[j] = at least j of ins[i:], from i = n down to 0
        for i in range(n - 1, -1, -1):
            new = [t]
            for j in range(1, k + 1):
                new.append(-t if j > n - i else self.ite(ins[i], row[j - 1], row[j]))
            row = new
        return row[k]


def encode(graph: Graph, p_var: Sequence[float]) -> tuple[Cnf, dict[str, int]]:
    """The weighted CNF of a preprocessed graph (see the module docstring), and its sizes."""
    if isinstance(graph.top, bool):
        return Cnf(top_constant=graph.top), {}
    enc = _Encoder(graph, p_var)
    top = enc.literal(graph.top, abs(graph.top))
    enc.clauses.append([top])
    sizes = {
        "leaves": len(enc.probability_of),
        "cnf_vars": enc.n_vars,
        "clauses": len(enc.clauses),
        "module_leaves": enc.module_leaves,
        "inlined_modules": enc.inlined_modules,
    }
    return Cnf(enc.n_vars, enc.clauses, dict(enc.probability_of)), sizes


def count(cnf: Cnf) -> float:
    """The weighted model count of ``cnf`` (Ganak through ``pyganak``).

    Raises:
        AnalysisError: pyganak is not installed.
    """
    if cnf.top_constant is not None:
        return 1.0 if cnf.top_constant else 0.0
    try:
        from pyganak import WeightedCounter
    except ImportError as exc:  # pragma: no cover - a dependency of the distribution
        raise AnalysisError(f"the model counter pyganak (Ganak) is not available: {exc}") from exc
    c = WeightedCounter(verbose=0, seed=0, prec=PRECISION)
    c.new_vars(cnf.n_vars)
    c.add_clauses(cnf.clauses)
    for v, q in cnf.weights.items():
        c.set_lit_weight(v, float(q))
        c.set_lit_weight(-v, 1.0 - float(q))
    c.set_sampling_set(sorted(cnf.weights))
    return float(c.count())


def wmc_probability(model: FaultTreeModel, *, time_limit: float = 0.0) -> WmcResult:
    """The exact P(top) by weighted model counting (see the module docstring).

    Args:
        model: The model (every basic event needs a probability).
        time_limit: Wall-time budget of the count [s]; 0: unbounded. Under a limit the count
            runs in a forked child killed at the deadline (where ``os.fork`` exists).

    Raises:
        BudgetExceededError: The count did not finish within ``time_limit``.
        AnalysisError: Bad arguments, or the counter failed.
        ModelError: A basic event has no probability, or one outside [0, 1].
    """
    if time_limit < 0:
        raise AnalysisError(f"time_limit must be >= 0 (got {time_limit})")
    t0 = time.perf_counter()
    _, graph, p_var = event_graph(model)
    cnf, sizes = encode(graph, p_var)
    t1 = time.perf_counter()
    if time_limit and can_fork() and cnf.top_constant is None:
        try:
            p = run_forked(lambda: count(cnf), t0 + time_limit)
        except DeadlineError:
            raise BudgetExceededError(
                model.top, time_limit, 0, -1, time.perf_counter() - t0, method="wmc"
            ) from None
        except ChildError as exc:
            raise AnalysisError(
                f"top event {model.top!r}: the model counter failed: {exc}"
            ) from exc
    else:
        p = count(cnf)
    if not (math.isfinite(p) and -1e-12 <= p <= 1.0 + 1e-12):
        raise AnalysisError(f"top event {model.top!r}: the model count gave P = {p!r}")
    stats: dict[str, Any] = dict(sizes)
    stats.update(encode_time_s=round(t1 - t0, 3), count_time_s=round(time.perf_counter() - t1, 3))
    return WmcResult(model.top, min(1.0, max(0.0, p)), stats)


__all__ = ["Cnf", "WmcResult", "count", "encode", "wmc_probability"]
