"""What a cut-set family says, read off its ZDD without listing it (compiled with numba).

Imported only when cut sets are computed. Node ids of a :class:`~safety.fta.zdd.Zdd` are a
topological order (children first), so every pass below is one loop over the ids up to the
root, restricted to the nodes the root reaches:

* the count by order: a per-node vector ``count[a][k]`` = number of sets of order k;
* the rare-event sum W(p) = Σ_C Π_{e∈C} p_e: ``W(a) = p_v·W(hi) + W(lo)``;
* the best product below each node, ``Q(a) = max(p_v·Q(hi), Q(lo))``, which bounds a
  best-first search that lists the N most probable sets without visiting the others;
* the occurrences of each event and, for SCRAM's rare-event importance, the sums
  Σ_{C∋e} Π_{u∈C∖e} p_u, from the number (or weight) of root paths reaching each node;
* the MCUB 1 − Π_C (1 − P_C): the sets with P_C ≥ :data:`MCUB_SPLIT` are listed (they are
  few: the search is bounded by Q), and for the others log Π (1 − P_C) = −Σ_k W(p^k)/k,
  summed until the terms fall below double precision (:data:`MCUB_TERMS`).

With a probability cutoff the kept sets are not a ZDD family; they are then visited one by
one (pruned by Q), in compiled code, and nothing is stored unless they are to be listed.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import NDArray

from safety.fta.errors import AnalysisError
from safety.fta.zdd import Zdd
from safety.fta.zdd_table import BASE, EMPTY, Tables

F64 = NDArray[np.float64]
I64 = NDArray[np.int64]

#: Products at least this probable enter the MCUB one by one; the others through the series.
MCUB_SPLIT = 0.125
#: Terms of the series −Σ_k W(p^k)/k: MCUB_SPLIT^(k−1)/k < 1e-17 relative beyond them.
MCUB_TERMS = 20
#: Counts are exact integers below this (int64); a larger family is refused.
COUNT_LIMIT = 2.0**62


@njit(cache=True)
def _reach(Z: Tables, root: int) -> NDArray[np.bool_]:
    hi, lo = Z[1], Z[2]
    seen = np.zeros(max(root, BASE) + 1, dtype=np.bool_)
    seen[root] = True
    for a in range(root, BASE, -1):
        if seen[a]:
            seen[hi[a]] = True
            seen[lo[a]] = True
    return seen


@njit(cache=True)
def max_order(Z: Tables, root: int) -> int:
    """The largest set size in the family (−1 for the empty family)."""
    seen = _reach(Z, root)
    hi, lo = Z[1], Z[2]
    m = np.full(len(seen), -1, dtype=np.int64)
    m[BASE] = 0
    for a in range(BASE + 1, len(seen)):
        if seen[a]:
            h = m[hi[a]] + 1 if m[hi[a]] >= 0 else -1
            m[a] = max(h, m[lo[a]])
    return int(m[root]) if root > EMPTY else -1


@njit(cache=True)
def count_by_order(Z: Tables, root: int, width: int) -> tuple[I64, float]:
    """Sets of each order 0..width−1, and their total as a float (to detect overflow)."""
    seen = _reach(Z, root)
    hi, lo = Z[1], Z[2]
    n = len(seen)
    slot = np.full(n, -1, dtype=np.int64)
    k = 0
    for a in range(n):
        if seen[a] or a <= BASE:
            slot[a] = k
            k += 1
    cnt = np.zeros((k, width), dtype=np.int64)
    total = np.zeros(n, dtype=np.float64)
    cnt[slot[BASE], 0] = 1
    total[BASE] = 1.0
    for a in range(BASE + 1, n):
        if seen[a]:
            s, h, low = slot[a], slot[hi[a]], slot[lo[a]]
            for j in range(width):
                cnt[s, j] = cnt[low, j]
            for j in range(width - 1):
                cnt[s, j + 1] += cnt[h, j]
            total[a] = total[hi[a]] + total[lo[a]]
    return cnt[slot[root]].copy(), total[root]


@njit(cache=True)
def weighted_sum(Z: Tables, root: int, p: F64) -> float:
    """Σ over the sets of Π p[v] (the rare-event sum, uncapped)."""
    seen = _reach(Z, root)
    var, hi, lo = Z[0], Z[1], Z[2]
    w = np.zeros(len(seen))
    w[BASE] = 1.0
    for a in range(BASE + 1, len(seen)):
        if seen[a]:
            w[a] = p[var[a]] * w[hi[a]] + w[lo[a]]
    return float(w[root]) if root > EMPTY else 0.0


@njit(cache=True)
def best_below(Z: Tables, root: int, p: F64) -> F64:
    """Per node: the largest product of p over its sets (−1 for the empty family)."""
    seen = _reach(Z, root)
    var, hi, lo = Z[0], Z[1], Z[2]
    q = np.full(len(seen), -1.0)
    q[BASE] = 1.0
    for a in range(BASE + 1, len(seen)):
        if seen[a]:
            h = p[var[a]] * q[hi[a]] if q[hi[a]] >= 0.0 else -1.0
            q[a] = max(h, q[lo[a]])
    return q


@njit(cache=True)
def occurrences(Z: Tables, root: int, p: F64, nlev: int) -> tuple[I64, F64]:
    """Per level: sets containing it, and Σ over those sets of the product of the others' p."""
    seen = _reach(Z, root)
    var, hi, lo = Z[0], Z[1], Z[2]
    n = len(seen)
    cnt = np.zeros(n, dtype=np.int64)
    w = np.zeros(n)
    cnt[BASE], w[BASE] = 1, 1.0
    for a in range(BASE + 1, n):
        if seen[a]:
            cnt[a] = cnt[hi[a]] + cnt[lo[a]]
            w[a] = p[var[a]] * w[hi[a]] + w[lo[a]]
    paths = np.zeros(n, dtype=np.int64)
    weight = np.zeros(n)
    occ = np.zeros(nlev, dtype=np.int64)
    on = np.zeros(nlev)
    if root <= BASE:
        return occ, on
    paths[root], weight[root] = 1, 1.0
    for a in range(root, BASE, -1):  # parents before children
        if seen[a] and paths[a]:
            v = var[a]
            occ[v] += paths[a] * cnt[hi[a]]
            on[v] += weight[a] * w[hi[a]]
            paths[hi[a]] += paths[a]
            paths[lo[a]] += paths[a]
            weight[hi[a]] += weight[a] * p[v]
            weight[lo[a]] += weight[a]
    return occ, on


