"""The FTA tests' shared helper: ``fta_bench.py`` (reads ``../shared/fta-bench``), loaded once.

The tests run in pytest's importlib mode, where a sibling module is not importable by name:
it is registered here as ``fta_bench`` before the test modules are collected.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

if "fta_bench" not in sys.modules:
    _spec = importlib.util.spec_from_file_location(
        "fta_bench", Path(__file__).with_name("fta_bench.py")
    )
    assert _spec and _spec.loader
    _module = importlib.util.module_from_spec(_spec)
    sys.modules["fta_bench"] = _module
    _spec.loader.exec_module(_module)
