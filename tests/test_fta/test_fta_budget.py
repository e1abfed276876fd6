"""The exact BDD's budget (``time_limit``/``node_limit``, ``--time-limit``) and the
approximation from truncated cut sets that ``--approximate`` reports when it is exhausted."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from safety.cli import main
from safety.fta import analyze, prepare, read_mef
from safety.fta.approximate import approximate
from safety.fta.errors import AnalysisError, BudgetExceededError

#: Sums and products of a few probabilities in double precision: only rounding differs.
ATOL = 1e-12  # [-] probability
RTOL = 1e-10  # [-]
#: A wall-time budget every tree with at least one gate exceeds [s] (checked after a gate).
TINY = 1e-9

TREE = """<?xml version="1.0"?>
<opsa-mef><define-fault-tree name="T">
  <define-gate name="top"><or><gate name="g"/><gate name="v"/><gate name="n"/></or></define-gate>
  <define-gate name="g"><and><basic-event name="A"/><basic-event name="B"/></and></define-gate>
  <define-gate name="v"><atleast min="2"><basic-event name="C"/><basic-event name="D"/>
    <basic-event name="E"/></atleast></define-gate>
  <define-gate name="n"><and><basic-event name="F"/><not><basic-event name="A"/></not>
  </and></define-gate>
</define-fault-tree>
<model-data>
  <define-basic-event name="A"><float value="0.1"/></define-basic-event>
  <define-basic-event name="B"><float value="0.2"/></define-basic-event>
  <define-basic-event name="C"><float value="0.3"/></define-basic-event>
  <define-basic-event name="D"><float value="0.4"/></define-basic-event>
  <define-basic-event name="E"><float value="0.5"/></define-basic-event>
  <define-basic-event name="F"><float value="0.05"/></define-basic-event>
