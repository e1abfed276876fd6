"""Safety-related parts records: forceguard's own, and every bad input refused by file/uid/field."""

from __future__ import annotations

from typing import Any

import pytest
import yaml
from pl_corpus import CorpusFactory, component, part, passing_parts, subsystem

from safety.errors import RecordError
from safety.records import Component, SafetyRelatedPart
from safety.store import default_hazards_dir, load


def _refused(corpus: CorpusFactory, files: dict[str, dict[str, Any]]) -> RecordError:
    root = corpus(passing_parts())
    folder = root / "safety-parts"
    for uid, data in files.items():
        # written as YAML text, since the models themselves would refuse the data
        (folder / f"{uid}.yaml").write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    with pytest.raises(RecordError) as caught:
        load(root)
    return caught.value


def test_a_category_3_subsystem_with_one_channel_is_refused(corpus: CorpusFactory) -> None:
    bad = part("SRP-ONE", [subsystem("input", "3", [["CMP-GOOD"]])])
    err = _refused(corpus, {"SRP-ONE": bad})
    assert (err.file, err.uid) == ("safety-parts/SRP-ONE.yaml", "SRP-ONE")
    assert err.field == "subsystems.0"
    assert "category 3 needs 2 channel(s)" in str(err)


def test_a_dc_above_99_9_percent_is_refused(corpus: CorpusFactory) -> None:
    sub = subsystem("input", "3", [["CMP-GOOD"], ["CMP-GOOD"]])
    sub["diagnostics"][0]["estimated"]["value"] = 0.9995
    err = _refused(corpus, {"SRP-DC": part("SRP-DC", [sub])})
    assert err.uid == "SRP-DC"
    assert err.field == "subsystems.0.diagnostics.0.estimated.value"
    assert "less than or equal to 0.999" in str(err)


@pytest.mark.parametrize("years", [0.0, -3.0])
def test_an_mttfd_not_above_zero_is_refused(corpus: CorpusFactory, years: float) -> None:
    err = _refused(corpus, {"CMP-BAD": component("CMP-BAD", mttfd_years=years)})
    assert (err.file, err.uid, err.field) == ("safety-parts/CMP-BAD.yaml", "CMP-BAD", "mttfd_years")


def test_a_ccf_item_that_does_not_exist_is_refused(corpus: CorpusFactory) -> None:
    sub = subsystem("input", "3", [["CMP-GOOD"], ["CMP-GOOD"]])
    sub["ccf"][0]["measure"] = "good_intentions"
    err = _refused(corpus, {"SRP-CCF": part("SRP-CCF", [sub])})
    assert err.field == "subsystems.0.ccf.0.measure"
    assert "separation" in str(err)  # the message lists the valid measures


def test_b10d_without_operation_data_is_refused(corpus: CorpusFactory) -> None:
    err = _refused(corpus, {"CMP-WEAR": component("CMP-WEAR", b10d=1e6)})
    assert err.uid == "CMP-WEAR"
    assert "operation" in str(err)


def test_a_block_naming_no_measure_is_refused(corpus: CorpusFactory) -> None:
    sub = subsystem("input", "B", [["CMP-GOOD"]])
    sub["channels"][0]["blocks"][0]["diagnostic"] = "nothing"
    err = _refused(corpus, {"SRP-DM": part("SRP-DM", [sub])})
    assert "no measure 'nothing'" in str(err)


def test_the_passing_corpus_loads(corpus: CorpusFactory) -> None:
    records = load(corpus(passing_parts()))
    assert isinstance(records.get("SRP-CONTACT-FORCE-2CH"), SafetyRelatedPart)


#: The safety functions of the two-channel mode alone (they compare the two channels).
CHANNEL_CHECKS = {"SF-ENCODER-CROSS", "SF-FORCE-CROSS", "SF-DRIVE-FEEDBACK"}


def test_forceguard_records_give_both_architectures_of_every_function() -> None:
    records = load(default_hazards_dir())
    parts = [r for r in records if isinstance(r, SafetyRelatedPart)]
    for function in records.safety_functions:
        mine = {p.architecture: p for p in parts if p.function.uid == function.uid}
        both = {"two_channel"} if function.uid in CHANNEL_CHECKS else {"single_channel"}
        assert set(mine) == both | {"two_channel"}, function.uid
        double = mine["two_channel"]
        if "single_channel" in mine:
            single = mine["single_channel"]
            assert single.implemented
            assert {s.category.value for s in single.subsystems} == {"B"}
        assert double.implemented  # the two-channel mode: plant and guard, in simulation
        assert {s.category.value for s in double.subsystems} == {"3"}
        assert "implemented in simulation" in double.description


def test_forceguard_component_data_says_where_it_comes_from() -> None:
    records = load(default_hazards_dir())
    components = [r for r in records if isinstance(r, Component)]
    assert components
    for c in components:
        assert c.verified or "Assumption" in c.source, c.uid
