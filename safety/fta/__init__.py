"""Fault-tree analysis (IEC 61025, Open-PSA MEF).

Exact BDD probability, minimal cut sets on a ZDD, importance, CCF, uncertainty, SIL figures,
Open-PSA MEF import/export.

>>> from safety.fta import read_mef, analyze
>>> result = analyze(read_mef(["tree.xml"]))          # doctest: +SKIP
>>> result.probability, result.mcs_count              # doctest: +SKIP
"""

from safety.fta.analysis import Importance, Prepared, Result, analyze, prepare
from safety.fta.approximate import Approximation, approximate
from safety.fta.bounds import Bounds, certified_bounds
from safety.fta.ccf import expand_ccf
from safety.fta.errors import AnalysisError, BudgetExceededError, FtaError, MefError, ModelError
from safety.fta.mef_read import read_mef
from safety.fta.mef_write import to_mef, write_mef
from safety.fta.model import BasicEvent, CcfGroup, FaultTreeModel, Gate, HouseEvent
from safety.fta.prime import prime_implicants
from safety.fta.records import from_record, read_record_file
from safety.fta.uncertainty import Uncertainty, monte_carlo, probability_curve, sil

__all__ = [
    "AnalysisError",
    "Approximation",
    "BasicEvent",
    "Bounds",
    "BudgetExceededError",
    "CcfGroup",
    "FaultTreeModel",
    "FtaError",
    "Gate",
    "HouseEvent",
    "Importance",
    "MefError",
    "ModelError",
    "Prepared",
    "Result",
    "Uncertainty",
    "analyze",
    "approximate",
    "certified_bounds",
    "expand_ccf",
    "from_record",
    "monte_carlo",
    "prepare",
    "prime_implicants",
    "probability_curve",
    "read_mef",
    "read_record_file",
    "sil",
    "to_mef",
    "write_mef",
]