@njit(cache=True)
def scan(
    Z: Tables,
    root: int,
    p: F64,
    best: F64,
    cutoff: float,
    nlev: int,
    width: int,
    out: I64,
    powers: int,
) -> tuple[I64, float, float, I64, F64, I64, F64, F64]:
    """Visit the sets with product ≥ cutoff, depth first, pruned by ``best``.

    Returns:
        (counts by order, Σ P, Σ log(1 − P), occurrences per level, Σ over the sets holding a
        level of the others' product, then — when ``out`` is not empty — the levels of the
        sets visited back to back in ``out`` with the end offset of each set, and their P).
    """
    var, hi, lo = Z[0], Z[1], Z[2]
    by_order = np.zeros(width, dtype=np.int64)
    occ = np.zeros(nlev, dtype=np.int64)
    on = np.zeros(nlev)
    collect = len(out) > 0
    ends = np.zeros(len(out) + 1 if collect else 0, dtype=np.int64)
    qs = np.zeros(len(out) + 1 if collect else 0)
    psum = np.zeros(powers + 1)
    re_sum, log_keep, n_sets, used = 0.0, 0.0, 0, 0
    # the stack of branches still to visit: node, path length and product when taken
    st_node = np.zeros(width + 64, dtype=np.int64)
    st_len = np.zeros(width + 64, dtype=np.int64)
    st_q = np.zeros(width + 64)
    path = np.zeros(width + 1, dtype=np.int64)
    top = 0
    a, depth, q = root, 0, 1.0
    while True:
        while a > BASE and q * best[a] >= cutoff:
            if top == len(st_node):
                st_node = np.concatenate((st_node, st_node))
                st_len = np.concatenate((st_len, st_len))
                st_q = np.concatenate((st_q, st_q))
            st_node[top], st_len[top], st_q[top] = lo[a], depth, q
            top += 1
            v = var[a]
            path[depth] = v
            depth += 1
            q *= p[v]
            a = hi[a]
        if a == BASE and q >= cutoff:
            by_order[depth] += 1
            re_sum += q
            log_keep += math.log1p(-q) if q < 1.0 else -math.inf
            qk = 1.0
            for k in range(1, powers + 1):
                qk *= q
                psum[k] += qk
            for i in range(depth):
                v = path[i]
                occ[v] += 1
                rest = 1.0
                for j in range(depth):
                    if j != i:
                        rest *= p[path[j]]
                on[v] += rest
            if collect:
                for i in range(depth):
                    out[used + i] = path[i]
                used += depth
                ends[n_sets] = used
                qs[n_sets] = q
            n_sets += 1
        if top == 0:
            break
        top -= 1
        a, depth, q = st_node[top], st_len[top], st_q[top]
        if a <= EMPTY or best[a] < 0.0:
            a = EMPTY
    return by_order, re_sum, log_keep, occ, on, ends[:n_sets], qs[:n_sets], psum


@dataclass(frozen=True)
class Summary:
    """The cut sets of one family, as counted and listed.

    Attributes:
        count: Number of sets counted (those with P ≥ cutoff).
        by_order: Counts per order 0, 1, … (index 0 counts the empty set).
        dropped: Sets below the cutoff (not counted).
        rare_event: Σ P over the sets counted (uncapped), or ``None`` without probabilities.
        log_mcub_complement: log Π (1 − P) over the sets counted.
        listed: The sets listed: (levels, P), most probable first.
        occurrence: Per level, the sets counted that hold it.
        others: Per level, Σ over those sets of the product of their other events' P.
    """

    count: int
    by_order: tuple[int, ...]
    dropped: int
    rare_event: float
    log_mcub_complement: float
    listed: tuple[tuple[tuple[int, ...], float], ...]
    occurrence: I64
    others: F64


