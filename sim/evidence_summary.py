"""A campaign's summary: per fault kind, the detection counts, bounds and latencies.

:func:`summarise` turns the run records of ``runs.jsonl`` into the ``campaign.json`` content
(:class:`safety.pl.campaign.Campaign`): injected, detected in time or late, missed, the
monitors that detected, the Clopper–Pearson lower bound and the detection latencies.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from typing import Any

import numpy as np

_DIGITS = 6  # rounding of the stored bounds and latencies (schema tolerance 1e-6)


def summarise(
    runs: Sequence[dict[str, Any]],
    meta: dict[str, Any],
    created: str,
) -> dict[str, Any]:
    """The ``campaign.json`` content (validated against :class:`safety.pl.campaign.Campaign`)."""
    from safety.pl.campaign import Campaign
    from safety.pl.stats import clopper_pearson_lower

    confidence = float(meta["confidence"])
    kinds: dict[str, Any] = {}
    for kind in meta["kinds"]:
        mine = [r for r in runs if r["kind"] == kind]
        counts = Counter(r["detection"] for r in mine)
        latencies = sorted(
            float(r["detected_after_s"]) for r in mine if r["detected_after_s"] is not None
        )
        result: dict[str, Any] = {
            "injected": len(mine),
            "detected_in_time": counts["in_time"],
            "detected_late": counts["late"],
            "missed": counts["missed"],
            "response_time_s": float(mine[0]["response_time_s"]),
            "monitors": dict(sorted(Counter(r["monitor"] for r in mine if r["monitor"]).items())),
            "lower_bound": round(
                clopper_pearson_lower(counts["in_time"], len(mine), (1.0 - confidence) / 2),
                _DIGITS,
            ),
        }
        if latencies:
            arr = np.asarray(latencies)
            result["latency"] = {
                "min_s": round(float(arr[0]), _DIGITS),
                "median_s": round(float(np.median(arr)), _DIGITS),
                "p95_s": round(float(np.percentile(arr, 95.0)), _DIGITS),
                "max_s": round(float(arr[-1]), _DIGITS),
            }
        kinds[kind] = result
    data = {
        "schema_version": "1",
        "commit": meta["commit"],
        "robot": meta["robot"],
        "task": meta["task"],
        "created": created,
        "seeds": list(meta["seeds"]),
        "confidence": confidence,
        "fault_kinds": kinds,
    }
    if meta.get("architecture", "single_channel") != "single_channel":
        data["architecture"] = meta["architecture"]
    Campaign.model_validate(data)  # the file must be what `forceguard pl` reads
    return data


__all__ = ["summarise"]
