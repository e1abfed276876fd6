"""forceguard's own assessment in hazards/: coverage, the C5 monitor table, generated trees."""

from __future__ import annotations

import importlib
import itertools
import math
from collections import Counter

import numpy as np
import pytest

from safety.graph import (
    fault_tree_graph,
    generate_all,
    generate_fault_tree,
    to_dot,
    trace_graph,
)
from safety.pl.verify import verify
from safety.records import FaultTree, Guideword
from safety.store import RecordSet, default_hazards_dir, load

# Contract C5 (monitor id -> safety-function uid), typed here independently of hazards/.
C5 = {
    "finite_values": "SF-FINITE", "contact_force": "SF-CONTACT-FORCE",
    "force_rate": "SF-FORCE-RATE", "cartesian_error": "SF-CART-ERROR",
    "joint_error": "SF-JOINT-ERROR", "joint_speed": "SF-JOINT-SPEED", "tcp_speed": "SF-TCP-SPEED",
    "elbow_speed": "SF-ELBOW-SPEED", "joint_limits": "SF-JOINT-LIMITS",
    "torque_limit": "SF-TORQUE-LIMIT", "sensor_sanity": "SF-SENSOR-SANITY",
    "singularity": "SF-SINGULARITY", "ik_jump": "SF-IK-JUMP", "watchdog": "SF-WATCHDOG",
    "workspace": "SF-WORKSPACE", "stop_input": "SF-STOP-INPUT",
    "reduced_speed": "SF-REDUCED-SPEED",
    # the two-channel mode's channel checks
    "encoder_cross": "SF-ENCODER-CROSS", "force_cross": "SF-FORCE-CROSS",
    "drive_feedback": "SF-DRIVE-FEEDBACK",
    "parameter_integrity": "SF-PARAM-INTEGRITY",
}  # fmt: skip
# Fault kinds the fault-injection layer offers.
SIMULATED = {
    "force_dropout", "force_freeze", "force_bias", "force_gain", "force_spike", "force_noise",
    "force_nan", "encoder_offset", "encoder_stuck", "torque_loss", "torque_saturation",
    "torque_runaway", "comm_delay", "packet_loss", "reference_freeze", "wall_shift",
    "wall_removed", "obstacle", "payload", "stop_demand", "presence", "encoder2_offset",
    "torque_sensor_bias", "sto_stuck", "brake_not_holding", "controller_hang", "power_loss",
    "config_tamper",
}  # fmt: skip


@pytest.fixture(scope="module")
def records() -> RecordSet:
    return load(default_hazards_dir())


def test_size_of_the_assessment(records: RecordSet) -> None:
    active = [h for h in records.hazards if h.active]
    assert len(active) >= 12
    assert len(records.hazards) + len(records.fmea_entries) >= 30
    assert len(records.hazop_entries) >= 40
    uids = sorted(h.uid for h in records.hazards)
    assert uids == [f"HZ-{i:03d}" for i in range(1, len(uids) + 1)]  # none deleted or skipped


def test_one_safety_function_per_c5_monitor(records: RecordSet) -> None:
    assert {f.monitor_id: f.uid for f in records.safety_functions} == C5


def test_every_active_hazard_is_mitigated_and_testable(records: RecordSet) -> None:
    for hz in records.hazards:
        if not hz.active:
            assert hz.retired_reason
            continue
        if hz.out_of_scope is not None:  # the integrator's measure, stated with its standard
            assert hz.out_of_scope.integrator_measure and hz.out_of_scope.standard
            assert hz.verification == "analysis" and hz.verification_note, hz.uid
            continue
        assert records.mitigations(hz.uid), hz.uid
        if hz.verification == "simulation":
            assert hz.faults and set(hz.faults) <= SIMULATED, hz.uid
        else:
            assert hz.verification_note, hz.uid
        fn_hazards = {h.uid for f in records.safety_functions for h in f.hazards}
        assert hz.uid in fn_hazards


def test_every_study_pair_meets_every_guideword(records: RecordSet) -> None:
    (study,) = records.hazop_studies
    entries = Counter((e.element, e.characteristic, e.guideword) for e in records.hazop_entries)
    elements = {e.name for e in study.elements}
    assert {"force_signal", "encoder_signals", "reference_trajectory", "ik_output",
            "torque_command", "contact_surface", "control_cycle", "stop_path", "brakes",
            "operator", "configuration", "force_setpoint"} <= elements  # fmt: skip
    reasons = [t for e in study.elements for c in e.characteristics
               for t in c.not_meaningful.values()]  # fmt: skip
    assert len(reasons) == len(set(reasons))  # each reason is written for its own deviation
    for element in study.elements:
        for char in element.characteristics:
            for g in Guideword:
                covered = entries[(element.name, char.name, g)] > 0
                assert covered != (g in char.not_meaningful), (element.name, char.name, g)


