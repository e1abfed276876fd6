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
* ``truncate(f, L)``, ``min_order(f)``;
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
    MAX_LIMIT,
    N_USED,
    Tables,
    cache_get,
    cache_key,
    cache_put,
    make,
    mix,
)

#: The engine's operation codes (the kind of a computed-table entry).
UNION = 1
WITHOUT = 2
MINSOL = 3
PRODUCT = 4
SUBSTITUTE = 5
TRUNCATE = 6
MIN_ORDER = 7
MINIMAL = 8
_OP, _F, _G, _LIM, _STAGE, _T, _KEY = range(7)


@njit(cache=True)
def apply(
    Z: Tables, B: Tables, P: np.ndarray, op: int, f: int, g: int, lim: int
) -> tuple[int, Tables]:
    """Run one operation; return its result and the tables (new arrays if they grew).

    ``B`` is the BDD of ``minsol`` (level, then, else, value on ∅, order bounds, weights),
    ``P`` the proxy level, its family, that family's least order and a cache tag of
    ``substitute``.
    """
    var, hi, lo, unique, key1, key2, value, meta, empty = Z
    level, bhi, blo, empty_at, most, least_pos, least_neg, weight = B
    mkey = np.full(1 << 10 if op != MINSOL else 4 * _pow2(len(level)), -1, dtype=np.int64)
    mval = np.zeros(len(mkey), dtype=np.int32)
    mcount = 0
    proxy, gsub, gmin, gen = P[0], P[1], P[2], P[3]
    fr = np.zeros(64 * 7, dtype=np.int64)  # the frames back to back
    b = 0  # the offset of the running frame
    fr[b + _OP], fr[b + _F], fr[b + _G], fr[b + _LIM] = op, f, g, lim
    ret = EMPTY
    while b >= 0:
        if meta[N_USED] + 2 > len(var):  # room for the node this step may make
            var, hi, lo, unique, empty = grow(var, hi, lo, empty, meta[N_USED])
            key1, key2, value = regrow_cache(key1, key2, value, 2 * len(key1))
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
                    r = cache_get(key1, key2, value, fr[b + _KEY], g)
                    if r < 0:
                        if var[f] < var[g]:
                            fr[b + _STAGE], co, cf, cg = 1, UNION, lo[f], g
                        elif var[g] < var[f]:
                            fr[b + _STAGE], co, cf, cg = 2, UNION, f, lo[g]
                        else:
                            fr[b + _STAGE], co, cf, cg = 3, UNION, hi[f], hi[g]
            elif st == 1:
                r = make(var, hi, lo, unique, meta, empty, var[f], hi[f], ret)
            elif st == 2:
                r = make(var, hi, lo, unique, meta, empty, var[g], hi[g], ret)
            elif st == 3:
                fr[b + _T], fr[b + _STAGE], co, cf, cg = ret, 4, UNION, lo[f], lo[g]
            else:
                r = make(var, hi, lo, unique, meta, empty, var[f], fr[b + _T], ret)
            if st > 0 and r >= 0:
                cache_put(key1, key2, value, meta, fr[b + _KEY], g, r)
        elif o == WITHOUT:
            if st == 0:
                while var[g] < var[f]:  # g's variables before f's top are in none of its sets
                    g = lo[g]
                fr[b + _G] = g
                if g == EMPTY or f == EMPTY:
                    r = f
                elif empty[g]:
                    r = EMPTY
                elif f == BASE:
                    r = BASE
                else:
                    fr[b + _KEY] = cache_key(WITHOUT, f, 0)
                    r = cache_get(key1, key2, value, fr[b + _KEY], g)
                    if r < 0:
                        if var[f] < var[g]:
                            fr[b + _STAGE], co, cf, cg = 1, WITHOUT, hi[f], g
                        else:
                            fr[b + _STAGE], co, cf, cg = 3, WITHOUT, hi[f], hi[g]
            elif st == 1:
                fr[b + _T], fr[b + _STAGE], co, cf, cg = ret, 2, WITHOUT, lo[f], g
            elif st == 3:
                fr[b + _STAGE], co, cf, cg = 4, WITHOUT, ret, lo[g]
            elif st == 4:
                fr[b + _T], fr[b + _STAGE], co, cf, cg = ret, 5, WITHOUT, lo[f], lo[g]
            else:  # 2, 5
                r = make(var, hi, lo, unique, meta, empty, var[f], fr[b + _T], ret)
                cache_put(key1, key2, value, meta, fr[b + _KEY], g, r)
        elif o == MINIMAL:
            if st == 0:
                if f <= BASE:
                    r = f
                else:
                    fr[b + _KEY] = cache_key(MINIMAL, f, 0)
                    r = cache_get(key1, key2, value, fr[b + _KEY], 0)
                    if r < 0:
                        fr[b + _STAGE], co, cf = 1, MINIMAL, lo[f]
            elif st == 1:
                fr[b + _T], fr[b + _STAGE], co, cf = ret, 2, MINIMAL, hi[f]
            elif st == 2:
                fr[b + _STAGE], co, cf, cg = 3, WITHOUT, ret, fr[b + _T]
            else:
                r = make(var, hi, lo, unique, meta, empty, var[f], ret, fr[b + _T])
                cache_put(key1, key2, value, meta, fr[b + _KEY], 0, r)
        elif o == MINSOL:
            node, c = f >> 1, f & 1
            if st == 0:
                if node == 0:
                    r = EMPTY if c else BASE
                elif lim == 0:  # only the empty set can remain
                    r = BASE if empty_at[node] ^ c else EMPTY
                elif (least_neg[node] if c else least_pos[node]) > lim:  # none short enough
                    r = EMPTY
                else:
                    lim = min(lim, most[node])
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
                    if r < 0:
                        fr[b + _STAGE], co, cf, cl = 1, MINSOL, blo[node] ^ c, lim
            elif st == 1:
                fr[b + _T] = ret
                w = weight[level[node]]
                if w <= lim:
                    fr[b + _STAGE], co, cf, cl = 2, MINSOL, bhi[node] ^ c, lim - w
                else:
                    r = ret
            elif st == 2:
                fr[b + _STAGE], co, cf, cg = 3, WITHOUT, ret, fr[b + _T]
            else:
                r = make(var, hi, lo, unique, meta, empty, level[node], ret, fr[b + _T])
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
                if f == EMPTY or g == EMPTY or lim < 0:
                    r = EMPTY
                elif f == BASE and g == BASE:
                    r = BASE
                else:
                    if var[f] > var[g] or (var[f] == var[g] and f > g):
                        f, g = g, f
                        fr[b + _F], fr[b + _G] = f, g
                    fr[b + _KEY] = cache_key(PRODUCT, f, lim)
                    r = cache_get(key1, key2, value, fr[b + _KEY], g)
                    if r < 0:
                        if var[f] == var[g]:
                            fr[b + _STAGE], co, cf, cg, cl = 1, PRODUCT, hi[f], hi[g], lim - 1
                        elif lim > 0:
                            fr[b + _STAGE], co, cf, cg, cl = 7, PRODUCT, hi[f], g, lim - 1
                        else:
                            fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = (
                                EMPTY,
                                6,
                                PRODUCT,
                                lo[f],
                                g,
                                lim,
                            )
            elif st == 1:
                fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = ret, 2, PRODUCT, hi[f], lo[g], lim - 1
            elif st == 2:
                fr[b + _STAGE], co, cf, cg = 3, UNION, fr[b + _T], ret
            elif st == 3:
                fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = ret, 4, PRODUCT, lo[f], hi[g], lim - 1
            elif st == 4:
                fr[b + _STAGE], co, cf, cg = 5, UNION, fr[b + _T], ret
            elif st == 5:
                fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = ret, 6, PRODUCT, lo[f], lo[g], lim
            elif st == 7:
                fr[b + _T], fr[b + _STAGE], co, cf, cg, cl = ret, 6, PRODUCT, lo[f], g, lim
            else:  # 6
                r = make(var, hi, lo, unique, meta, empty, var[f], fr[b + _T], ret)
                cache_put(key1, key2, value, meta, fr[b + _KEY], g, r)
        elif o == TRUNCATE:
            if st == 0:
                if f <= BASE:
                    r = f
                elif lim <= 0:
                    r = BASE if empty[f] else EMPTY
                else:
                    fr[b + _KEY] = cache_key(TRUNCATE, f, lim)
                    r = cache_get(key1, key2, value, fr[b + _KEY], 0)
                    if r < 0:
                        fr[b + _STAGE], co, cf, cl = 1, TRUNCATE, hi[f], lim - 1
            elif st == 1:
                fr[b + _T], fr[b + _STAGE], co, cf, cl = ret, 2, TRUNCATE, lo[f], lim
            else:
                r = make(var, hi, lo, unique, meta, empty, var[f], fr[b + _T], ret)
                cache_put(key1, key2, value, meta, fr[b + _KEY], 0, r)
        elif o == MIN_ORDER:
            if st == 0:
                if f == EMPTY:
                    r = MAX_LIMIT
                elif f == BASE:
                    r = 0
                else:
                    fr[b + _KEY] = cache_key(MIN_ORDER, f, 0)
                    r = cache_get(key1, key2, value, fr[b + _KEY], 0)
                    if r < 0:
                        fr[b + _STAGE], co, cf = 1, MIN_ORDER, hi[f]
            elif st == 1:
                fr[b + _T], fr[b + _STAGE], co, cf = ret + 1, 2, MIN_ORDER, lo[f]
            else:
                r = min(fr[b + _T], ret)
                cache_put(key1, key2, value, meta, fr[b + _KEY], 0, r)
        else:  # SUBSTITUTE
            if st == 0:
                if lim < 0:
                    r = EMPTY
                elif f <= BASE:
                    r = f
                elif var[f] > proxy:  # no proxy below: only the truncation is left
                    fr[b + _OP] = TRUNCATE
                    continue
                else:
                    fr[b + _KEY] = cache_key(SUBSTITUTE, f, lim)
                    r = cache_get(key1, key2, value, fr[b + _KEY], gen)
                    if r < 0:
                        if var[f] == proxy:
                            fr[b + _STAGE], co, cf, cl = 1, SUBSTITUTE, hi[f], lim - gmin
                        else:
                            fr[b + _STAGE], co, cf, cl = 5, SUBSTITUTE, hi[f], lim - 1
            elif st == 1:
                fr[b + _STAGE], co, cf, cg, cl = 2, PRODUCT, ret, gsub, lim
            elif st == 2:
                fr[b + _T], fr[b + _STAGE], co, cf, cl = ret, 3, SUBSTITUTE, lo[f], lim
            elif st == 3:
                fr[b + _STAGE], co, cf, cg = 4, UNION, fr[b + _T], ret
            elif st == 4:
                r = ret
                cache_put(key1, key2, value, meta, fr[b + _KEY], gen, r)
            elif st == 5:
                fr[b + _T], fr[b + _STAGE], co, cf, cl = ret, 6, SUBSTITUTE, lo[f], lim
            else:
                r = make(var, hi, lo, unique, meta, empty, var[f], fr[b + _T], ret)
                cache_put(key1, key2, value, meta, fr[b + _KEY], gen, r)
        if co > 0:
            b += 7
            if b == len(fr):
                fr = np.concatenate((fr, np.zeros_like(fr)))
            fr[b + _OP], fr[b + _F], fr[b + _G], fr[b + _LIM] = co, cf, cg, cl
            fr[b + _STAGE], fr[b + _T], fr[b + _KEY] = 0, 0, 0
        elif r >= 0:
            ret = r
            b -= 7
    return int(ret), (var, hi, lo, unique, key1, key2, value, meta, empty)


