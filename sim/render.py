"""Frames of a recorded run, drawn headless by MuJoCo's offscreen renderer.

Each frame is the plant's own model at the trace's joint positions (the wall mount deflected
by the measured normal force over K_E), seen by a free camera on the robot's side of the wall,
with, drawn into MuJoCo's scene:

* **the path**: the tool's path so far (a wide orange band) and the reference path of the whole
  run (a thin blue line, inside the band where the tool follows it);
* **the contact force**: an arrow from the contact point into the wall, along the force the tool
  applies (the measured force reversed), :data:`FORCE_ARROW_SCALE` metres per newton;
* **the guard's state**: a banner across the top, green (RUN), amber (LIMIT) or red (a stop
  category), with the state, the time and the force magnitude written on it (grey: no guard).

The OpenGL context is EGL or OSMesa, chosen by ``MUJOCO_GL`` (``egl`` by default; MuJoCo's own
variable). Without either library, :class:`~sim.errors.VideoUnavailableError` says what to
install.
"""

from __future__ import annotations

import math
import os
from itertools import pairwise
from typing import Any

import mujoco
import numpy as np

from controllers.types import FloatArray
from sim.errors import ConfigError, VideoUnavailableError
from sim.plant import Plant
from sim.trace import Trace

#: Frame size [pixels] (multiples of 16, as H.264 encoders want).
WIDTH = 480
HEIGHT = 320
#: Camera azimuth and elevation [deg] (MuJoCo's free camera: azimuth 0 looks along +x, at the
#: wall from the robot's side; −60 sees the path on the wall and the arm from its side).
AZIMUTH = -60.0
ELEVATION = -20.0
#: Opacity of the wall in a frame (the path and the tool behind its face stay visible).
WALL_ALPHA = 0.35
#: Ambient light of the camera's headlight [-] (a brighter scene than the model's default).
HEADLIGHT_AMBIENT = 0.35
#: Length of the force arrow per newton of contact force [m/N].
FORCE_ARROW_SCALE = 0.01
#: Banner colours (r, g, b) by guard state; ``None``: the run had no guard.
STATE_COLOURS: dict[str | None, tuple[float, float, float]] = {
    None: (0.35, 0.35, 0.38),
    "RUN": (0.10, 0.55, 0.20),
    "LIMIT": (0.85, 0.60, 0.05),
    "STOP2": (0.80, 0.15, 0.10),
    "STOP1": (0.80, 0.15, 0.10),
    "STOP0": (0.80, 0.15, 0.10),
}
_BANNER = 24  # banner height [pixels] (doubled with the font, from 800 pixels wide)
_PATH_POINTS = 240  # segments of the reference path drawn
_TRAIL_POINTS = 120  # segments of the tool's path so far
_BLUE = np.array([0.15, 0.35, 0.95, 1.0], dtype=np.float32)
_ORANGE = np.array([1.0, 0.55, 0.0, 1.0], dtype=np.float32)
_ARROW = np.array([0.95, 0.1, 0.6, 1.0], dtype=np.float32)
_INSTALL = (
    "install Debian's libegl1, libegl-mesa0 and libgl1-mesa-dri (or libosmesa6 with "
    "MUJOCO_GL=osmesa), e.g. `make render`"
)


def _backend() -> str:
    for variable in ("MUJOCO_GL", "PYOPENGL_PLATFORM"):
        value = os.environ.get(variable, "").strip().lower()
        if value in ("egl", "osmesa"):
            return value
    return "egl"


def _gl_context(width: int, height: int) -> Any:
    """A current headless OpenGL context (EGL or OSMesa, see the module docstring)."""
    backend = _backend()
    try:
        if backend == "osmesa":
            from mujoco.osmesa import GLContext
        else:
            from mujoco.egl import GLContext
        # freed by FrameRenderer.close(), never by the garbage collector (a context whose
        # construction failed would print an ignored exception from its __del__)
        owned = type("OwnedGLContext", (GLContext,), {"__del__": lambda self: None})
        context = owned(width, height)
        context.make_current()
    except Exception as exc:  # any failure of the GL libraries: wrapped at this boundary
        text = str(exc).strip() or type(exc).__name__
        first = text.splitlines()[0].split(". ")[0].rstrip(".")
        missing = f"no headless OpenGL ({backend}: {first}); {_INSTALL}"
        raise VideoUnavailableError(missing) from exc
    return context


