"""The compiled cut-set ZDD against exhaustive enumeration, its interpreted form, and a mutant.

Random coherent trees of ≤ 8 events with shared inputs (so that the BDD has modules and
proxy variables) are analysed and every figure the ZDD gives — the count by order, the most
probable sets listed, the rare-event and MCUB sums, the occurrences, the cutoff — is compared
with the minimal solutions of the tree's truth table. The engine's interpreted form (numba's
``py_func``, with its helpers interpreted too) is the reference of the compiled one, and a
mutant of it without the minimality step (``without``) must fail the enumeration check.
"""

from __future__ import annotations

import inspect
import itertools
import math
import textwrap
import types
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from safety.fta import FaultTreeModel, analyze
from safety.fta.expressions import Constant
from safety.fta.model import BasicEvent, Gate

#: Sums of ≤ 2^8 float products against the ZDD's passes: rounding only.
SUM_RTOL = 1e-12  # [-]
SUM_ATOL = 1e-15  # [-] probability
#: Examples per property (each is a BDD, a ZDD and a 2^n truth table: a few ms).
EXAMPLES = 40
#: The line of the engine that makes a result minimal (in ``minsol`` and ``minimal``).
MINIMALITY_STEP = "fr[b + _STAGE], co, cf, cg = 3, WITHOUT, ret, fr[b + _T]"


@st.composite
def coherent_trees(draw: st.DrawFn) -> FaultTreeModel:
    n = draw(st.integers(3, 8))
    names = [f"e{i}" for i in range(n)]
    probs = [draw(st.sampled_from([0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7])) for _ in names]
    nodes = list(names)
    gates: dict[str, Gate] = {}
    for gi in range(draw(st.integers(1, 6))):
        kind = draw(st.sampled_from(("and", "or", "or", "atleast")))
        arity = draw(st.integers(2, min(4, len(nodes))))
        inputs = tuple(draw(st.permutations(nodes))[:arity])
        k = draw(st.integers(1, arity)) if kind == "atleast" else None
        gates[f"g{gi}"] = Gate(f"g{gi}", kind, inputs, k)
        nodes.append(f"g{gi}")
    basics = {b: BasicEvent(b, Constant(p)) for b, p in zip(names, probs, strict=True)}
    return FaultTreeModel(nodes[-1], gates, basics, {})


def _holds(model: FaultTreeModel, on: frozenset[str]) -> bool:
    memo: dict[str, bool] = {}
    for gid in model.gates:  # inputs are declared before the gates that use them
        g = model.gates[gid]
        v = [memo.get(i, i in on) for i in g.inputs]
        memo[gid] = {"and": all(v), "or": any(v)}.get(g.kind, sum(v) >= (g.k or 0))
    return memo[model.top]


def minimal_solutions(model: FaultTreeModel) -> dict[frozenset[str], float]:
    """Every minimal cut set of a coherent tree with its probability, by enumeration."""
    names = sorted(model.basic_events)
    sols = [
        frozenset(c)
        for r in range(len(names) + 1)
        for c in itertools.combinations(names, r)
        if _holds(model, frozenset(c))
    ]
    p = {n: _p(model, n) for n in names}
    return {s: math.prod(p[e] for e in s) for s in sols if not any(o < s for o in sols)}


def _p(model: FaultTreeModel, name: str) -> float:
    expr = model.basic_events[name].expression
    assert isinstance(expr, Constant)
    return expr.value


def check_against_enumeration(model: FaultTreeModel, limit: int, listed: int) -> None:
    """Assert every cut-set figure of ``analyze`` on the sets of order ≤ limit."""
    want = {s: q for s, q in minimal_solutions(model).items() if len(s) <= limit}
    r = analyze(model, limit_order=limit, top_cut_sets=listed, approximation="rare-event")
    assert r.mcs_count == len(want)
    by_order = [sum(1 for s in want if len(s) == k) for k in range(1, limit + 1)]
    while by_order and by_order[-1] == 0:
        by_order.pop()
    assert list(r.mcs_by_order) == by_order
    got = {frozenset(cs): q for cs, q in r.cut_sets}
    assert len(got) == min(listed, len(want))
    assert all(s in want and got[s] == pytest.approx(want[s], rel=SUM_RTOL) for s in got)
    best = sorted(want.values(), reverse=True)[: len(got)]
    np.testing.assert_allclose(sorted(got.values(), reverse=True), best, rtol=SUM_RTOL)
    qs = list(want.values())
    np.testing.assert_allclose(
        r.probability_rare_event, min(1.0, sum(qs)), rtol=SUM_RTOL, atol=SUM_ATOL
    )
    mcub = 1.0 - math.prod(1.0 - q for q in qs)
    np.testing.assert_allclose(r.probability_mcub, mcub, rtol=SUM_RTOL, atol=SUM_ATOL)
    for e, imp in r.importance.items():
        assert imp.occurrence == sum(1 for s in want if e in s)


