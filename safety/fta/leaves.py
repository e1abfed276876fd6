"""Independent *leaves* of a preprocessed graph, for the methods that work without one BDD.

The guaranteed bounds (:mod:`safety.fta.bounds`) and the model count (:mod:`safety.fta.wmc`)
both see the tree as a formula over independent leaves with known probabilities:

* a basic event;
* a module below the top (its sub-graph shares no event with the rest, Dutuit & Rauzy 1996),
  with its exact probability from its own BDD — a module whose BDD is out of reach within
  :data:`MODULE_TIME` stays inline;
* the single-use events of one AND/OR gate taken together: AND of literals with probabilities
  q_i is one event of probability Π q_i, OR one of 1 − Π (1 − q_i) (q = p, or 1 − p under NOT).

:class:`LeafReducer` keeps that registry; each method derives its own node builder from it.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Sequence

import numpy as np

from safety.fta.errors import BudgetExceededError
from safety.fta.formula import Graph, find_modules

#: Wall time allowed to each sub-module's own BDD [s]; a module over it stays inline.
MODULE_TIME = 5.0


class LeafReducer:
    """The leaf registry of a graph (see the module docstring).

    Subclasses give :meth:`new_leaf` (an id for the next leaf).

    Attributes:
        g: The graph.
        p_var: Per variable (basic event), its probability.
        modules: The graph's module gates (positive refs).
        uses: Per node, how many gate inputs refer to it.
        probability_of: Per leaf id, its probability.
        module_leaves: Modules turned into leaves; inlined_modules: those kept inline.
    """

    def __init__(self, graph: Graph, p_var: Sequence[float]) -> None:
        self.g = graph
        self.p_var = p_var
        self.modules, _ = find_modules(graph)
        self.uses = Counter(abs(a) for args in graph.gate_args for a in args)
        self.leaf_of: dict[tuple[str, int], int] = {}
        self.probability_of: dict[int, float] = {}
        self.module_leaves = 0
        self.inlined_modules = 0
        self.memo: dict[int, int] = {}

    def new_leaf(self) -> int:  # pragma: no cover - abstract
        """A fresh id for the next leaf (given by each subclass)."""
        raise NotImplementedError

    def leaf(self, key: tuple[str, int], prob: float) -> int:
        """The leaf for ``key`` (``("event", v)``, ``("module", ref)``, ``("group", ref)``)."""
        if key not in self.leaf_of:
            lid = self.new_leaf()
            self.leaf_of[key] = lid
            self.probability_of[lid] = prob
        return self.leaf_of[key]

    def event(self, var: int) -> int:
        """The leaf of basic event ``var`` (a positive variable ref)."""
        return self.leaf(("event", var), self.p_var[var - 1])

    def module(self, ref: int, top: int) -> int | None:
        """The leaf of module gate ``ref`` (not the top), or None: not a module, or inline."""
        if ref not in self.modules or ref == top:
            return None
        if ("module", ref) in self.leaf_of:
            return self.leaf_of[("module", ref)]
        from safety.fta.bdd import compile_bdd
        from safety.fta.probability import module_probabilities

        g = self.g
        sub = Graph(g.var_names, g.gate_op, g.gate_args, g.gate_k, ref)
        try:
            comp = compile_bdd(sub, time_limit=MODULE_TIME)
        except BudgetExceededError:
            self.inlined_modules += 1
            return None
        self.module_leaves += 1
        pm = float(module_probabilities(comp, np.asarray(self.p_var, dtype=float))[0])
        return self.leaf(("module", ref), pm)

    def known(self, ref: int, top: int) -> int | None:
        """The node of positive ref ``ref`` when it needs no building, else None.

        That is an event's leaf, a node built before (``memo``), or a module's leaf.
        """
        if ref <= self.g.nv:
            return self.event(ref)
        if ref in self.memo:
            return self.memo[ref]
        out = self.module(ref, top)
        if out is not None:
            self.memo[ref] = out
        return out

    def reduced_inputs(self, ref: int, build: Callable[[int], int]) -> list[int]:
        """The inputs of AND/OR gate ``ref`` as nodes, single-use events taken together.

        ``build(input)`` for each input that is not a single-use event, then the one leaf of its
        single-use events (a lone single-use event is built as it is).
        """
        g = self.g
        i = g.gate_index(ref)
        args = g.gate_args[i]
        single = [a for a in args if abs(a) <= g.nv and self.uses[abs(a)] == 1]
        out = [build(a) for a in args if a not in single]
        if len(single) == 1:
            out.append(build(single[0]))
        elif single:
            q = [self.p_var[a - 1] if a > 0 else 1.0 - self.p_var[-a - 1] for a in single]
            pq = math.prod(q) if g.gate_op[i] == "and" else 1.0 - math.prod(1.0 - x for x in q)
            out.append(self.leaf(("group", ref), pq))
        return out


__all__ = ["MODULE_TIME", "LeafReducer"]