class FrameRenderer:
    """Renders frames of a plant's model at recorded states (one OpenGL context).

    It sets visual options of the plant's model, which the physics never reads: the offscreen
    buffer's size (at least the frame's), the wall's opacity (:data:`WALL_ALPHA`) and the
    headlight's ambient light (:data:`HEADLIGHT_AMBIENT`).

    Args:
        plant: The plant the trace was recorded on (its model is drawn).
        width: Frame width [pixels]. height: frame height [pixels].

    Raises:
        VideoUnavailableError: If no headless OpenGL context can be made.
    """

    def __init__(self, plant: Plant, width: int = WIDTH, height: int = HEIGHT) -> None:
        if width < 16 or height < 2 * _BANNER:
            raise ConfigError("size", (width, height), f"must be at least 16 × {2 * _BANNER}")
        model = plant.model
        model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), width)
        model.vis.global_.offheight = max(int(model.vis.global_.offheight), height)
        self.width, self.height = width, height
        self._context = _gl_context(width, height)
        self._model = model
        self._data = mujoco.MjData(model)
        self._k_env = plant.config.k_env
        self._tip_radius = plant.config.tip_radius
        model.vis.headlight.ambient[:] = HEADLIGHT_AMBIENT
        ids = mujoco.mj_name2id
        slide = ids(model, mujoco.mjtObj.mjOBJ_JOINT, "wall_slide")  # -1: a model without one
        self._wall_adr = int(model.jnt_qposadr[slide]) if slide >= 0 else None
        room = _PATH_POINTS + _TRAIL_POINTS + 16  # the lines and the arrow drawn into the scene
        self._scene = mujoco.MjvScene(model, maxgeom=model.ngeom + room)
        self._option = mujoco.MjvOption()
        self._perturb = mujoco.MjvPerturb()
        scale = (
            mujoco.mjtFontScale.mjFONTSCALE_100
            if width < 800
            else mujoco.mjtFontScale.mjFONTSCALE_200
        )
        self._mjr = mujoco.MjrContext(model, scale)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._mjr)
        self._viewport = mujoco.MjrRect(0, 0, width, height)
        banner = _BANNER if width < 800 else 2 * _BANNER  # the text's height, with margins
        self._banner = mujoco.MjrRect(0, height - banner, width, banner)
        self._pixels = np.zeros((height, width, 3), dtype=np.uint8)
        self.camera = mujoco.MjvCamera()
        self.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        wall = ids(model, mujoco.mjtObj.mjOBJ_GEOM, "wall")
        if wall >= 0:
            model.geom_rgba[wall, 3] = WALL_ALPHA

    def aim(self, trace: Trace) -> None:
        """Point the camera at the run's reference path, from the robot's side of the wall."""
        path = trace.ref_pos
        centre = 0.5 * (path.min(axis=0) + path.max(axis=0))
        extent = float(np.max(path.max(axis=0) - path.min(axis=0)))
        self.camera.lookat[:] = centre
        self.camera.distance = max(1.8, 6.0 * extent)
        self.camera.azimuth = AZIMUTH
        self.camera.elevation = ELEVATION

    def render(
        self, trace: Trace, row: int, state: str | None, path: FloatArray | None = None
    ) -> np.ndarray:
        """One frame, (height, width, 3) uint8, of the trace at ``row``.

        Args:
            trace: The run.
            row: The trace row shown.
            state: The guard's state at that row (None: no guard).
            path: Reference path points to draw, (k, 3) [m] (default: the whole run's).
        """
        m, d = self._model, self._data
        d.qpos[:6] = trace.q[row]
        force = trace.wrench_true[row, :3]
        if self._wall_adr is not None:  # the mount's deflection along its slide (base x)
            d.qpos[self._wall_adr] = max(0.0, -float(force[0])) / self._k_env
        mujoco.mj_kinematics(m, d)
        scene = self._scene
        mujoco.mjv_updateScene(
            m, d, self._option, self._perturb, self.camera, mujoco.mjtCatBit.mjCAT_ALL, scene
        )
        tip = trace.tool_pos[row]
        magnitude = float(np.linalg.norm(force))
        if magnitude > 1e-6:  # the force the tool applies, from the contact into the wall
            applied = -force / magnitude
            start = tip + self._tip_radius * applied
            _arrow(scene, start, start + FORCE_ARROW_SCALE * magnitude * applied)
        ref = trace.ref_pos if path is None else path
        _polyline(scene, _thinned(trace.tool_pos[: row + 1], _TRAIL_POINTS), _ORANGE, 6.0)
        _polyline(scene, _thinned(ref, _PATH_POINTS), _BLUE, 2.0)
        mujoco.mjr_render(self._viewport, scene, self._mjr)
        r, g, b = STATE_COLOURS.get(state, STATE_COLOURS["STOP0"])
        mujoco.mjr_rectangle(self._banner, r, g, b, 0.85)
        label = "no guard" if state is None else f"guard {state}"
        mujoco.mjr_overlay(
            mujoco.mjtFont.mjFONT_NORMAL,
            mujoco.mjtGridPos.mjGRID_TOPLEFT,
            self._viewport,
            label,
            "",
            self._mjr,
        )
        mujoco.mjr_overlay(
            mujoco.mjtFont.mjFONT_NORMAL,
            mujoco.mjtGridPos.mjGRID_TOPRIGHT,
            self._viewport,
            f"t {float(trace.t[row]):5.2f} s   |F| {magnitude:5.1f} N",
            "",
            self._mjr,
        )
        mujoco.mjr_readPixels(self._pixels, None, self._viewport, self._mjr)
        return np.flipud(self._pixels).copy()

    def close(self) -> None:
        """Free the OpenGL resources."""
        self._mjr.free()
        self._context.free()

    def __enter__(self) -> FrameRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _thinned(points: FloatArray, count: int) -> FloatArray:
    """At most ``count`` + 1 of ``points``, evenly spaced, the last one included."""
    step = max(1, math.ceil(len(points) / count))
    return np.vstack((points[::step], points[-1:]))


