"""Every Aralia benchmark tree loads and gets an exact top-event probability.

``expected.json`` states no results for ``input/Aralia`` (SCRAM's tests give none), so each
exact probability is checked against independent evidence that could contradict it:

* a seeded Monte Carlo estimate that evaluates the *model's* gates directly on sampled basic
  events (no preprocessing, no BDD): the exact value must lie within
  :data:`MC_SIGMAS` standard errors of it;
* for coherent trees, the most probable minimal cut set of the lowest order is a lower
  bound (a cut set implies the top event; with equal event probabilities, as in these
  trees, it is the most probable cut set of all);
* on the trees where both are cheap, the BDD built with modules (proxy variables) and the
  one built without agree to round-off.
"""

from __future__ import annotations

import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest

from safety.fta import analyze, approximate, certified_bounds, prepare, read_mef
from safety.fta.expressions import EvalContext
from safety.fta.model import FaultTreeModel
from safety.fta.wmc import wmc_probability

fta_bench = sys.modules["fta_bench"]  # the shared helper, loaded by conftest.py

#: Monte Carlo samples per tree and the seed (derandomised: the same draw on every run).
MC_SAMPLES = 40_000
MC_SEED = 20261213
#: Allowed distance of the exact value from the Monte Carlo mean, in standard errors
#: sqrt(P(1 − P)/N), plus one sample's weight 1/N: a false alarm has probability < 1e-6.
MC_SIGMAS = 5.0
#: Agreement of two exact BDD evaluations (modules on/off): float round-off only.
EXACT_REL = 1e-9
EXACT_ABS = 1e-15

#: Trees taking more than ~2 s here (benchmarks/bench_fta.py --aralia): ≈ 25 s of this file's
#: 46 s wall time under load (24 s CPU in all); marked ``slow`` for ``-m "not slow"``.
ARALIA_SLOW = {"cea9601", "edf9203", "edf9204", "edfpa14b"}
#: Trees that need longer than the default time limit on a loaded machine: run unbounded
#: (das9701: 42 s on an idle core, depth-first order under the 4 M-node budget, 737 557
#: BDD nodes; > 300 s when the machine was loaded), marked ``slow``.
ARALIA_LONG = {"das9701"}
#: Trees whose exact probability no BDD reaches (SCRAM's BDD neither, in 120 s). nus9601: a
#: 1423-input top module of depth 52 whose large sub-DAGs overlap almost entirely; none of the
#: BDD attempts (static orders, FORCE, sifting, single-use inputs grouped), Shannon decomposition
#: with re-modularisation, or an SDD finished within 300 s. Its exact probability comes from
#: weighted model counting (safety.fta.wmc, Ganak): about 30 min on one core, so it runs only
#: with FORCEGUARD_FTA_LONG=1 (test_aralia_tree_beyond_the_bdd_by_model_counting); the
#: guaranteed bounds of safety.fta.bounds are checked around it.
ARALIA_WMC = {"nus9601"}
#: Seconds of the guaranteed-bounds search around a model-counted probability.
WMC_BOUNDS_TIME = 30.0
#: Search time of the guaranteed bounds per coherent tree [s], and their rounding slack: the
#: bounds are sums of products in double precision (compensated), so only rounding may put the
#: exact value outside (measured with 2 s each: all 39 coherent trees inside, 16 closed exactly).
BOUNDS_TIME = 0.3
BOUNDS_REL = 1e-12
#: Trees where the BDD without modules is also cheap (≤ 1 s): compared with the modular one.
NO_MODULES_CHEAP = {"baobab2", "chinese", "das9201", "das9202", "das9203", "das9204", "ftr10"}


def _aralia_dir() -> Path:
    env = os.environ.get("FORCEGUARD_FTA_BENCH")
    base = Path(env) if env else fta_bench.REPO.parent / "shared" / "fta-bench"
    return base / "input" / "Aralia"


ARALIA = sorted(p.stem for p in _aralia_dir().glob("*.xml"))


