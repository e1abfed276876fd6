"""The ZDD (zero-suppressed decision diagram) of cut-set families, compiled with numba.

Imported only when cut sets are computed (never by ``import safety``). Nodes are ints: 0 is
the empty family ∅, 1 the unit family {∅}; an internal node ``(v, hi, lo)`` is the family
lo ∪ {s ∪ {v} : s ∈ hi}, variables ordered by increasing level. Children are created before
their parents, so node ids are a topological order (used by :mod:`~safety.fta.cut_sets`).
The tables are flat arrays (:mod:`~safety.fta.zdd_table`); the operations one compiled,
iterative engine (:mod:`~safety.fta.zdd_ops`), which doubles the arrays when they fill;
:class:`Zdd` holds them between operations.

Minimal cut sets come from a BDD by Rauzy's minimal-solutions recursion (Rauzy 1993),

    minsol(ite(x, f1, f0)) = minsol(f0) ∪ x · without(minsol(f1), minsol(f0)),

where ``without(F, G)`` drops from F every set that includes a set of G. It holds for any
Boolean function (the minimal solutions of a non-coherent function drop its negative
literals, as SCRAM's "MCS" do) and truncates exactly by order: the sets of order ≤ L of
minsol(f) only need the sets of order ≤ L of the sub-results. A module proxy variable counts
as the smallest order of its module's cut sets, and is then replaced by them
(:meth:`Zdd.substitute`).

CUDD's own ZDDs (``dd.cudd_zdd``) offer union, intersection, difference, ite and cofactors,
but no subsumption operation (``without``), no order-truncated product and no minimisation,
the operations this algorithm is made of; hence this kernel.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from safety.fta import zdd_ops as ops
from safety.fta.zdd_table import (
    BASE,
    EMPTY,
    MAX_LIMIT,
    N_USED,
    TERMINAL_VAR,
    Tables,
    has_empty,
    mk,
)

I32 = NDArray[np.int32]
I64 = NDArray[np.int64]


class Zdd:
    """A ZDD manager: the node arrays, the unique table and the computed table.

    Args:
        capacity: Initial number of nodes (the arrays double when full).
    """

    def __init__(self, capacity: int = 1 << 16) -> None:
        self._gen = 0
        self._alloc(max(4, capacity))
        self.var[:2] = TERMINAL_VAR
        self.hi[:2] = 0
        self.lo[:2] = 0
        self.meta[N_USED] = 2
        self.empty[:2] = (0, 1)
        self._no_bdd = tuple(np.zeros(1, np.int64) for _ in range(8))

    def _alloc(self, cap: int) -> None:
        self.var: I32 = np.empty(cap, dtype=np.int32)
        self.hi: I32 = np.empty(cap, dtype=np.int32)
        self.lo: I32 = np.empty(cap, dtype=np.int32)
        self.unique: I32 = np.full(2 * cap, -1, dtype=np.int32)
        ccap = 1 << max(16, (cap - 1).bit_length())
        self.key1: I64 = np.full(ccap, -1, dtype=np.int64)
        self.key2: I64 = np.full(ccap, -1, dtype=np.int64)
        self.value: I32 = np.zeros(ccap, dtype=np.int32)
        self.meta: I64 = np.zeros(2, dtype=np.int64)
        self.empty: NDArray[np.int8] = np.zeros(cap, dtype=np.int8)

    @property
    def tables(self) -> Tables:
        """The arrays the kernels take (:mod:`~safety.fta.zdd_table`)."""
        return (
            self.var,
            self.hi,
            self.lo,
            self.unique,
            self.key1,
            self.key2,
            self.value,
            self.meta,
            self.empty,
        )

    def _store(self, Z: Tables) -> None:
        self.var, self.hi, self.lo, self.unique, self.key1, self.key2, self.value, _, self.empty = Z

    def _run(self, op: int, f: int, g: int = 0, lim: int = 0, sub: I64 | None = None) -> int:
        params = sub if sub is not None else np.zeros(4, np.int64)
        r, Z = ops.apply(self.tables, self._no_bdd, params, op, f, g, lim)
        self._store(Z)
        return int(r)

    @property
    def size(self) -> int:
        """Number of nodes created (terminals excluded)."""
        return int(self.meta[N_USED]) - 2

    def var_set(self, v: int) -> int:
        """The family {{v}}."""
        if self.meta[N_USED] + 2 > len(self.var):
            self.var, self.hi, self.lo, self.unique, self.empty = ops.grow(
                self.var, self.hi, self.lo, self.empty, int(self.meta[N_USED])
            )
        return int(mk(self.tables, v, BASE, EMPTY))

    def has_empty(self, f: int) -> bool:
        """Whether ∅ ∈ f."""
        return bool(has_empty(self.tables, f))

    def union(self, f: int, g: int) -> int:
        """F ∪ g."""
        return self._run(ops.UNION, f, g)

    def without(self, f: int, g: int) -> int:
        """Sets of f that include no set of g."""
        return self._run(ops.WITHOUT, f, g)

    def minimal(self, f: int) -> int:
        """The minimal sets of f."""
        return self._run(ops.MINIMAL, f)

    def product(self, f: int, g: int, limit: int) -> int:
        """{a ∪ b : a ∈ f, b ∈ g, |a ∪ b| ≤ limit} (not minimised)."""
        return self._run(ops.PRODUCT, f, g, min(limit, MAX_LIMIT))

    def truncate(self, f: int, limit: int) -> int:
        """Sets of f of order ≤ limit."""
        return self._run(ops.TRUNCATE, f, 0, min(limit, MAX_LIMIT))

    def min_order(self, f: int) -> int:
        """Smallest set size in f (``MAX_LIMIT`` for the empty family)."""
        return self._run(ops.MIN_ORDER, f)

    def substitute(self, f: int, proxy: int, g: int, limit: int) -> int:
        """Replace the variable ``proxy`` in the sets of f by each set of g (order ≤ limit)."""
        self._gen += 1
        sub = np.array([proxy, g, self.min_order(g), self._gen], dtype=np.int64)
        return self._run(ops.SUBSTITUTE, f, 0, min(limit, MAX_LIMIT), sub)

    def minsol(self, bdd: Any, weight: list[int], limit: int) -> int:
        """Minimal solutions of order ≤ ``limit`` of an exported BDD (weights per level)."""
        from safety.fta.probability import layers

        lay = layers(bdd)
        w = np.asarray(weight, dtype=np.int64)
        most, pos, neg = order_bounds(lay, w)
        empty_at = np.asarray(bdd.empty_at, dtype=np.int64)
        B = (lay.level, lay.hi, lay.lo, empty_at, most, pos, neg, w)
        r, Z = ops.apply(
            self.tables, B, np.zeros(4, np.int64), ops.MINSOL, bdd.root, 0, min(limit, MAX_LIMIT)
        )
        self._store(Z)
        return int(r)


def order_bounds(lay: Any, w: I64) -> tuple[I64, I64, I64]:
    """Order bounds per BDD node, level by level with numpy.

    Returns:
        (an upper bound on the order of the node's solutions, the least order of the minimal
        solutions of the node's function, the same for its complement).
    """
    n = len(lay.level)
    inf = 1 << 40
    most = np.zeros(n, dtype=np.int64)
    pos = np.full(n, inf, dtype=np.int64)
    neg = np.full(n, inf, dtype=np.int64)
    pos[0] = 0  # the terminal true has the empty solution; its complement none
    for grp in lay.groups:
        h, lo = lay.hi[grp], lay.lo[grp]
        hn, ln = h >> 1, lo >> 1
        hc, lc = (h & 1).astype(bool), (lo & 1).astype(bool)
        wl = w[lay.level[grp]]
        most[grp] = np.maximum(wl + most[hn], most[ln])
        pos[grp] = np.minimum(wl + np.where(hc, neg[hn], pos[hn]), np.where(lc, neg[ln], pos[ln]))
        neg[grp] = np.minimum(wl + np.where(hc, pos[hn], neg[hn]), np.where(lc, pos[ln], neg[ln]))
    return most, pos, neg


__all__ = ["BASE", "EMPTY", "MAX_LIMIT", "Zdd", "order_bounds"]
