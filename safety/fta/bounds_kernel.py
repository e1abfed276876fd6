"""Compiled kernels of :mod:`safety.fta.bounds` (numba; imported only when bounds are asked for).

The circuit is a coherent AND/OR graph over *leaves* (independent events with known
probabilities), gates in topological order (children first). A leaf is ``0..nv-1``, gate
``i`` is ``nv + i``. ``assign[v]`` is −1 (free), 0 or 1.

For every gate, under the partial assignment, :func:`evaluate` computes a lower and an upper
bound of its probability and the bit set of the free leaves it still depends on. The rules
rest on Harris's inequality (increasing events of independent variables are positively
correlated, Harris 1960; FKG 1971) and on independence of children with disjoint supports:

* AND: ``L = Π L_i`` (Harris: P(∩A_i) ≥ Π P(A_i)); ``U = Π_groups min_{i∈group} U_i``;
* OR: ``U = 1 − Π (1 − U_i)`` (Harris on the complements); ``L = 1 − Π_groups (1 − max L_i)``;

where the *groups* are the children linked through shared free leaves (children in different
groups depend on disjoint sets of independent leaves, hence are independent). When no two
children share a free leaf, both bounds are the exact independent formulas.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

F64 = NDArray[np.float64]
I64 = NDArray[np.int64]
I8 = NDArray[np.int8]
U64 = NDArray[np.uint64]

#: Most groups tracked per gate; further children fall into the last group (which only widens
#: the bounds, never invalidates them).
MAX_GROUPS = 64


@njit(cache=True)
def _leaf_value(v: int, assign: np.ndarray, p: np.ndarray) -> float:
    s = assign[v]
    if s == 1:
        return 1.0
    if s == 0:
        return 0.0
    return float(p[v])


@njit(cache=True)
def evaluate(
    nv: int,
    opc: I8,
    ptr: I64,
    idx: I64,
    p: F64,
    assign: I8,
    lo: F64,
    up: F64,
    fs: U64,
    linked: I64,
    gb: U64,
    gv: F64,
) -> None:
    """Bounds ``lo``/``up`` and free supports ``fs`` of every gate, under ``assign``.

    ``linked`` counts the children that joined an earlier child's group (0: the gate's bounds
    are the exact independent formulas).
    """
    ng = opc.shape[0]
    nw = fs.shape[1]
    for gi in range(ng):
        is_and = opc[gi] == 0
        for w in range(nw):
            fs[gi, w] = 0
        ngroups = 0
        kids = 0
        prod_l = 1.0  # AND: Π L_i
        log_q = 0.0  # OR: Σ log(1 − U_i) (log1p keeps small probabilities exact)
        const = -1
        for j in range(ptr[gi], ptr[gi + 1]):
            c = idx[j]
            if c < nv:
                cl = _leaf_value(c, assign, p)
                cu = cl
            else:
                cl = lo[c - nv]
                cu = up[c - nv]
            if is_and:
                if cu == 0.0:
                    const = 0
                    break
                if cl == 1.0:
                    continue
            else:
                if cl == 1.0:
                    const = 1
                    break
                if cu == 0.0:
                    continue
            kids += 1
            key = cu if is_and else cl
            # the groups this child's free support meets are merged into one
            first = -1
            k = 0
            while k < ngroups:
                hit = False
                if c < nv:
                    if assign[c] < 0:
                        hit = (gb[k, c // 64] >> np.uint64(c % 64)) & np.uint64(1) != 0
                else:
                    for w in range(nw):
                        if gb[k, w] & fs[c - nv, w]:
                            hit = True
                            break
                if not hit:
                    k += 1
                    continue
                if first < 0:
                    first = k
                    k += 1
                    continue
                for w in range(nw):
                    gb[first, w] |= gb[k, w]
                gv[first] = min(gv[first], gv[k]) if is_and else max(gv[first], gv[k])
                ngroups -= 1
                for w in range(nw):
                    gb[k, w] = gb[ngroups, w]
                gv[k] = gv[ngroups]
            if first < 0:
                if ngroups < MAX_GROUPS:
                    first = ngroups
                    ngroups += 1
                    for w in range(nw):
                        gb[first, w] = 0
                    gv[first] = key
                else:
                    first = MAX_GROUPS - 1
                    gv[first] = min(gv[first], key) if is_and else max(gv[first], key)
            else:
                gv[first] = min(gv[first], key) if is_and else max(gv[first], key)
            if c < nv:
                if assign[c] < 0:
                    bit = np.uint64(1) << np.uint64(c % 64)
                    gb[first, c // 64] |= bit
                    fs[gi, c // 64] |= bit
            else:
                for w in range(nw):
                    gb[first, w] |= fs[c - nv, w]
                    fs[gi, w] |= fs[c - nv, w]
            if is_and:
                prod_l *= cl
            else:
                log_q += math.log1p(-cu)
        if const >= 0 or kids == 0:
            v = float(const) if const >= 0 else (1.0 if is_and else 0.0)
            lo[gi] = v
            up[gi] = v
            linked[gi] = 0
            for w in range(nw):
                fs[gi, w] = 0
            continue
        grp = 1.0
        if is_and:
            for k in range(ngroups):
                grp *= gv[k]
            lo[gi] = prod_l
            up[gi] = grp
        else:
            log_g = 0.0
            for k in range(ngroups):
                log_g += math.log1p(-gv[k])
            lo[gi] = -math.expm1(log_g)
            up[gi] = -math.expm1(log_q)
        linked[gi] = kids - ngroups


@njit(cache=True)
def _child(c: int, nv: int, assign: I8, p: F64, lo: F64, up: F64) -> tuple[float, float]:
    if c < nv:
        x = _leaf_value(c, assign, p)
        return x, x
    return lo[c - nv], up[c - nv]


@njit(cache=True)
def _shared_leaf(nv: int, ptr: I64, idx: I64, g: int, assign: I8, fs: U64, rank: I64) -> int:
    """The highest-ranked free leaf in the supports of two children of gate ``g`` (−1: none)."""
    nw = fs.shape[1]
    best_v = -1
    best_r = -1
    for j in range(ptr[g], ptr[g + 1]):
        a = idx[j]
        for j2 in range(j + 1, ptr[g + 1]):
            b = idx[j2]
            if a < nv and b < nv:
                continue
            for w in range(nw):
                xa = fs[a - nv, w] if a >= nv else np.uint64(0)
                if a < nv and a // 64 == w and assign[a] < 0:
                    xa = np.uint64(1) << np.uint64(a % 64)
                xb = fs[b - nv, w] if b >= nv else np.uint64(0)
                if b < nv and b // 64 == w and assign[b] < 0:
                    xb = np.uint64(1) << np.uint64(b % 64)
                x = xa & xb
                while x:
                    low = x & (~x + np.uint64(1))
                    bit = 0
                    y = low
                    while y > np.uint64(1):
                        y >>= np.uint64(1)
                        bit += 1
                    v = w * 64 + bit
                    if rank[v] > best_r:
                        best_r = rank[v]
                        best_v = v
                    x ^= low
    return best_v


@njit(cache=True)
def pick(
    nv: int,
    opc: I8,
    ptr: I64,
    idx: I64,
    p: F64,
    assign: I8,
    lo: F64,
    up: F64,
    fs: U64,
    linked: I64,
    top: int,
    rank: I64,
) -> int:
    """The leaf to condition on next (−1: none).

    Walks down from the top towards the largest share of the gap ``U − L``; stops at a gate
    whose own rule loses more than any child passes up, and takes the most shared free leaf
    between two of its children.
    """
    g = top - nv
    while True:
        is_and = opc[g] == 0
        ind = 1.0  # the gate's bound had its children been independent
        for j in range(ptr[g], ptr[g + 1]):
            cl, cu = _child(idx[j], nv, assign, p, lo, up)
            ind *= cu if is_and else 1.0 - cl
        own = up[g] - ind if is_and else (1.0 - ind) - lo[g]  # (a heuristic: rounding is harmless)
        best = -1.0
        best_c = -1
        for j in range(ptr[g], ptr[g + 1]):
            c = idx[j]
            if c < nv:
                continue
            gap = up[c - nv] - lo[c - nv]
            if gap <= 0.0:
                continue
            sens = 1.0
            for j2 in range(ptr[g], ptr[g + 1]):
                if j2 != j:
                    cl, cu = _child(idx[j2], nv, assign, p, lo, up)
                    sens *= cu if is_and else 1.0 - cl
            if gap * sens > best:
                best = gap * sens
                best_c = c - nv
        if linked[g] > 0 and own >= best:
            v = _shared_leaf(nv, ptr, idx, g, assign, fs, rank)
            if v >= 0:
                return v
        if best_c < 0:
            return -1
        g = best_c


@njit(cache=True)
def search(
    nv: int,
    opc: I8,
    ptr: I64,
    idx: I64,
    p: F64,
    top: int,
    rank: I64,
    delta: float,
    max_nodes: int,
) -> tuple[float, float, int, int, int, bool]:
    """Depth-first Shannon expansion; a branch closes when ``mass · (U − L) ≤ delta``.

    Once ``max_nodes`` nodes are visited every open branch closes with its current bounds.
    Returns (lower, upper, nodes, leaves, inexact leaves, budget hit).
    """
    ng = opc.shape[0]
    nw = (nv + 63) // 64
    assign = -np.ones(nv, np.int8)
    lo = np.zeros(ng)
    up = np.zeros(ng)
    fs = np.zeros((ng, nw), np.uint64)
    linked = np.zeros(ng, np.int64)
    gb = np.zeros((MAX_GROUPS, nw), np.uint64)
    gv = np.zeros(MAX_GROUPS)
    var = np.zeros(nv + 1, np.int64)
    stage = np.zeros(nv + 1, np.int8)
    mass = np.zeros(nv + 2)
    mass[0] = 1.0
    depth = 0
    lo_sum = 0.0
    up_sum = 0.0
    lo_err = 0.0
    up_err = 0.0
    nodes = 0
    leaves = 0
    inexact = 0
    budget_hit = False
    descend = True
    while True:
        if descend:
            nodes += 1
            evaluate(nv, opc, ptr, idx, p, assign, lo, up, fs, linked, gb, gv)
            m = mass[depth]
            lt = lo[top - nv]
            ut = up[top - nv]
            v = -1
            if m * (ut - lt) > delta:
                if nodes < max_nodes:
                    v = pick(nv, opc, ptr, idx, p, assign, lo, up, fs, linked, top, rank)
                else:
                    budget_hit = True
            if v < 0:
                # Neumaier's compensated sums: millions of leaves, no drift
                x = m * lt
                t = lo_sum + x
                lo_err += (lo_sum - t) + x if abs(lo_sum) >= abs(x) else (x - t) + lo_sum
                lo_sum = t
                x = m * ut
                t = up_sum + x
                up_err += (up_sum - t) + x if abs(up_sum) >= abs(x) else (x - t) + up_sum
                up_sum = t
                leaves += 1
                if ut > lt:
                    inexact += 1
                descend = False
            else:
                var[depth] = v
                stage[depth] = 1
                assign[v] = 1
                mass[depth + 1] = m * p[v]
                depth += 1
                continue
        if depth == 0:
            break
        d = depth - 1
        v = var[d]
        if stage[d] == 1:
            stage[d] = 0
            assign[v] = 0
            mass[depth] = mass[d] * (1.0 - p[v])
            descend = True
        else:
            assign[v] = -1
            depth -= 1
    return lo_sum + lo_err, up_sum + up_err, nodes, leaves, inexact, budget_hit
