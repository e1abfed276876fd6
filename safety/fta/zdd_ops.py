"""The ZDD's set operations, compiled with numba as one iterative engine (no recursion).

Each operation is written as the recursion it is (below), but runs on an explicit stack of
frames, so that neither Python's recursion limit nor the C stack bounds the depth of a tree
(and numba caches the compiled code, which it cannot do for recursive functions):

* ``union(f, g)`` = f ∪ g;
* ``without(f, g)``: the sets of f that include no set of g (Rauzy 1993);
* ``minimal(f)``: the minimal sets of f, ``mk(v, without(minimal(hi), low), low)`` with
  ``low = minimal(lo)``;
* ``minsol(e, L)``: Rauzy's minimal solutions of order ≤ L of a BDD edge
  ``ite(x, f1, f0)``: ``minsol(f0) ∪ x · without(minsol(f1), minsol(f0))``, with order bounds
  per BDD node that cut the recursion (:func:`safety.fta.zdd.order_bounds`);
* ``product(f, g, L)``: {s ∪ t : s ∈ f, t ∈ g, |s ∪ t| ≤ L};
* ``truncate(f, L)``;
* ``substitute(f, L)``: the sets of f with the proxy variable replaced by each set of g.

A frame is ``(op, f, g, lim, stage, t, key)``: the operation, its operands, where it resumes
after the call it made (``stage``), one saved partial result (``t``) and its cache key. A
call pushes a frame; a return pops it and leaves its result in ``ret`` for the caller.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit

from safety.fta.zdd_table import (
    BASE,
    EMPTY,
    HI,
    LO,
    N_USED,
    ORDER_CAP,
    VAR,
    Tables,
    cache_get,
    cache_key,
    cache_put,
    least,
    make,
    mix,
    most,
)

#: The engine's operation codes (the kind of a computed-table entry).
UNION = 1
WITHOUT = 2
MINSOL = 3
PRODUCT = 4
SUBSTITUTE = 5
TRUNCATE = 6
MINIMAL = 8
_OP, _F, _G, _LIM, _STAGE, _T, _KEY = range(7)


@njit(cache=True)
def apply(
    Z: Tables, B: Tables, P: np.ndarray, op: int, f: int, g: int, lim: int
) -> tuple[int, Tables]:
    """Run one operation; return its result and the tables (new arrays if they grew).

    ``B`` is the BDD of ``minsol`` (level, then, else, value on ∅, order bounds, weights,
    the largest limit per edge),
    ``P`` the proxy level, its family, that family's least order and a cache tag of
    ``substitute``.
    """
    node, unique, cache, meta = Z
    level, bhi, blo, empty_at, bmost, least_pos, least_neg, weight, ltop = B
    mkey = np.full(1 << 10 if op != MINSOL else 4 * _pow2(len(level)), -1, dtype=np.int64)
    mval = np.zeros(len(mkey), dtype=np.int32)
    mcount = 0
    proxy, gsub, gmin, gen = P[0], P[1], P[2], P[3]
    fr = np.zeros(64 * 7, dtype=np.int64)  # the frames back to back
    b = 0  # the offset of the running frame
    fr[b + _OP], fr[b + _F], fr[b + _G], fr[b + _LIM] = op, f, g, lim
    ret = EMPTY
    while b >= 0:
        if meta[N_USED] + 2 > len(node):  # room for the node this step may make
            node, unique = grow(node, meta[N_USED])
            cache = regrow_cache(cache, 2 * len(cache))
        o, f, g, lim, st = fr[b + _OP], fr[b + _F], fr[b + _G], fr[b + _LIM], fr[b + _STAGE]
        r = -1  # the frame's result, once known
        co, cf, cg, cl = 0, 0, 0, 0  # the call it makes (co > 0)
        if o == UNION:
            if st == 0:
                if f == EMPTY or f == g:  # noqa: SIM109 - plain comparisons compile best
                    r = g
                elif g == EMPTY:
                    r = f
                else:
                    if f > g:
                        f, g = g, f
                        fr[b + _F], fr[b + _G] = f, g
                    fr[b + _KEY] = cache_key(UNION, f, 0)
                    r = cache_get(cache, fr[b + _KEY], g)
                    if r < 0:
                        if node[f, VAR] < node[g, VAR]:
                            fr[b + _STAGE], co, cf, cg = 1, UNION, node[f, LO], g
                        elif node[g, VAR] < node[f, VAR]:
                            fr[b + _STAGE], co, cf, cg = 2, UNION, f, node[g, LO]
                        else:
                            fr[b + _STAGE], co, cf, cg = 3, UNION, node[f, HI], node[g, HI]
            elif st == 1:
                r = make(node, unique, meta, node[f, VAR], node[f, HI], ret)
            elif st == 2:
                r = make(node, unique, meta, node[g, VAR], node[g, HI], ret)
            elif st == 3:
                fr[b + _T], fr[b + _STAGE], co, cf, cg = ret, 4, UNION, node[f, LO], node[g, LO]
            else:
                r = make(node, unique, meta, node[f, VAR], fr[b + _T], ret)
            if st > 0 and r >= 0:
                cache_put(cache, meta, fr[b + _KEY], g, r)
        elif o == WITHOUT:
            if st == 0:
                while node[g, VAR] < node[f, VAR]:  # g's first variables are in no set of f
                    g = node[g, LO]
                fr[b + _G] = g
                if g == EMPTY or least(node, g) > most(node, f):  # g's sets all longer
                    r = f
                elif least(node, g) == 0 or f == g:  # ∅ ∈ g, or every set of f includes itself
                    r = EMPTY
                else:
                    fr[b + _KEY] = cache_key(WITHOUT, f, 0)
                    r = cache_get(cache, fr[b + _KEY], g)
                    if r < 0:
                        if node[f, VAR] < node[g, VAR]:
                            fr[b + _STAGE], co, cf, cg = 1, WITHOUT, node[f, HI], g
                        else:
                            fr[b + _STAGE], co, cf, cg = 3, WITHOUT, node[f, HI], node[g, HI]
            elif st == 1:
                fr[b + _T], fr[b + _STAGE], co, cf, cg = ret, 2, WITHOUT, node[f, LO], g
            elif st == 3:
                fr[b + _STAGE], co, cf, cg = 4, WITHOUT, ret, node[g, LO]
            elif st == 4:
                fr[b + _T], fr[b + _STAGE], co, cf, cg = ret, 5, WITHOUT, node[f, LO], node[g, LO]
            else:  # 2, 5
                r = make(node, unique, meta, node[f, VAR], fr[b + _T], ret)
                cache_put(cache, meta, fr[b + _KEY], g, r)
        elif o == MINIMAL:
            if st == 0:
                if f <= BASE:
                    r = f
                else:
                    fr[b + _KEY] = cache_key(MINIMAL, f, 0)
                    r = cache_get(cache, fr[b + _KEY], 0)
                    if r < 0:
                        fr[b + _STAGE], co, cf = 1, MINIMAL, node[f, LO]
            elif st == 1:
                fr[b + _T], fr[b + _STAGE], co, cf = ret, 2, MINIMAL, node[f, HI]
            elif st == 2:
                fr[b + _STAGE], co, cf, cg = 3, WITHOUT, ret, fr[b + _T]
            else:
                r = make(node, unique, meta, node[f, VAR], ret, fr[b + _T])
                cache_put(cache, meta, fr[b + _KEY], 0, r)
        elif o == MINSOL:
            u, c = f >> 1, f & 1
            if st == 0:
                if u == 0:
                    r = EMPTY if c else BASE
                elif lim == 0:  # only the empty set can remain
                    r = BASE if empty_at[u] ^ c else EMPTY
                elif (least_neg[u] if c else least_pos[u]) > lim:  # none short enough
                    r = EMPTY
                else:
                    lim = min(lim, bmost[u])
                    fr[b + _LIM] = lim
                    key = cache_key(MINSOL, f, lim)
                    fr[b + _KEY] = key
                    mask = len(mkey) - 1
                    i = mix(key, 0) & mask
                    while mkey[i] >= 0:
                        if mkey[i] == key:
                            r = mval[i]
                            break
                        i = (i + 1) & mask
                    if r < 0 and lim < ltop[f]:  # truncate the family of the largest limit
                        fr[b + _STAGE], co, cf, cl = 4, MINSOL, f, ltop[f]
                    elif r < 0:
                        fr[b + _STAGE], co, cf, cl = 1, MINSOL, blo[u] ^ c, lim
            elif st == 4:
                fr[b + _STAGE], co, cf, cl = 5, TRUNCATE, ret, lim
            elif st == 5:
                r = ret
            elif st == 1:
                fr[b + _T] = ret
                w = weight[level[u]]
                if w <= lim:
                    fr[b + _STAGE], co, cf, cl = 2, MINSOL, bhi[u] ^ c, lim - w
                else:
                    r = ret
            elif st == 2:
                fr[b + _STAGE], co, cf, cg = 3, WITHOUT, ret, fr[b + _T]
            else:
                r = make(node, unique, meta, level[u], ret, fr[b + _T])
            if st > 0 and r >= 0:  # the memo is exact: a lost entry would repeat a sub-BDD
                if 2 * (mcount + 1) > len(mkey):
                    mkey, mval = regrow_memo(mkey, mval)
                mask = len(mkey) - 1
                i = mix(fr[b + _KEY], 0) & mask
                while mkey[i] >= 0:
                    i = (i + 1) & mask
                mkey[i], mval[i] = fr[b + _KEY], r
                mcount += 1
        elif o == PRODUCT:
            if st == 0:
                if f == EMPTY or g == EMPTY or least(node, f) + least(node, g) > lim:
                    r = EMPTY  # (every union too long)
                elif f == BASE and g == BASE:
                    r = BASE
                else:
                    if node[f, VAR] > node[g, VAR] or (node[f, VAR] == node[g, VAR] and f > g):
                        f, g = g, f
                        fr[b + _F], fr[b + _G] = f, g
                    fr[b + _KEY] = cache_key(PRODUCT, f, lim)
                    r = cache_get(cache, fr[b + _KEY], g)
                    if r < 0:
                        if node[f, VAR] == node[g, VAR]:
                            fr[b + _STAGE], co, cf, cg, cl = (
                                1,
                                PRODUCT,
                                node[f, HI],
                                node[g, HI],
                                lim - 1,
                            )
                        elif lim > 0:
                            fr[b + _STAGE], co, cf, cg, cl = 7, PRODUCT, node[f, HI], g, lim - 1
                        else:
                            fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = (
                                EMPTY,
                                6,
                                PRODUCT,
                                node[f, LO],
                                g,
                                lim,
                            )
            elif st == 1:
                fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = (
                    ret,
                    2,
                    PRODUCT,
                    node[f, HI],
                    node[g, LO],
                    lim - 1,
                )
            elif st == 2:
                fr[b + _STAGE], co, cf, cg = 3, UNION, fr[b + _T], ret
            elif st == 3:
                fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = (
                    ret,
                    4,
                    PRODUCT,
                    node[f, LO],
                    node[g, HI],
                    lim - 1,
                )
            elif st == 4:
                fr[b + _STAGE], co, cf, cg = 5, UNION, fr[b + _T], ret
            elif st == 5:
                fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = (
                    ret,
                    6,
                    PRODUCT,
                    node[f, LO],
                    node[g, LO],
                    lim,
                )
            elif st == 7:
                fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = ret, 6, PRODUCT, node[f, LO], g, lim
            else:  # 6
                r = make(node, unique, meta, node[f, VAR], fr[b + _T], ret)
                cache_put(cache, meta, fr[b + _KEY], g, r)
        elif o == TRUNCATE:
            if st == 0:
                if most(node, f) <= min(lim, ORDER_CAP - 1):  # (a saturated order is unknown)
                    r = f
                elif lim <= 0:
                    r = BASE if least(node, f) == 0 else EMPTY
                else:
                    fr[b + _KEY] = cache_key(TRUNCATE, f, lim)
                    r = cache_get(cache, fr[b + _KEY], 0)
                    if r < 0:
                        fr[b + _STAGE], co, cf, cl = 1, TRUNCATE, node[f, HI], lim - 1
            elif st == 1:
                fr[b + _T], fr[b + _STAGE], co, cf, cl = ret, 2, TRUNCATE, node[f, LO], lim
            else:
                r = make(node, unique, meta, node[f, VAR], fr[b + _T], ret)
                cache_put(cache, meta, fr[b + _KEY], 0, r)
        else:  # SUBSTITUTE
            if st == 0:
                if lim < 0:
                    r = EMPTY
                elif f <= BASE:
                    r = f
                elif node[f, VAR] > proxy:  # no proxy below: only the truncation is left
                    fr[b + _OP] = TRUNCATE
                    continue
                else:
                    fr[b + _KEY] = cache_key(SUBSTITUTE, f, lim)
                    r = cache_get(cache, fr[b + _KEY], gen)
                    if r < 0:
                        if node[f, VAR] == proxy:
                            fr[b + _STAGE], co, cf, cl = 1, SUBSTITUTE, node[f, HI], lim - gmin
                        else:
                            fr[b + _STAGE], co, cf, cl = 5, SUBSTITUTE, node[f, HI], lim - 1
            elif st == 1:
                fr[b + _STAGE], co, cf, cg, cl = 2, PRODUCT, ret, gsub, lim
            elif st == 2:
                fr[b + _T], fr[b + _STAGE], co, cf, cl = ret, 3, SUBSTITUTE, node[f, LO], lim
            elif st == 3:
                fr[b + _STAGE], co, cf, cg = 4, UNION, fr[b + _T], ret
            elif st == 4:
                r = ret
                cache_put(cache, meta, fr[b + _KEY], gen, r)
            elif st == 5:
                fr[b + _T], fr[b + _STAGE], co, cf, cl = ret, 6, SUBSTITUTE, node[f, LO], lim
            else:
                r = make(node, unique, meta, node[f, VAR], fr[b + _T], ret)
                cache_put(cache, meta, fr[b + _KEY], gen, r)
        if co > 0:
            b += 7
            if b == len(fr):
                fr = np.concatenate((fr, np.zeros_like(fr)))
            fr[b + _OP], fr[b + _F], fr[b + _G], fr[b + _LIM] = co, cf, cg, cl
            fr[b + _STAGE], fr[b + _T], fr[b + _KEY] = 0, 0, 0
        elif r >= 0:
            ret = r
            b -= 7
    return int(ret), (node, unique, cache, meta)


@njit(cache=True)
def _pow2(n: int) -> int:
    p = 1
    while p < n:
        p *= 2
    return p


@njit(cache=True)
def grow(node: Any, n: int) -> tuple[Any, Any]:
    """The node table doubled (the first n nodes copied) and a unique table for it."""
    cap = 2 * len(node)
    out = np.empty((cap, 4), np.int32)
    out[:n] = node[:n]
    unique = np.full(2 * cap, -1, np.int32)
    mask = len(unique) - 1
    for a in range(2, n):
        i = mix(mix(out[a, VAR], out[a, HI]), out[a, LO]) & mask
        while unique[i] >= 0:
            i = (i + 1) & mask
        unique[i] = a
    return out, unique


@njit(cache=True)
def regrow_cache(cache: Any, size: int) -> Any:
    """A computed table of ``size`` entries holding the entries of the old one."""
    out = np.full((size, 2), -1, np.int64)
    mask = size - 1
    for j in range(len(cache)):
        if cache[j, 0] >= 0:
            i = mix(cache[j, 0], cache[j, 1] >> 32) & mask
            out[i, 0], out[i, 1] = cache[j, 0], cache[j, 1]
    return out


@njit(cache=True)
def regrow_memo(mkey: Any, mval: Any) -> tuple[Any, Any]:
    """The exact memo of ``minsol`` doubled."""
    k, v = np.full(2 * len(mkey), -1, np.int64), np.zeros(2 * len(mkey), np.int32)
    mask = len(k) - 1
    for j in range(len(mkey)):
        if mkey[j] >= 0:
            i = mix(mkey[j], 0) & mask
            while k[i] >= 0:
                i = (i + 1) & mask
            k[i], v[i] = mkey[j], mval[j]
    return k, v


__all__ = [
    "MINIMAL",
    "MINSOL",
    "PRODUCT",
    "SUBSTITUTE",
    "TRUNCATE",
    "UNION",
    "WITHOUT",
    "apply",
]