def _params() -> list[object]:
    out: list[object] = []
    for name in ARALIA or ["(fta-bench absent)"]:
        marks = []
        if name in ARALIA_SLOW or name in ARALIA_LONG:
            marks.append(pytest.mark.slow)
        if name in ARALIA_WMC:
            marks.append(
                pytest.mark.skip(
                    reason="no BDD within reach: exact by model counting in "
                    "test_aralia_tree_beyond_the_bdd_by_model_counting (see ARALIA_WMC)"
                )
            )
        out.append(pytest.param(name, marks=marks, id=name))
    return out


def monte_carlo_top(model: FaultTreeModel, n: int, seed: int) -> float:
    """Fraction of n sampled worlds in which the model's top event occurs.

    Evaluates the gates of the model as written (every MEF gate kind), independently of the
    engine's preprocessing and BDDs.
    """
    rng = np.random.default_rng(seed)
    ctx = EvalContext(model.parameters, model.mission_time)
    value: dict[str, np.ndarray] = {}
    for eid, be in sorted(model.basic_events.items()):
        assert be.expression is not None, eid
        value[eid] = rng.random(n) < float(be.expression.evaluate(ctx))
    for eid, he in model.house_events.items():
        value[eid] = np.full(n, he.state)
    stack = [model.top]
    while stack:
        gid = stack[-1]
        if gid in value:
            stack.pop()
            continue
        gate = model.gates[gid]
        todo = [i for i in gate.inputs if i not in value]
        if todo:
            stack.extend(todo)
            continue
        stack.pop()
        ins = np.array([value[i] for i in gate.inputs])
        count = ins.sum(axis=0)
        kind = gate.kind
        if kind in ("and", "inhibit"):
            out = ins.all(axis=0)
        elif kind in ("or", "null"):
            out = ins.any(axis=0)
        elif kind == "nand":
            out = ~ins.all(axis=0)
        elif kind == "nor":
            out = ~ins.any(axis=0)
        elif kind == "not":
            out = ~ins[0]
        elif kind == "xor":
            out = count % 2 == 1
        elif kind == "iff":
            out = count % 2 == 0
        elif kind == "imply":
            out = ~ins[0] | ins[1]
        elif kind == "atleast":
            out = count >= (gate.k or 0)
        else:  # cardinality
            out = (count >= (gate.k or 0)) & (count <= (gate.k_max or 0))
        value[gid] = np.asarray(out, dtype=bool)
    return float(np.mean(value[model.top]))


def _coherent(model: FaultTreeModel) -> bool:
    return not model.house_events and all(
        g.kind in ("and", "or", "atleast", "null") for g in model.gates.values()
    )


@pytest.mark.parametrize("name", _params())
def test_aralia_tree_exact_probability(name: str) -> None:
    root = fta_bench.bench_dir() / "input" / "Aralia"
    model = read_mef([root / f"{name}.xml"])
    prep = prepare(model, time_limit=0.0) if name in ARALIA_LONG else prepare(model)
    r = analyze(model, limit_order=0, importance=False, top_cut_sets=0, prepared=prep)
    p = r.probability
    assert p is not None and 0.0 < p < 1.0, name
    mc = monte_carlo_top(model, MC_SAMPLES, MC_SEED)
    tol = MC_SIGMAS * math.sqrt(p * (1.0 - p) / MC_SAMPLES) + 1.0 / MC_SAMPLES
    assert abs(mc - p) <= tol, (name, p, mc, tol)
    if _coherent(model):
        # the lowest non-empty order of cut sets: the most probable cut set is among them
        for order in range(1, 4):
            low = analyze(model, limit_order=order, importance=False, top_cut_sets=1, prepared=prep)
            if low.mcs_count:
                best = low.cut_sets[0][1]
                assert best is not None and p >= best * (1.0 - 1e-12), (name, p, best)
                break
        b = certified_bounds(model, time_limit=BOUNDS_TIME)
        assert b.lower * (1.0 - BOUNDS_REL) <= p <= b.upper * (1.0 + BOUNDS_REL), (name, b, p)
    if name in NO_MODULES_CHEAP:
        flat = prepare(model, use_modules=False)
        assert len(flat.compiled.modules) == 1
        q = float(flat.top_probability(flat.event_probabilities()))  # type: ignore[arg-type]
        np.testing.assert_allclose(q, p, rtol=EXACT_REL, atol=EXACT_ABS)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(ARALIA_WMC))
