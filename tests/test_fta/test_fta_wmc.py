"""Exact probability by weighted model counting (:mod:`safety.fta.wmc`): random trees of every
gate kind against the BDD, modules and single-use groups, the time limit, the CLI."""

from __future__ import annotations

import json
import pickle
import sys
import time
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from safety.cli import main
from safety.fta import FaultTreeModel, analyze, read_mef
from safety.fta.errors import BudgetExceededError
from safety.fta.expressions import Constant
from safety.fta.model import BasicEvent, Gate, HouseEvent
from safety.fta.wmc import wmc_probability

fta_bench = sys.modules["fta_bench"]  # the shared helper, loaded by conftest.py

#: Two exact methods in floating point (BDD in doubles, the count in 128-bit MPFR with module
#: probabilities from doubles): they differ by rounding only.
P_ATOL = 1e-12  # [-] probability
P_RTOL = 1e-9  # [-]

KINDS = ("and", "or", "atleast", "not", "xor", "nand", "nor", "inhibit", "iff", "imply")


@st.composite
def trees(draw: st.DrawFn) -> FaultTreeModel:
    """Trees of every gate kind over 2–6 events (shared inputs, house events, cardinality)."""
    n = draw(st.integers(2, 6))
    names = [f"e{i}" for i in range(n)]
    probs = [draw(st.sampled_from([0.0, 0.01, 0.1, 0.3, 0.5, 0.9, 1.0])) for _ in names]
    houses = {
        f"h{i}": HouseEvent(f"h{i}", draw(st.booleans())) for i in range(draw(st.integers(0, 1)))
    }
    nodes = names + list(houses)
    gates: dict[str, Gate] = {}
    for gi in range(draw(st.integers(1, 6))):
        kind = draw(st.sampled_from((*KINDS, "cardinality")))
        arity = {"not": 1, "inhibit": 2, "imply": 2}.get(kind) or draw(st.integers(2, 4))
        inputs = tuple(draw(st.permutations(nodes))[: min(arity, len(nodes))])
        k = k_max = None
        if kind in ("xor", "iff", "inhibit", "imply") and len(inputs) < 2:
            kind = "or"
        if kind == "atleast":
            k = draw(st.integers(1, len(inputs)))
        if kind == "cardinality":
            k = draw(st.integers(0, len(inputs)))
            k_max = draw(st.integers(k, len(inputs)))
        gates[f"g{gi}"] = Gate(f"g{gi}", kind, inputs, k, k_max)
        nodes.append(f"g{gi}")
    basics = {b: BasicEvent(b, Constant(p)) for b, p in zip(names, probs, strict=True)}
    return FaultTreeModel(nodes[-1], gates, basics, houses)


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= P_ATOL + P_RTOL * abs(b)


@given(trees())
def test_model_count_equals_the_bdd_on_every_gate_kind(model: FaultTreeModel) -> None:
    want = analyze(model, limit_order=0, importance=False).probability
    assert want is not None
    got = wmc_probability(model).probability
    assert _close(got, want), (got, want)


def test_modules_and_single_use_groups_become_weighted_leaves() -> None:
    # top = AND(M1, M2, OR(a, x)) with M1 = OR(b, c, d) (a module) and x shared below M2
    basics = {
        e: BasicEvent(e, Constant(q))
        for e, q in zip("abcdxy", (0.1, 0.2, 0.3, 0.4, 0.5, 0.6), strict=True)
    }
    gates = {
        "m1": Gate("m1", "or", ("b", "c", "d")),
        "m2": Gate("m2", "or", ("x", "y")),
        "s": Gate("s", "or", ("a", "x")),
        "top": Gate("top", "and", ("m1", "m2", "s")),
    }
    model = FaultTreeModel("top", gates, basics, {})
    r = wmc_probability(model)
    want = analyze(model, limit_order=0, importance=False).probability
    assert want is not None and _close(r.probability, want)
    assert r.statistics["module_leaves"] >= 1  # m1 is one leaf
    assert r.statistics["leaves"] < len(basics)  # b, c, d are not leaves of their own