def summarise(zdd: Zdd, root: int, p: F64, nlev: int, cutoff: float, listed: int) -> Summary:
    """Count, sum and list the sets of ``root`` (all of them when ``listed`` is 0)."""
    Z = zdd.tables
    width = max_order(Z, root) + 1
    if width <= 0:
        return Summary(0, (), 0, 0.0, 0.0, (), np.zeros(nlev, np.int64), np.zeros(nlev))
    counts, total = count_by_order(Z, root, width)
    if total >= COUNT_LIMIT:
        raise AnalysisError(f"{total:.3g} cut sets: more than can be counted exactly")
    best = best_below(Z, root, p)
    if cutoff > 0.0 or listed == 0:
        n_out = int((counts * np.arange(width)).sum()) if listed == 0 else 0
        out = np.zeros(max(n_out, 1 if listed == 0 else 0), dtype=np.int64)
        by, re_sum, log_keep, occ, on, ends, qs, _ = scan(
            Z, root, p, best, cutoff, nlev, width, out if listed == 0 else out[:0], 0
        )
        kept = int(by.sum())
        shown: tuple[tuple[tuple[int, ...], float], ...] = ()
        if listed == 0:
            starts = np.concatenate(([0], ends))[:-1]
            sets = [
                (tuple(out[s:e].tolist()), float(q))
                for s, e, q in zip(starts, ends, qs, strict=True)
            ]
            sets.sort(key=lambda t: (-t[1], len(t[0]), t[0]))
            shown = tuple(sets)
        else:
            shown = top_sets(zdd, root, p, best, listed, cutoff)
        return Summary(
            kept, tuple(by.tolist()), int(counts.sum()) - kept, re_sum, log_keep, shown, occ, on
        )
    occ, on = occurrences(Z, root, p, nlev)
    return Summary(
        int(counts.sum()),
        tuple(counts.tolist()),
        0,
        weighted_sum(Z, root, p),
        _log_mcub_complement(zdd, root, p, best, nlev),
        top_sets(zdd, root, p, best, listed, 0.0),
        occ,
        on,
    )


def _log_mcub_complement(zdd: Zdd, root: int, p: F64, best: F64, nlev: int) -> float:
    """Log Π_C (1 − P_C) over every set C of root."""
    if best[root] >= 1.0:
        return -math.inf
    Z = zdd.tables
    width = max_order(Z, root) + 1
    _, _, log_high, _, _, _, _, high = scan(
        Z, root, p, best, MCUB_SPLIT, nlev, width, np.zeros(0, np.int64), MCUB_TERMS
    )
    out = log_high
    for k in range(1, MCUB_TERMS + 1):
        rest = weighted_sum(Z, root, p**k) - float(high[k])
        out -= max(rest, 0.0) / k
    return out


def top_sets(
    zdd: Zdd, root: int, p: F64, best: F64, n: int, cutoff: float
) -> tuple[tuple[tuple[int, ...], float], ...]:
    """The n most probable sets (P ≥ cutoff), by a best-first search bounded by ``best``.

    A state is a branch of the ZDD with the product so far; its key, that product times the
    best product below, is the probability of the best set it leads to, so every state taken
    from the queue leads to a set and the search takes O(n · depth) steps. Ties go to the
    state queued first (a deterministic order); the sets are returned most probable first,
    then by order and levels.
    """
    var, hi, lo = zdd.var, zdd.hi, zdd.lo
    heap: list[tuple[float, int, int, float, tuple[int, ...]]] = []
    seq = 0
    if root > EMPTY and best[root] >= 0.0 and best[root] >= cutoff:
        heap.append((-float(best[root]), 0, root, 1.0, ()))
    found: list[tuple[tuple[int, ...], float]] = []
    while heap and len(found) < n:
        _, _, a, q, prefix = heapq.heappop(heap)
        if a == BASE:
            found.append((prefix, q))
            continue
        v = int(var[a])
        h, low = int(hi[a]), int(lo[a])
        qh = q * float(p[v])
        for node, qq, pre in ((h, qh, (*prefix, v)), (low, q, prefix)):
            b = float(best[node]) if node > EMPTY else -1.0
            if b >= 0.0 and qq * b >= cutoff:
                seq += 1
                heapq.heappush(heap, (-(qq * b), seq, node, qq, pre))
    found.sort(key=lambda t: (-t[1], len(t[0]), t[0]))
    return tuple(found)


__all__ = ["MCUB_SPLIT", "MCUB_TERMS", "Summary", "summarise", "top_sets"]