def test_aralia_tree_beyond_the_bdd_by_model_counting(name: str) -> None:
    """The exact probability by weighted model counting, inside the guaranteed bounds (whose
    lower bound is the Bonferroni bound of the cut sets of order ≤ 4) and the Monte Carlo."""
    if not os.environ.get("FORCEGUARD_FTA_LONG"):
        pytest.skip("about 30 min on one core: set FORCEGUARD_FTA_LONG=1 to run it")
    model = read_mef([fta_bench.bench_dir() / "input" / "Aralia" / f"{name}.xml"])
    p = wmc_probability(model).probability
    assert 0.0 < p < 1.0
    sets = [ev for ev, _ in approximate(model, limit_order=4, top_cut_sets=0).cut_sets]
    b = certified_bounds(model, time_limit=WMC_BOUNDS_TIME, cut_sets=sets)
    assert b.lower * (1.0 - BOUNDS_REL) <= p <= b.upper * (1.0 + BOUNDS_REL), (name, b, p)
    mc = monte_carlo_top(model, MC_SAMPLES, MC_SEED)
    tol = MC_SIGMAS * math.sqrt(p * (1.0 - p) / MC_SAMPLES) + 1.0 / MC_SAMPLES
    assert abs(mc - p) <= tol, (name, p, mc, tol)


@pytest.mark.parametrize("name", ["das9201", "das9601", "isp9603"])
def test_sifted_order_gives_the_same_results(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """CUDD's dynamic reordering (the last fallback) relabels levels consistently."""
    from safety.fta import bdd

    model = read_mef([fta_bench.bench_dir() / "input" / "Aralia" / f"{name}.xml"])
    monkeypatch.setattr(bdd, "ATTEMPTS", (("dfs", 0),))
    static = prepare(model)
    r1 = analyze(model, limit_order=4, top_cut_sets=0, prepared=static)
    monkeypatch.setattr(bdd, "ATTEMPTS", (("sift", 0),))
    sifted = prepare(model)
    r2 = analyze(model, limit_order=4, top_cut_sets=0, prepared=sifted)
    assert sorted(static.compiled.level_kind) == sorted(sifted.compiled.level_kind)
    assert r1.probability is not None and r2.probability is not None
    np.testing.assert_allclose(r2.probability, r1.probability, rtol=EXACT_REL, atol=EXACT_ABS)
    assert r2.mcs_by_order == r1.mcs_by_order
    assert {frozenset(c) for c, _ in r2.cut_sets} == {frozenset(c) for c, _ in r1.cut_sets}
    for ev, imp in r1.importance.items():
        np.testing.assert_allclose(r2.importance[ev].mif, imp.mif, rtol=1e-9, atol=EXACT_ABS)


def test_an_attempt_over_its_budget_is_abandoned() -> None:
    """A poor order is abandoned at its budget (per gate or CUDD memory cap); a later wins."""
    from safety.fta import bdd
    from safety.fta.ccf import expand_ccf
    from safety.fta.formula import build_graph, coalesce, find_modules
    from safety.fta.order import variable_order

    model = read_mef([fta_bench.bench_dir() / "input" / "Aralia" / "jbd9601.xml"])
    graph = coalesce(build_graph(expand_ccf(model)))
    modules, _ = find_modules(graph)
    order = variable_order(graph, modules, "bfs")
    with pytest.raises(bdd._OverBudgetError):
        bdd._compile(graph, modules, order, False, 5_000, False)
    comp = bdd.compile_bdd(graph)
    assert comp.size > 5_000  # found by a later attempt with a larger budget