def _polyline(scene: Any, points: FloatArray, rgba: np.ndarray, width: float) -> None:
    """Line segments through ``points`` (pixels wide), as many as the scene has room for."""
    line = mujoco.mjtGeom.mjGEOM_LINE
    for a, b in pairwise(points):
        if scene.ngeom >= scene.maxgeom:
            return
        geom = scene.geoms[scene.ngeom]
        mujoco.mjv_initGeom(geom, line, np.zeros(3), a, np.eye(3).ravel(), rgba)
        mujoco.mjv_connector(geom, line, width, a, b)
        scene.ngeom += 1


def _arrow(scene: Any, start: FloatArray, end: FloatArray) -> None:
    if scene.ngeom >= scene.maxgeom:
        return
    geom = scene.geoms[scene.ngeom]
    mujoco.mjv_initGeom(
        geom, mujoco.mjtGeom.mjGEOM_ARROW, np.zeros(3), start, np.eye(3).ravel(), _ARROW
    )
    mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_ARROW, 0.012, start, end)
    scene.ngeom += 1


__all__ = [
    "AZIMUTH",
    "ELEVATION",
    "FORCE_ARROW_SCALE",
    "HEADLIGHT_AMBIENT",
    "HEIGHT",
    "STATE_COLOURS",
    "WALL_ALPHA",
    "WIDTH",
    "FrameRenderer",
]
