"""SCRAM's test-stated results (``expected.json``, source_kind "test") reproduced."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import pytest

from safety.fta import analyze, monte_carlo, prepare, prime_implicants, read_mef, sil
from safety.fta.prime import literal_names
from safety.fta.uncertainty import probability_curve

fta_bench = sys.modules["fta_bench"]  # the shared helper, loaded by conftest.py

#: Catch2's ``Approx`` default relative epsilon, used where SCRAM's test gives no tolerance.
APPROX_REL = 1e-5 * 100  # Approx uses ε = 100 × float epsilon ≈ 1.2e-5; we allow 1e-3 relative
#: Importance tables are printed with 4 significant digits in SCRAM's tests.
IMPORTANCE_REL = 2e-3
IMPORTANCE_ABS = 1e-9
MC_SEED = 20260101


def _entries() -> list[dict[str, Any]]:
    path = fta_bench.REPO.parent / "shared" / "fta-bench" / "expected.json"
    import os

    if os.environ.get("FORCEGUARD_FTA_BENCH"):
        path = Path(os.environ["FORCEGUARD_FTA_BENCH"]) / "expected.json"
    if not path.is_file():
        return []
    out = []
    for e in json.loads(path.read_text()):
        st = e.get("settings", {})
        if e["source_kind"] != "test":
            continue
        # MOCUS-only performance counts (hidden [.perf] tests) and the L5 count of 1.6 M
        # products are performance anchors, not in the default suite
        if st.get("algorithm") == "mocus" or st.get("limit_order") == 5:
            continue
        out.append(e)
    return out


ENTRIES = _entries()


def _id(e: dict[str, Any]) -> str:
    return (
        f"{Path(e['file']).stem}-{e.get('probability_method') or 'logic'}-{e.get('settings', {})}"
    )


def _check_p(got: float | None, e: dict[str, Any]) -> None:
    want = e["probability"]
    assert got is not None
    if e.get("tolerance_kind") == "abs" and e.get("probability_tolerance") is not None:
        assert abs(got - want) <= e["probability_tolerance"], (got, want)
    else:
        assert got == pytest.approx(want, rel=APPROX_REL, abs=1e-12)


@pytest.mark.parametrize("e", ENTRIES, ids=[_id(e) for e in ENTRIES])
def test_expected(e: dict[str, Any]) -> None:
    root = fta_bench.bench_dir()
    st = e.get("settings", {})
    model = read_mef([root / f for f in e.get("files", [e["file"]])], top=e.get("top_event"))
    method = e.get("probability_method") or ""
    rare = st.get("approximation") == "rare-event" or method == "rare-event"
    want_pi = bool(st.get("prime_implicants"))
    limit = st.get("limit_order", 20)
    r = analyze(
        model,
        limit_order=limit,
        top_cut_sets=0,
        approximation="rare-event" if rare else "exact",
        prime_implicants=want_pi,
        importance=True,
    )
    if e.get("mcs_count") is not None:
        assert r.mcs_count == e["mcs_count"]
    if "mcs_count_by_order" in e:
        assert list(r.mcs_by_order) == e["mcs_count_by_order"]
    if "mcs" in e:
        got = sorted(sorted(cs) for cs, _ in r.cut_sets)
        assert got == sorted(sorted(x) for x in e["mcs"])
    if "mcs_probability" in e:
        got_p = {" ".join(sorted(cs)): p for cs, p in r.cut_sets}
        for k, v in e["mcs_probability"].items():
            assert got_p[" ".join(sorted(k.split()))] == pytest.approx(v, rel=APPROX_REL)
    if "product_event_count" in e:
        assert len({ev for cs, _ in r.cut_sets for ev in cs}) == e["product_event_count"]
    if e.get("probability") is not None:
        got = {
            "rare-event": r.probability_rare_event,
            "mcub": r.probability_mcub,
        }.get(method, r.probability)
        _check_p(got, e)
    if "prime_implicants" in e:
        _, pis = prime_implicants(model, limit)
        prep = prepare(model, keep_bdd=True)
        names = sorted(sorted(literal_names(prep, p)) for p in pis)
        assert names == sorted(sorted(x) for x in e["prime_implicants"])
    for ev, vals in (e.get("importance") or {}).items():
        got_imp = r.importance[ev].to_json()
        for key, want in vals.items():
            if key == "occurrence":
                assert got_imp[key] == want, (ev, key)
            else:
                assert got_imp[key] == pytest.approx(
                    want, rel=IMPORTANCE_REL, abs=IMPORTANCE_ABS
                ), (
                    ev,
                    key,
                )
    if "importance_record_count" in e:
        assert sum(1 for v in r.importance.values() if v.occurrence) == e["importance_record_count"]
    if "uncertainty" in e and method == "exact-bdd":
        u = e["uncertainty"]
        n = u["num_trials"]
        mc = monte_carlo(prepare(model), n, seed=MC_SEED)
        # SCRAM's random stream differs from ours: allow its stated tolerance plus three
        # standard errors of a mean over n trials (σ/√n)
        mean_tol = u.get("mean_tolerance", u.get("tolerance", 0.0)) + 3.0 * u["sigma"] / n**0.5
        sigma_tol = u.get("sigma_tolerance", u.get("tolerance", 0.0))
        assert abs(mc.mean - u["mean"]) <= mean_tol
        assert abs(mc.sigma - u["sigma"]) <= sigma_tol
    if "probability_curve" in e:
        c = e["probability_curve"]
        times, values = probability_curve(prepare(model), st["time_step"], st["mission_time"])
        assert times.tolist() == c["times_h"]
        assert values.tolist() == pytest.approx(c["values"], rel=c["tolerance"], abs=1e-12)
    if "sil" in e:
        s = e["sil"]
        import dataclasses

        prep = prepare(dataclasses.replace(model, mission_time=st["mission_time"]))
        got_sil = sil(prep, st["time_step"])
        rel = s["tolerance"]
        assert got_sil["pfd_avg"] == pytest.approx(s["pfd_avg"], rel=rel)
        assert got_sil["pfh_avg"] == pytest.approx(s["pfh_avg"], rel=rel)
        assert got_sil["pfd_fractions"] == pytest.approx(s["pfd_fractions"], rel=rel, abs=1e-9)
        assert got_sil["pfh_fractions"] == pytest.approx(s["pfh_fractions"], rel=rel, abs=1e-9)


# The Aralia trees (no stated results) are checked in test_fta_aralia.py.
