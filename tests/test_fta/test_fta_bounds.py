"""Guaranteed bounds (:mod:`safety.fta.bounds`): random coherent trees against enumeration,
the interval under pruning and budgets, the Bonferroni bound, refusals and the CLI."""

from __future__ import annotations

import itertools
import json
import math
import sys
from pathlib import Path
from unittest import mock

import pytest
from hypothesis import given
from hypothesis import strategies as st

from safety.cli import main
from safety.fta import FaultTreeModel, analyze, bounds, certified_bounds, read_mef
from safety.fta.bounds import bonferroni_lower
from safety.fta.errors import AnalysisError
from safety.fta.expressions import Constant
from safety.fta.model import BasicEvent, Gate

fta_bench = sys.modules["fta_bench"]  # the shared helper, loaded by conftest.py

#: The search sums at most 2^7 leaf masses, each a product of ≤ 7 factors, with compensated
#: summation; the enumeration sums 2^7 products: they differ by rounding only.
ATOL = 1e-13  # [-] probability
#: A bound may miss the exact value by rounding only (same reason).
SLACK = 1e-13  # [-]


@st.composite
def coherent_trees(draw: st.DrawFn) -> FaultTreeModel:
    """AND / OR / k-of-n trees over 2–7 events whose inputs are drawn with repetition, so
    events and gates are shared (the case the bounds have to get right)."""
    n = draw(st.integers(2, 7))
    names = [f"e{i}" for i in range(n)]
    probs = [draw(st.sampled_from([0.0, 0.01, 0.05, 0.2, 0.5, 0.9, 1.0])) for _ in names]
    nodes = list(names)
    gates: dict[str, Gate] = {}
    for gi in range(draw(st.integers(1, 6))):
        kind = draw(st.sampled_from(("and", "or", "atleast")))
        inputs = tuple(draw(st.permutations(nodes))[: draw(st.integers(2, min(4, len(nodes))))])
        k = draw(st.integers(1, len(inputs))) if kind == "atleast" else None
        gates[f"g{gi}"] = Gate(f"g{gi}", kind, inputs, k)
        nodes.append(f"g{gi}")
    basics = {b: BasicEvent(b, Constant(p)) for b, p in zip(names, probs, strict=True)}
    return FaultTreeModel(nodes[-1], gates, basics, {})


def exact(model: FaultTreeModel) -> float:
    """P(top) by enumerating every state of the events."""
    names = sorted(model.basic_events)
    p = {b: model.basic_events[b].expression.value for b in names}  # type: ignore[union-attr]

    def val(eid: str, x: dict[str, bool]) -> bool:
        if eid in x:
            return x[eid]
        g = model.gates[eid]
        v = [val(i, x) for i in g.inputs]
        return all(v) if g.kind == "and" else any(v) if g.kind == "or" else sum(v) >= (g.k or 0)

    total = 0.0
    for bits in itertools.product([False, True], repeat=len(names)):
        x = dict(zip(names, bits, strict=True))
        if val(model.top, x):
            total += math.prod(p[b] if x[b] else 1.0 - p[b] for b in names)
    return total


def _bounds_or_constant(model: FaultTreeModel, **kw: object):  # type: ignore[no-untyped-def]
    try:
        return certified_bounds(model, **kw)  # type: ignore[arg-type]
    except AnalysisError as exc:  # a constant top (e.g. an event with p = 1 under an OR)
        assert "constant" in str(exc)
        return None


@given(coherent_trees())
def test_exhaustive_search_is_the_exact_probability(model: FaultTreeModel) -> None:
    b = _bounds_or_constant(model, delta=0.0, time_limit=60.0)
    if b is None:
        return
    want = exact(model)
    assert b.complete
    assert b.upper - b.lower <= ATOL
    assert abs(b.lower - want) <= ATOL
    assert abs(b.upper - want) <= ATOL


@given(coherent_trees())
def test_threshold_recursion_for_k_of_n_is_exact(model: FaultTreeModel) -> None:
    """With no k-subset expansion allowed, k-of-n gates take the threshold recursion."""
    with mock.patch.object(bounds, "MAX_SUBSETS", 0):
        b = _bounds_or_constant(model, delta=0.0, time_limit=60.0)
    if b is None:
        return
    assert b.complete
    assert abs(b.lower - exact(model)) <= ATOL
    assert abs(b.upper - exact(model)) <= ATOL


@given(coherent_trees(), st.sampled_from([1e-1, 1e-3, 1e-6]), st.integers(1, 40))
def test_pruned_or_stopped_search_still_holds_the_exact_value(
    model: FaultTreeModel, delta: float, node_limit: int
) -> None:
    b = _bounds_or_constant(model, delta=delta, node_limit=node_limit, time_limit=60.0)
    if b is None:
        return
    want = exact(model)
    assert b.lower - SLACK <= want <= b.upper + SLACK
    assert 0.0 <= b.lower <= b.upper <= 1.0


