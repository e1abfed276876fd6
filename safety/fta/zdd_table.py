"""The node table and computed table of :class:`~safety.fta.zdd.Zdd` (compiled with numba).

A ZDD's tables are one tuple of flat arrays, ``Z = (var, hi, lo, unique, key1, key2, value,
meta, empty)``: the node arrays (``int32``), an open-addressing unique table of node ids (``int32``,
−1 free, at most half full), a direct-mapped computed table (lossy, as CUDD's: a collision
overwrites, an entry lost is recomputed), ``meta = [nodes used, full flag]`` and per node
whether its family holds the empty set (``int8``). Node 0 is
the empty family ∅, node 1 the unit family {∅}; their variable is :data:`TERMINAL_VAR`.

A table never grows inside compiled code: when the node arrays are full, :func:`mk` raises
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
#: Indices into ``meta``, and the values of its full flag.
N_USED, FULL = 0, 1
NODES_FULL, MEMO_FULL = 1, 2

_MASK = (1 << 63) - 1

Tables = tuple[Any, ...]


@njit(cache=True, inline="always")
def mix(a: int, b: int) -> int:
    """A hash of two non-negative ints (the same compiled and interpreted: a 63-bit wrap)."""
    h = (int(a) * 0x5851F42D4C957F2D + int(b) * 0x14057B7EF767814F) & _MASK
    return h ^ (h >> 29)


@njit(cache=True, inline="always")
def make(
    var: Any, hi: Any, lo_: Any, unique: Any, meta: Any, empty: Any, v: int, h: int, low: int
) -> int:
    """The node (v, h, low), zero-suppressed and unique (the arrays of ``Z`` one by one)."""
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
        if var[n] == v and hi[n] == h and lo_[n] == low:
            return int(n)
        i = (i + 1) & mask
    n = meta[N_USED]
    if n >= len(var):
        meta[FULL] = NODES_FULL
        return EMPTY
    var[n], hi[n], lo_[n] = v, h, low
    empty[n] = empty[low]
    unique[i] = n
    meta[N_USED] = n + 1
    return int(n)


@njit(cache=True)
def mk(Z: Tables, v: int, h: int, lo: int) -> int:
    """The node (v, h, lo), zero-suppressed and unique."""
    return make(Z[0], Z[1], Z[2], Z[3], Z[7], Z[8], v, h, lo)


@njit(cache=True)
def cache_key(op: int, a: int, lim: int) -> int:
    """The first key of a cache entry: the operation, its first operand and its order limit."""
    return ((int(a) << 20) | int(lim)) * 16 + op


@njit(cache=True, inline="always")
def cache_get(key1: Any, key2: Any, value: Any, k1: int, k2: int) -> int:
    """The cached result for (k1, k2), or −1."""
    i = mix(k1, k2) & (len(key1) - 1)
    if key1[i] == k1 and key2[i] == k2:
        return int(value[i])
    return -1


@njit(cache=True, inline="always")
def cache_put(key1: Any, key2: Any, value: Any, meta: Any, k1: int, k2: int, r: int) -> None:
    """Cache r for (k1, k2) (not while the node table is full: r may be wrong)."""
    if not meta[FULL]:
        i = mix(k1, k2) & (len(key1) - 1)
        key1[i], key2[i], value[i] = k1, k2, r


@njit(cache=True)
def has_empty(Z: Tables, f: int) -> bool:
    """Whether ∅ ∈ f (the else-chain ends in the unit family)."""
    return bool(Z[8][f])


__all__ = [
    "BASE",
    "EMPTY",
    "MAX_LIMIT",
    "TERMINAL_VAR",
    "Tables",
    "cache_get",
    "cache_key",
    "cache_put",
    "has_empty",
    "make",
    "mk",
]
