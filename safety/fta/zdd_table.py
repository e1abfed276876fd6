"""The node table and computed table of :class:`~safety.fta.zdd.Zdd` (compiled with numba).

A ZDD's tables are one tuple of arrays, ``Z = (node, unique, cache, meta)``:

* ``node``, shape (capacity, 4) ``int32``: per node its variable, then-child, else-child and
  the least and largest order of its sets packed in one word (:func:`least`, :func:`most`);
  one row is one memory access, which matters more than any instruction count once the
  table outgrows the processor's caches;
* ``unique``: an open-addressing hash table of node ids (``int32``, −1 free, at most half full);
* ``cache``, shape (size, 2) ``int64``: the computed table, direct-mapped and lossy (as
  CUDD's: a collision overwrites, an entry lost is recomputed); an entry is its first key and
  its second key and result packed in one word, 16 bytes, one memory access;
* ``meta = [nodes used, full flag]``.

The orders settle many operations without a recursion: no set of f includes a set of g when
``least(g) > most(f)``. They are stored in 16 bits and saturate at :data:`ORDER_CAP`: a
saturated ``least`` is still a lower bound, a saturated ``most`` means "unknown", and the
kernels test it before relying on it. Node 0 is the empty family ∅, node 1 the unit family
{∅}; their variable is :data:`TERMINAL_VAR`.

A table never grows inside compiled code: when the node arrays are full, :func:`make` raises
the full flag and returns ∅, nothing more is cached, and the caller grows the arrays and runs
the operation again (the nodes and cache entries made before stay valid).
"""

from __future__ import annotations

from typing import Any

from numba import njit

EMPTY = 0
BASE = 1
#: The variable of the terminals: after every level.
TERMINAL_VAR = 1 << 30
#: Order limits are stored in 20 bits of a cache key.
MAX_LIMIT = (1 << 20) - 1
#: Stored orders saturate here (a saturated largest order means "unknown").
ORDER_CAP = (1 << 15) - 1
#: The columns of ``node``.
VAR, HI, LO, ORD = 0, 1, 2, 3
#: Indices into ``meta``, and the values of its full flag.
N_USED, FULL = 0, 1
NODES_FULL, MEMO_FULL = 1, 2

_MASK = (1 << 63) - 1
_LOW32 = (1 << 32) - 1

Tables = tuple[Any, ...]


@njit(cache=True, inline="always")
def mix(a: int, b: int) -> int:
    """A hash of two non-negative ints (the same compiled and interpreted: a 63-bit wrap)."""
    h = (int(a) * 0x5851F42D4C957F2D + int(b) * 0x14057B7EF767814F) & _MASK
    return h ^ (h >> 29)


@njit(cache=True, inline="always")
def pack_orders(lo_order: int, hi_order: int) -> int:
    """The ORD word of least order ``lo_order`` and largest ``hi_order`` (−1: no set)."""
    return (min(int(hi_order), ORDER_CAP) << 16) | min(int(lo_order), ORDER_CAP)


@njit(cache=True, inline="always")
def least(node: Any, f: int) -> int:
    """The least order of the sets of f (a lower bound once saturated; ∅: ORDER_CAP)."""
    return int(node[f, ORD]) & 0xFFFF


@njit(cache=True, inline="always")
def most(node: Any, f: int) -> int:
    """The largest order of the sets of f (−1 for ∅; ORDER_CAP: unknown)."""
    return int(node[f, ORD]) >> 16


@njit(cache=True, inline="always")
def make(node: Any, unique: Any, meta: Any, v: int, h: int, low: int) -> int:
    """The node (v, h, low), zero-suppressed and unique."""
    if h == EMPTY:
        return int(low)
    if meta[FULL]:
        return EMPTY
    mask = len(unique) - 1
    i = mix(mix(v, h), low) & mask
    while True:
        n = unique[i]
        if n < 0:
            break
        if node[n, VAR] == v and node[n, HI] == h and node[n, LO] == low:
            return int(n)
        i = (i + 1) & mask
    n = meta[N_USED]
    if n >= len(node):
        meta[FULL] = NODES_FULL
        return EMPTY
    node[n, VAR], node[n, HI], node[n, LO] = v, h, low
    node[n, ORD] = pack_orders(
        min(least(node, low), least(node, h) + 1), max(most(node, low), most(node, h) + 1)
    )
    unique[i] = n
    meta[N_USED] = n + 1
    return int(n)


@njit(cache=True)
def mk(Z: Tables, v: int, h: int, lo: int) -> int:
    """The node (v, h, lo), zero-suppressed and unique."""
    return make(Z[0], Z[1], Z[3], v, h, lo)


@njit(cache=True)
def cache_key(op: int, a: int, lim: int) -> int:
    """The first key of a cache entry: the operation, its first operand and its order limit."""
    return ((int(a) << 20) | int(lim)) * 16 + op


@njit(cache=True, inline="always")
def cache_get(cache: Any, k1: int, k2: int) -> int:
    """The cached result for (k1, k2), or −1 (``k2`` < 2³¹)."""
    i = mix(k1, k2) & (len(cache) - 1)
    if cache[i, 0] == k1 and (cache[i, 1] >> 32) == k2:
        return int(cache[i, 1] & _LOW32)
    return -1


@njit(cache=True, inline="always")
def cache_put(cache: Any, meta: Any, k1: int, k2: int, r: int) -> None:
    """Cache r for (k1, k2) (not while the node table is full: r may be wrong)."""
    if not meta[FULL]:
        i = mix(k1, k2) & (len(cache) - 1)
        cache[i, 0], cache[i, 1] = k1, (int(k2) << 32) | int(r)


__all__ = [
    "BASE",
    "EMPTY",
    "HI",
    "LO",
    "MAX_LIMIT",
    "ORD",
    "ORDER_CAP",
    "TERMINAL_VAR",
    "VAR",
    "Tables",
    "cache_get",
    "cache_key",
    "cache_put",
    "least",
    "make",
    "mk",
    "most",
    "pack_orders",
]