@njit(cache=True)
def _pow2(n: int) -> int:
    p = 1
    while p < n:
        p *= 2
    return p


@njit(cache=True)
def grow(var: Any, hi: Any, lo: Any, empty: Any, n: int) -> tuple[Any, Any, Any, Any, Any]:
    """The node arrays doubled (the first n nodes copied) and a unique table for them."""
    cap = 2 * len(var)
    nv, nh, nl = np.empty(cap, np.int32), np.empty(cap, np.int32), np.empty(cap, np.int32)
    ne = np.zeros(cap, np.int8)
    nv[:n], nh[:n], nl[:n], ne[:n] = var[:n], hi[:n], lo[:n], empty[:n]
    unique = np.full(2 * cap, -1, np.int32)
    mask = len(unique) - 1
    for a in range(2, n):
        i = mix(mix(nv[a], nh[a]), nl[a]) & mask
        while unique[i] >= 0:
            i = (i + 1) & mask
        unique[i] = a
    return nv, nh, nl, unique, ne


@njit(cache=True)
def regrow_cache(key1: Any, key2: Any, value: Any, size: int) -> tuple[Any, Any, Any]:
    """A computed table of ``size`` entries holding the entries of the old one."""
    k1, k2, v = np.full(size, -1, np.int64), np.full(size, -1, np.int64), np.zeros(size, np.int32)
    mask = size - 1
    for j in range(len(key1)):
        if key1[j] >= 0:
            i = mix(key1[j], key2[j]) & mask
            k1[i], k2[i], v[i] = key1[j], key2[j], value[j]
    return k1, k2, v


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
    "MIN_ORDER",
    "PRODUCT",
    "SUBSTITUTE",
    "TRUNCATE",
    "UNION",
    "WITHOUT",
    "apply",
]