@settings(max_examples=EXAMPLES, deadline=None)
@given(coherent_trees(), st.integers(1, 8), st.integers(1, 4))
def test_cut_sets_counted_listed_and_summed_as_enumeration(
    model: FaultTreeModel, limit: int, listed: int
) -> None:
    check_against_enumeration(model, limit, listed)


@settings(max_examples=EXAMPLES, deadline=None)
@given(coherent_trees(), st.sampled_from([1e-4, 1e-3, 0.01, 0.05]))
def test_cutoff_counts_exactly_the_probable_sets(model: FaultTreeModel, cutoff: float) -> None:
    want = minimal_solutions(model)
    r = analyze(model, cutoff=cutoff, top_cut_sets=0)
    kept = {s for s, q in want.items() if q >= cutoff}
    assert {frozenset(cs) for cs, _ in r.cut_sets} == kept
    assert r.mcs_count == len(kept)
    assert r.truncation["dropped_by_cutoff"] == len(want) - len(kept)


def interpreted_engine(mutate: Callable[[str], str] | None = None) -> types.SimpleNamespace:
    """The ZDD engine and its helpers as plain Python (numba's ``py_func``), one namespace."""
    from safety.fta import zdd_ops, zdd_table

    ns: dict[str, Any] = {**vars(zdd_table), **vars(zdd_ops)}
    for name, obj in list(ns.items()):
        if hasattr(obj, "py_func"):
            ns[name] = types.FunctionType(obj.py_func.__code__, ns, name)
    if mutate is not None:
        src = textwrap.dedent(inspect.getsource(zdd_ops.apply.py_func))
        src = mutate(src.split("\n", 1)[1])  # without the decorator
        exec(compile(src, "<mutant>", "exec"), ns)
    return types.SimpleNamespace(**ns)


@contextmanager
def engine(ops: types.SimpleNamespace) -> Iterator[None]:
    from safety.fta import zdd

    compiled = zdd.ops
    zdd.ops = ops  # type: ignore[assignment]
    try:
        yield
    finally:
        zdd.ops = compiled


@settings(max_examples=15, deadline=None)
@given(coherent_trees())
def test_interpreted_engine_is_the_reference_of_the_compiled(model: FaultTreeModel) -> None:
    want = analyze(model, top_cut_sets=0, importance=False)
    with engine(interpreted_engine()):
        got = analyze(model, top_cut_sets=0, importance=False)
    assert got.cut_sets == want.cut_sets
    assert got.mcs_by_order == want.mcs_by_order


def _absorbing_tree() -> FaultTreeModel:
    """(a ∧ c ∧ d) ∨ e ∨ (a ∧ b): the BDD's ``a``-branch holds {e}, which must absorb {a, e}."""
    basics = {n: BasicEvent(n, Constant(0.01)) for n in "abcde"}
    gates = {
        "acd": Gate("acd", "and", ("a", "d", "c")),
        "ab": Gate("ab", "atleast", ("a", "b"), 2),
        "top": Gate("top", "or", ("acd", "e", "ab")),
    }
    return FaultTreeModel("top", gates, basics, {})


def test_a_mutant_without_the_minimality_step_fails_the_enumeration_check() -> None:
    def drop_minimality(src: str) -> str:
        assert MINIMALITY_STEP in src, "the engine's minimality step moved: update the mutant"
        return src.replace(MINIMALITY_STEP, "fr[b + _STAGE] = 3")

    model = _absorbing_tree()
    with engine(interpreted_engine()):
        check_against_enumeration(model, 20, 5)  # the interpreted engine passes
    with engine(interpreted_engine(drop_minimality)), pytest.raises(AssertionError):
        check_against_enumeration(model, 20, 5)


@settings(max_examples=EXAMPLES, deadline=None)
@given(coherent_trees())
def test_the_compiled_zdd_is_canonical(model: FaultTreeModel) -> None:
    """No two nodes share (variable, then, else): the unique table finds every node made."""
    from safety.fta.analysis import cut_set_zdd, prepare

    zdd, _ = cut_set_zdd(prepare(model), 20)
    n = zdd.size + 2
    triples = np.stack([zdd.var[2:n], zdd.hi[2:n], zdd.lo[2:n]], axis=1)
    assert len(np.unique(triples, axis=0)) == len(triples)
    assert not np.any(zdd.hi[2:n] == 0)  # zero-suppressed