</model-data></opsa-mef>
"""
#: Cut sets with the negative literal ¬A dropped: AB, CD, CE, DE, F.
CUT_SETS = [0.1 * 0.2, 0.3 * 0.4, 0.3 * 0.5, 0.4 * 0.5, 0.05]


@pytest.fixture
def tree(tmp_path: Path) -> Path:
    f = tmp_path / "tree.xml"
    f.write_text(TREE)
    return f


def test_tiny_time_limit_raises_naming_the_top_event(tree: Path) -> None:
    with pytest.raises(BudgetExceededError) as info:
        prepare(read_mef([tree]), time_limit=TINY)
    err = info.value
    assert isinstance(err, AnalysisError)
    assert err.top == "top"
    assert err.nodes > 0
    assert "exact probability not reached within 1e-09 s" in str(err)
    assert "--time-limit 0" in str(err)
    with pytest.raises(BudgetExceededError):
        analyze(read_mef([tree]), time_limit=TINY)


def test_no_limit_and_default_limit_give_the_exact_value(tree: Path) -> None:
    unbounded = analyze(read_mef([tree]), time_limit=0.0)
    default = analyze(read_mef([tree]))
    assert unbounded.probability is not None
    assert default.probability is not None
    np.testing.assert_allclose(default.probability, unbounded.probability, atol=ATOL, rtol=RTOL)


def test_negative_limits_are_refused(tree: Path) -> None:
    with pytest.raises(AnalysisError, match="time_limit"):
        prepare(read_mef([tree]), time_limit=-1.0)
    assert main(["fta", "analyze", str(tree), "--time-limit", "-1"]) == 2


def test_cli_budget_exhausted_exits_3_with_one_line(
    tree: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["fta", "analyze", str(tree), "--time-limit", str(TINY)]) == 3
    cap = capsys.readouterr()
    assert cap.out == ""
    lines = cap.err.strip().splitlines()
    assert len(lines) == 1
    assert str(tree) in lines[0]
    assert "'top'" in lines[0]
    assert "the BDD reached" in lines[0]


def test_cli_approximate_json_has_no_exact_probability(
    tree: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["fta", "analyze", str(tree), "--time-limit", str(TINY), "--approximate", "--json"]
    assert main(argv) == 0
    cap = capsys.readouterr()
    out = json.loads(cap.out)
    assert out["probability"] is None
    assert out["approximate"] is True
    assert "exact probability not reached" in out["exact_error"]
    assert out["truncation"]["limit_order"] == 4
    assert "APPROXIMATE" in out["truncation"]["note"]
    assert out["mcs_count"] == len(CUT_SETS)
    np.testing.assert_allclose(out["probability_rare_event"], sum(CUT_SETS), atol=ATOL, rtol=RTOL)
    mcub = 1.0 - float(np.prod([1.0 - q for q in CUT_SETS]))
    np.testing.assert_allclose(out["probability_mcub"], mcub, atol=ATOL, rtol=RTOL)
    assert "warning" in cap.err


def test_approximation_truncates_by_order_and_cutoff(tree: Path) -> None:
    model = read_mef([tree])
    first = approximate(model, limit_order=1)
    assert first.mcs_by_order == (1,)
    np.testing.assert_allclose(first.probability_rare_event, 0.05, atol=ATOL, rtol=RTOL)
    cut = approximate(model, cutoff=0.1)  # keeps CD, CE, DE
    assert cut.mcs_count == 3
    assert cut.truncation["dropped_by_cutoff"] == 2
    np.testing.assert_allclose(cut.probability_rare_event, 0.12 + 0.15 + 0.2, atol=ATOL, rtol=RTOL)
    with pytest.raises(AnalysisError):
        approximate(model, limit_order=0)


@pytest.mark.parametrize("order", [1, 2, 3])
def test_approximation_matches_exact_cut_sets_on_coherent_aralia(order: int) -> None:
    base = Path(__file__).resolve().parents[3] / "shared" / "fta-bench" / "input" / "Aralia"
    if not (base / "das9201.xml").exists():
        pytest.skip("fta-bench absent")
    model = read_mef([base / "das9201.xml"])
    exact = analyze(model, limit_order=order, time_limit=0.0)
    approx = approximate(model, limit_order=order)
    assert exact.probability_rare_event is not None
    assert exact.probability_mcub is not None
    assert approx.mcs_count == exact.mcs_count
    np.testing.assert_allclose(
        approx.probability_rare_event, exact.probability_rare_event, atol=ATOL, rtol=RTOL
    )
    np.testing.assert_allclose(
        approx.probability_mcub, exact.probability_mcub, atol=ATOL, rtol=RTOL
    )


def _k_of_n_tree(path: Path, k: int, n: int, p: float) -> Path:
    events = "".join(f'<basic-event name="e{i}"/>' for i in range(n))
    data = "".join(
        f'<define-basic-event name="e{i}"><float value="{p}"/></define-basic-event>'
        for i in range(n)
    )
    path.write_text(
        '<?xml version="1.0"?><opsa-mef><define-fault-tree name="K">'
        f'<define-gate name="top"><atleast min="{k}">{events}</atleast></define-gate>'
        f"</define-fault-tree><model-data>{data}</model-data></opsa-mef>"
    )
    return path


def test_operation_refused_by_cudds_memory_cap_falls_through_to_the_next_attempt(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A budgeted attempt whose CUDD operation fails under the memory cap (``ite`` of a
    k-of-n gate gives a NULL node: ValueError) is abandoned for the next attempt."""
    import math

    import safety.fta.bdd as bdd_mod

    k, n, p = 60, 120, 0.5  # a 3 600-node threshold BDD: CUDD must grow its tables
    exact = sum(math.comb(n, j) * p**j * (1 - p) ** (n - j) for j in range(k, n + 1))
    monkeypatch.setattr(bdd_mod, "_memory_cap", lambda _bdd, _budget: 1)  # [B]: growth fails
    monkeypatch.setattr(bdd_mod, "ATTEMPTS", (("bfs", 10**6), ("dfs", 10**6), ("sift", 0)))
    got = analyze(read_mef([_k_of_n_tree(tmp_path / "k.xml", k, n, p)]), limit_order=0)
    assert got.statistics["variable_order"] == "sift"
    assert got.probability is not None
    np.testing.assert_allclose(got.probability, exact, atol=ATOL, rtol=RTOL)


#: Wall time past ``--time-limit`` allowed for the hard limit [s]: parsing and preprocessing
#: nus9601 (≈ 0.3 s idle), forking, killing and reaping the child, on a loaded 2-core machine.
HARD_LIMIT_SLACK = 4.0


def test_time_limit_is_hard_inside_one_long_cudd_operation() -> None:
    """nus9601's expensive attempts spend minutes in single CUDD operations (one > 24 min);
    they run in a child process killed at the deadline, so the limit holds."""
    import time

    from safety.fta.isolate import can_fork

    base = Path(__file__).resolve().parents[3] / "shared" / "fta-bench" / "input" / "Aralia"
    if not (base / "nus9601.xml").exists():
        pytest.skip("fta-bench absent")
    if not can_fork():
        pytest.skip("no os.fork: the limit is checked between gates only")
    limit = 4.0  # [s]
    start = time.perf_counter()
    with pytest.raises(BudgetExceededError) as info:
        prepare(read_mef([base / "nus9601.xml"]), time_limit=limit)
    assert time.perf_counter() - start < limit + HARD_LIMIT_SLACK
    assert info.value.top == "r1"
    assert "exact probability not reached within 4 s" in str(info.value)