def test_fmea_covers_the_components(records: RecordSet) -> None:
    items = " ".join(e.item for e in records.fmea_entries).lower()
    for word in ("force", "encoder", "drive", "brake", "computer", "ik", "communication", "tool",
                 "fixture", "monitor"):  # fmt: skip
        assert word in items, word
    assert all(e.revised is None or e.revised.severity == e.ratings.severity
               for e in records.fmea_entries)  # fmt: skip


def test_stored_trees_cover_the_four_top_events(records: RecordSet) -> None:
    titles = " | ".join(t.title.lower() for t in records.fault_trees)
    for top in ("excessive contact force", "unintended motion or overspeed",
                "loss of position control", "contact outside the task area"):  # fmt: skip
        assert top in titles


def test_generated_trees_show_what_each_monitor_buys(records: RecordSet) -> None:
    trees = generate_all(records)
    in_scope = {h.uid for h in records.hazards if h.active and h.out_of_scope is None}
    assert in_scope <= set(trees) <= {h.uid for h in records.hazards if h.active}
    tree = trees["HZ-015"]
    by_id = {g.id: g for g in tree.gates}
    gate = by_id["G-FMEA-022"]
    assert gate.kind == "and"
    assert gate.inputs == ("C-FMEA-022", "F-SF-WORKSPACE", "F-SF-CART-ERROR", "F-SF-TCP-SPEED")
    events = {e.id: e for e in tree.basic_events}
    # the function's PFHd as implemented (PL verification), never its target (circular)
    workspace = events["F-SF-WORKSPACE"]
    implemented = [r for r in verify(records) if r.function == "SF-WORKSPACE" and r.implemented]
    assert workspace.failure_rate == max(r.pfhd for r in implemented if r.pfhd is not None)
    assert workspace.failure_rate != records.safety_function("SF-WORKSPACE").target_pfhd
    assert workspace.data_source and "SRP-WORKSPACE-1CH" in workspace.data_source
    assert tree.hazard is not None
    assert tree.hazard.fingerprint == records.fingerprint("HZ-015")
    # a cause with no detecting function enters the top OR directly (FMEA-024 for HZ-001)
    assert "C-FMEA-024" in by_id_top(generate_fault_tree(records, "HZ-001"))


def by_id_top(tree: FaultTree) -> tuple[str, ...]:
    return next(g.inputs for g in tree.gates if g.id == tree.top_event)


def test_dot_is_deterministic_and_sorted(records: RecordSet) -> None:
    tree = generate_fault_tree(records, "HZ-001")
    first = to_dot(fault_tree_graph(tree))
    reversed_tree = tree.model_copy(update={"basic_events": tree.basic_events[::-1],
                                            "gates": tree.gates[::-1]})  # fmt: skip
    assert to_dot(fault_tree_graph(reversed_tree)) == first
    assert first.startswith("digraph forceguard {") and first.endswith("}\n")
    node_lines = [line for line in first.splitlines() if "[label=" in line]
    assert node_lines == sorted(node_lines)
    trace = to_dot(trace_graph(records))
    assert '"SF-CONTACT-FORCE" -> "SR-001";' in trace
    assert '"SR-001" -> "HZ-001";' in trace


def _probabilities(tree: FaultTree) -> dict[str, float]:
    p = {}
    for be in tree.basic_events:
        if be.probability is not None:
            p[be.id] = be.probability
        else:
            assert be.failure_rate is not None and be.mission_time_h is not None
            p[be.id] = -math.expm1(-be.failure_rate * be.mission_time_h)
    p.update({ue.id: ue.probability for ue in tree.undeveloped_events})
    return p


def _truth(tree: FaultTree, values: dict[str, bool]) -> bool:
    gates = {g.id: g for g in tree.gates}

    def ev(node: str) -> bool:
        if node not in gates:
            return values[node]
        g = gates[node]
        ins = [ev(i) for i in g.inputs]
        return {
            "and": all(ins), "or": any(ins), "nand": not all(ins), "nor": not any(ins),
            "xor": sum(ins) == 1, "not": not ins[0], "inhibit": all(ins),
            "atleast": g.k is not None and sum(ins) >= g.k,
        }[g.kind]  # fmt: skip

    return ev(tree.top_event)


def exact_by_enumeration(tree: FaultTree) -> float:
    """P(top) by summing over every state of the basic/undeveloped events (small trees only)."""
    p = _probabilities(tree)
    names = sorted(p)
    fixed = {he.id: he.state for he in tree.house_events}
    total = 0.0
    for bits in itertools.product((False, True), repeat=len(names)):
        weight = math.prod(p[n] if b else 1.0 - p[n] for n, b in zip(names, bits, strict=True))
        if _truth(tree, dict(zip(names, bits, strict=True)) | fixed):
            total += weight
    return total


# Agreement between the brute-force oracle and the BDD engine: both are exact, so only
# floating-point summation order differs [probability, dimensionless].
P_RTOL = 1e-9
P_ATOL = 1e-15