@given(
    st.lists(
        st.lists(st.sampled_from("abcdef"), min_size=1, max_size=3, unique=True),
        min_size=1,
        max_size=6,
    ),
    st.dictionaries(st.sampled_from("abcdef"), st.sampled_from([0.01, 0.1, 0.5, 0.9])),
)
def test_bonferroni_is_a_lower_bound_of_the_union(
    sets: list[list[str]], p: dict[str, float]
) -> None:
    prob = {e: p.get(e, 0.3) for e in "abcdef"}
    union = 0.0
    for bits in itertools.product([False, True], repeat=6):
        x = dict(zip("abcdef", bits, strict=True))
        if any(all(x[e] for e in s) for s in sets):
            union += math.prod(prob[e] if x[e] else 1.0 - prob[e] for e in "abcdef")
    assert bonferroni_lower(sets, prob) <= union + SLACK


def test_a_negation_is_refused_by_name() -> None:
    basics = {b: BasicEvent(b, Constant(0.1)) for b in ("a", "b")}
    gates = {"n": Gate("n", "not", ("a",)), "top": Gate("top", "and", ("n", "b"))}
    with pytest.raises(AnalysisError, match="coherent"):
        certified_bounds(FaultTreeModel("top", gates, basics, {}))


def test_bad_arguments_are_refused() -> None:
    basics = {b: BasicEvent(b, Constant(0.1)) for b in ("a", "b")}
    model = FaultTreeModel("top", {"top": Gate("top", "and", ("a", "b"))}, basics, {})
    for kw in ({"time_limit": 0.0}, {"node_limit": -1}, {"delta": -1.0}):
        with pytest.raises(AnalysisError):
            certified_bounds(model, **kw)  # type: ignore[arg-type]


COHERENT = """<?xml version="1.0"?>
<opsa-mef><define-fault-tree name="T">
  <define-gate name="top"><and><gate name="x"/><gate name="y"/></and></define-gate>
  <define-gate name="x"><or><basic-event name="A"/><basic-event name="B"/></or></define-gate>
  <define-gate name="y"><atleast min="2"><basic-event name="A"/><basic-event name="C"/>
    <basic-event name="D"/></atleast></define-gate>
</define-fault-tree>
<model-data>
  <define-basic-event name="A"><float value="0.1"/></define-basic-event>
  <define-basic-event name="B"><float value="0.2"/></define-basic-event>
  <define-basic-event name="C"><float value="0.3"/></define-basic-event>
  <define-basic-event name="D"><float value="0.4"/></define-basic-event>
</model-data></opsa-mef>
"""


def test_cli_approximate_reports_guaranteed_bounds_around_the_exact_value(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    tree = tmp_path / "coherent.xml"
    tree.write_text(COHERENT)
    want = analyze(read_mef([tree])).probability
    assert want is not None
    argv = ["fta", "analyze", str(tree), "--time-limit", "1e-9", "--approximate", "--json"]
    assert main([*argv, "--bounds-time", "5"]) == 0
    out = json.loads(capsys.readouterr().out)
    bounds = out["probability_bounds"]
    assert bounds["guaranteed"] is True
    assert bounds["lower"] - SLACK <= want <= bounds["upper"] + SLACK
    assert bounds["complete"]  # a tree this small is expanded to the end
    assert main([*argv, "--bounds-time", "0"]) == 0
    assert "probability_bounds" not in json.loads(capsys.readouterr().out)
    assert main([*argv[:-1], "--bounds-time", "5"]) == 0
    assert "P GUARANTEED within" in capsys.readouterr().out


def test_cli_non_coherent_tree_says_why_it_has_no_bounds(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    tree = tmp_path / "nc.xml"
    tree.write_text(
        COHERENT.replace('<basic-event name="B"/>', '<not><basic-event name="B"/></not>')
    )
    argv = ["fta", "analyze", str(tree), "--time-limit", "1e-9", "--approximate", "--json"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["probability_bounds"] is None
    assert "coherent" in out["bounds_error"]


def test_benchmark_tree_is_bracketed() -> None:
    """Baobab1 (61 events, k-of-n gates): the interval after 3 s holds the BDD's value."""
    model = read_mef([fta_bench.bench_dir() / "input" / "Aralia" / "baobab1.xml"])
    want = analyze(model).probability
    assert want is not None
    b = certified_bounds(model, time_limit=3.0)
    assert b.lower - SLACK <= want <= b.upper + SLACK
    assert b.relative_width < 1e-2  # measured 1e-7 after 10 s; a loose check of progress
