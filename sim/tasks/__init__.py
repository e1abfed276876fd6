"""Tasks as data: task files (YAML, validated), their surfaces and paths, and their runs.

* :func:`load_task` reads a built-in task by name (:func:`task_names`) or a task file; the
  result is validated (:class:`~sim.tasks.spec.TaskSpec`) and every error names the file, the
  field and the value (:class:`TaskFileError`).
* :func:`build_task` places it for an arm and a scheme family and checks the reach before any
  run; the result, a :class:`SurfaceTask`, gives the loop its references, each with the
  surface normal the schemes' force axes follow.
"""

from sim.tasks.build import build_task, check_reach
from sim.tasks.load import LoadedTask, TaskFileError, load_task, task_names
from sim.tasks.runtime import SurfaceTask
from sim.tasks.spec import TaskSpec, task_schema
from sim.tasks.surfaces import SurfaceGeometry

__all__ = [
    "LoadedTask",
    "SurfaceGeometry",
    "SurfaceTask",
    "TaskFileError",
    "TaskSpec",
    "build_task",
    "check_reach",
    "load_task",
    "task_names",
    "task_schema",
]