def test_trees_compute_and_agree_with_the_fta_engine(records: RecordSet) -> None:
    trees = [*records.fault_trees, generate_fault_tree(records, "HZ-013")]
    exact = {t.uid: exact_by_enumeration(t) for t in trees}
    for uid, value in exact.items():
        # the stored trees: rare top events with monitors in place; the generated one takes
        # the PFHd the functions achieve as implemented (single channel, category B, about
        # 3.7e-5/h): over the 8760 h mission a function fails with probability ≈ 0.28, so
        # its top event is no rare event
        upper = 1.0 if uid.startswith("FT-HZ-") else 0.05
        assert 0.0 < value < upper, uid
    try:
        fta = importlib.import_module("safety.fta")
        from_record, analyze = fta.from_record, fta.analyze
    except (ImportError, AttributeError):
        pytest.skip("safety.fta.from_record/analyze not available yet (oracle part passed)")
    for tree in trees:
        result = analyze(from_record(tree))
        np.testing.assert_allclose(result.probability, exact[tree.uid], rtol=P_RTOL, atol=P_ATOL)
        assert result.mcs_count >= 1


def test_fault_kinds_agree_with_the_fault_injection_layer(records: RecordSet) -> None:
    faults = pytest.importorskip("sim.faults")
    registry = set(faults.FAULT_KINDS) | set(faults.CONFIGURATION_KINDS)
    assert records.analysis is not None
    assert set(records.analysis.fault_kinds) == registry
    named = {k for r in (*records.hazards, *records.hazop_entries, *records.fmea_entries)
             for k in r.faults}  # fmt: skip
    assert named <= registry


def test_monitor_ids_agree_with_the_monitors_package(records: RecordSet) -> None:
    pytest.importorskip("monitors")
    base = importlib.import_module("monitors.base")
    found: dict[str, str] = {}
    for name in ("error_bounds", "finite", "force", "limits", "sensor", "singularity", "speed",
                 "watchdog", "workspace", "stop_input", "reduced_speed", "cross_encoder",
                 "cross_force", "drive_feedback", "integrity"):  # fmt: skip
        module = importlib.import_module(f"monitors.{name}")
        for obj in vars(module).values():
            if (
                isinstance(obj, type)
                and issubclass(obj, base.MonitorBase)
                and "monitor_id" in vars(obj)
            ):
                found[obj.monitor_id] = obj.safety_function_id
    assert found == {f.monitor_id: f.uid for f in records.safety_functions}


def test_plr_comes_from_the_unmitigated_graph_and_f_from_exposure(records: RecordSet) -> None:
    assert records.analysis is not None
    tasks = {t.id: t for t in records.analysis.exposure}
    used = set()
    for hz in records.hazards:
        assert hz.risk_after is None, hz.uid  # residual risk is PL achieved, not a re-rating
        graph = hz.risk_before
        assert graph.frequency_basis.value == "exposure", hz.uid
        assert graph.exposure in tasks and tasks[graph.exposure].frequency is graph.frequency
        assert graph.severity.value == "S2" or graph.severity_evidence is not None, hz.uid
        used.add(graph.exposure)
    assert used == set(tasks)  # no exposure task is left unused
    assert all(t.assumption for t in tasks.values())  # honest: no cell has been observed


def test_stored_trees_cite_sources_and_carry_common_cause(records: RecordSet) -> None:
    from safety.report.sections_fta import mission_time_h, pfh_avg
    from safety.validation import validate

    fta = importlib.import_module("safety.fta")
    for tree in records.fault_trees:
        events = (*tree.basic_events, *tree.undeveloped_events)
        assert all(e.data_source for e in events), tree.uid
        ccf = [e for e in tree.basic_events if e.common_cause is not None]
        assert ccf, tree.uid  # every stored tree ANDs functions of the one guard process
        mission = mission_time_h(tree, 8760.0)
        assert mission == 8760.0
        p = fta.analyze(fta.from_record(tree)).to_json()["probability"]
        assert pfh_avg(p, mission) == pytest.approx(p / 8760.0, rel=1e-12)
        # without its beta event the tree is refused: the AND gates assume independence
        stripped = tree.model_copy(
            update={"basic_events": tuple(e for e in tree.basic_events if e.common_cause is None)}
        )
        changed = RecordSet(
            records.origin, records.analysis, records.documents,
            {**records.records, tree.uid: stripped}, records.files,
        )  # fmt: skip
        assert any(i.rule == "tree-ccf" and i.uid == tree.uid for i in validate(changed))


def test_hazard_identification_covers_the_modes_and_causes(records: RecordSet) -> None:
    modes = {m.value for h in records.hazards for m in h.operating_modes}
    assert {"teach", "maintenance", "standstill"} <= modes
    titles = " | ".join(h.title.lower() for h in records.hazards if h.active)
    for topic in ("teaches", "maintenance", "emergency stop", "power loss", "restart",
                  "elbow or links", "brake", "hangs", "configuration", "pressure", "works loose",
                  "friction and edges"):  # fmt: skip
        assert topic in titles, topic
