"""Errors raised by :mod:`safety.fta`; every one subclasses :class:`safety.errors.SafetyError`."""

from __future__ import annotations

from typing import Any

from safety.errors import SafetyError


class FtaError(SafetyError):
    """Base of every fault-tree error."""


class MefError(FtaError, ValueError):
    """An Open-PSA MEF file cannot be read: malformed, hostile or not a model.

    Attributes:
        file: The file that failed.
        problem: What is wrong with it.
    """

    def __init__(self, file: str, problem: str) -> None:
        self.file = file
        self.problem = problem
        super().__init__(f"{file}: {problem}")


class ModelError(FtaError, ValueError):
    """A fault-tree model is inconsistent (unknown id, cycle, bad gate arity, bad number).

    Attributes:
        element: The id of the offending gate, event, parameter or group ("" for the model).
        problem: What is wrong.
    """

    def __init__(self, element: str, problem: str) -> None:
        self.element = element
        self.problem = problem
        super().__init__(f"{element}: {problem}" if element else problem)


class AnalysisError(FtaError, RuntimeError):
    """An analysis cannot be carried out (a resource limit, an unsupported request).

    Attributes:
        problem: What went wrong.
    """

    def __init__(self, problem: str) -> None:
        self.problem = problem
        super().__init__(problem)


class BudgetExceededError(AnalysisError):
    """The exact BDD was not reached within its time or node budget.

    Attributes:
        top: Id of the top event ("" when not known where it was raised).
        time_limit: The wall-time limit [s] (0: none).
        node_limit: The node limit of the last attempt (0: none).
        nodes: Live BDD nodes when the computation was abandoned (−1: not known, the build
            was stopped in a child process).
        elapsed: Wall time spent [s].
    """

    def __init__(
        self,
        top: str,
        time_limit: float,
        node_limit: int,
        nodes: int,
        elapsed: float,
        method: str = "bdd",
    ) -> None:
        self.top = top
        self.time_limit = time_limit
        self.node_limit = node_limit
        self.nodes = nodes
        self.elapsed = elapsed
        self.method = method
        limits = []
        if time_limit:
            limits.append(f"{time_limit:g} s")
        if node_limit:
            limits.append(f"{node_limit} nodes")
        what = f"top event {top!r}: " if top else ""
        super().__init__(
            f"{what}exact probability not reached within {' / '.join(limits) or 'the budget'}"
            f" ({elapsed:.1f} s spent); "
            + (
                "the model count was stopped; try --time-limit 0"
                if method == "wmc"
                else (
                    f"the BDD reached {nodes} nodes" if nodes >= 0 else "the BDD build was stopped"
                )
                + "; try --time-limit 0, weighted model counting (--wmc)"
            )
            + " or an approximation (--approximate)"
        )

    def __reduce__(self) -> tuple[Any, ...]:
        return (
            type(self),
            (self.top, self.time_limit, self.node_limit, self.nodes, self.elapsed, self.method),
        )


__all__ = ["AnalysisError", "BudgetExceededError", "FtaError", "MefError", "ModelError"]
