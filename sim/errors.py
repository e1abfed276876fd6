"""Errors raised by :mod:`sim`; every one subclasses :class:`SimError`.

Each has a builtin co-parent (``ValueError``), so code that catches the builtin keeps working.
"""

from __future__ import annotations


class SimError(Exception):
    """Base of every error raised by :mod:`sim`."""


class ConfigError(SimError, ValueError):
    """A plant, task or run configuration value is invalid.

    Attributes:
        field: The configuration field or argument.
        value: The rejected value.
        reason: Why it is rejected (lists the valid choices where there are some).
    """

    def __init__(self, field: str, value: object, reason: str) -> None:
        self.field = field
        self.value = value
        self.reason = reason
        super().__init__(f"invalid {field}={value!r}: {reason}")


class TaskError(SimError, ValueError):
    """A task does not keep its protocol (e.g. ``references`` returned the wrong count).

    Attributes:
        problem: What the task did.
    """

    def __init__(self, problem: str) -> None:
        self.problem = problem
        super().__init__(problem)


class PlantError(SimError, ValueError):
    """The MuJoCo model or binding is not what the plant reads (a contact layout, its data).

    Attributes:
        problem: What is wrong.
    """

    def __init__(self, problem: str) -> None:
        self.problem = problem
        super().__init__(problem)


class VideoUnavailableError(SimError, RuntimeError):
    """The video cannot be made here: no headless OpenGL, or no encoder for the format.

    Attributes:
        missing: What is missing, and how to install it (one line).
    """

    def __init__(self, missing: str) -> None:
        self.missing = missing
        super().__init__(missing)


__all__ = ["ConfigError", "PlantError", "SimError", "TaskError", "VideoUnavailableError"]