def test_the_time_limit_stops_the_count_and_says_so() -> None:
    """nus9601 (no BDD within reach) needs about half an hour: a 2 s limit stops it."""
    model = read_mef([fta_bench.bench_dir() / "input" / "Aralia" / "nus9601.xml"])
    t0 = time.perf_counter()
    with pytest.raises(BudgetExceededError) as info:
        wmc_probability(model, time_limit=2.0)
    assert time.perf_counter() - t0 < 30.0  # encoding ≈ 1 s, then the child is killed at 2 s
    assert info.value.method == "wmc"
    assert "the model count was stopped" in str(info.value)


def test_budget_error_survives_pickling() -> None:
    """The error crosses the fork of :mod:`safety.fta.isolate` as itself, not as text."""
    err = BudgetExceededError("top", 2.0, 0, -1, 2.1, method="wmc")
    back = pickle.loads(pickle.dumps(err))
    assert isinstance(back, BudgetExceededError)
    assert (back.top, back.method, str(back)) == ("top", "wmc", str(err))


@pytest.mark.parametrize("name", ["baobab1", "das9601", "das9209", "edf9206", "isp9605"])
def test_benchmark_trees_agree_with_the_bdd(name: str) -> None:
    """Coherent and non-coherent (das9601: XOR, NOT, k-of-n) Aralia trees, modules included."""
    model = read_mef([fta_bench.bench_dir() / "input" / "Aralia" / f"{name}.xml"])
    want = analyze(model, limit_order=0, importance=False).probability
    assert want is not None
    assert _close(wmc_probability(model, time_limit=120.0).probability, want)


def test_cli_wmc_prints_the_exact_probability_and_truncated_cut_sets(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    tree = fta_bench.bench_dir() / "input" / "Aralia" / "baobab1.xml"
    want = analyze(read_mef([tree]), limit_order=0, importance=False).probability
    assert want is not None
    assert main(["fta", "analyze", str(tree), "--wmc", "--json", "--approx-order", "3"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert _close(out["probability"], want)
    assert out["exact_method"] == "wmc"
    assert out["approximate"] is False
    assert out["importance"] == {}
    assert out["truncation"]["limit_order"] == 3
    assert "EXACT" in out["truncation"]["note"]
    assert max(cs["order"] for cs in out["cut_sets"]) <= 3
    assert main(["fta", "analyze", str(tree), "--wmc"]) == 0
    assert "P exact (WMC)" in capsys.readouterr().out


def test_cli_wmc_over_its_time_limit_exits_3(capsys: pytest.CaptureFixture[str]) -> None:
    tree = fta_bench.bench_dir() / "input" / "Aralia" / "nus9601.xml"
    assert main(["fta", "analyze", str(tree), "--wmc", "--time-limit", "1"]) == 3
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "the model count was stopped" in err[0] and str(tree) in err[0]


def test_k_of_n_and_cardinality_against_their_closed_forms() -> None:
    """2-of-3 and 1..2-of-3 over independent events (the threshold recursion)."""
    basics = {e: BasicEvent(e, Constant(q)) for e, q in zip("abc", (0.1, 0.2, 0.3), strict=True)}
    vote = Gate("top", "atleast", ("a", "b", "c"), 2)
    band = Gate("top", "cardinality", ("a", "b", "c"), 1, 2)
    # P(≥ 2) = ab + ac + bc − 2abc;  P(1 or 2) = 1 − P(none) − P(all)
    want_vote = 0.02 + 0.03 + 0.06 - 2 * 0.006
    want_band = 1.0 - 0.9 * 0.8 * 0.7 - 0.006
    got_vote = wmc_probability(FaultTreeModel("top", {"top": vote}, basics, {})).probability
    got_band = wmc_probability(FaultTreeModel("top", {"top": band}, basics, {})).probability
    assert _close(got_vote, want_vote)
    assert _close(got_band, want_band)
