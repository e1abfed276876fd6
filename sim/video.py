"""A video of a recorded run (``forceguard simulate --video``), and a still for the report.

The frames come from :class:`sim.render.FrameRenderer` (MuJoCo's offscreen renderer, headless:
the path, the contact force as an arrow and the guard's state). They are written as ``.gif``
with Pillow, or as ``.mp4`` (H.264) with ``imageio-ffmpeg`` (the optional ``video`` extra: a
pip wheel that carries its own ffmpeg, so no system encoder is needed). Without a headless
OpenGL or the encoder, :class:`~sim.errors.VideoUnavailableError` says what to install, and a
command reports it and skips the video.

:func:`frame_rows` says which trace rows become frames: one every 1/fps seconds of simulated
time, from the first row (so a run of T seconds gives ``floor(T·fps) + 1`` frames at most,
one per row when the trace is shorter).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from controllers.types import CartesianReference, FloatArray, RobotState, Wrench
from sim.errors import ConfigError, VideoUnavailableError
from sim.plant import Plant
from sim.render import HEIGHT, WIDTH, FrameRenderer
from sim.trace import Trace

#: Frames per simulated second of a video [1/s].
FPS = 20.0
#: Frame size (width, height) [pixels] of a video (multiples of 16, as H.264 encoders want).
SIZE = (WIDTH, HEIGHT)
#: The suffixes a video may have.
FORMATS = (".gif", ".mp4")


def check_video_path(path: str | Path) -> Path:
    """A video file name whose format forceguard can write (checked before a run starts).

    Raises:
        ConfigError: If the suffix is not one of :data:`FORMATS`.
        VideoUnavailableError: If the format's encoder is not installed (``.mp4``).
    """
    out = Path(path)
    if out.suffix.lower() not in FORMATS:
        raise ConfigError("video", str(path), f"the file must end in {' or '.join(FORMATS)}")
    if out.suffix.lower() == ".mp4":
        _ffmpeg()
    return out


def frame_rows(trace: Trace, fps: float = FPS) -> np.ndarray:
    """The trace rows that become frames: one per 1/fps s of simulated time, from row 0.

    Raises:
        ConfigError: If ``fps`` is not a positive finite number.
    """
    if not (math.isfinite(fps) and fps > 0):
        raise ConfigError("fps", fps, "must be a finite number > 0 [1/s]")
    n = len(trace)
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    span = float(trace.t[-1] - trace.t[0])
    times = trace.t[0] + np.arange(math.floor(span * fps + 1e-9) + 1) / fps
    rows = np.searchsorted(trace.t, times - 1e-9 * trace.control_period)
    return np.unique(np.minimum(rows, n - 1))


class GuardStates:
    """Forwards to a guarded controller and keeps its safe state after every ``compute``.

    The loop sees the guarded controller's interface (``brakes_engaged``, ``torque_enabled``
    and the rest are forwarded); :meth:`at` gives the state a frame shows.

    Args:
        guarded: A :func:`monitors.guard` controller (anything with ``safe_state``).
    """

    def __init__(self, guarded: Any) -> None:
        self.inner = guarded
        self._times: list[float] = []
        self._states: list[str] = []

    def compute(
        self, state: RobotState, reference: CartesianReference, wrench: Wrench
    ) -> FloatArray:
        """The guarded controller's torque; records its safe state at ``state.t``."""
        try:
            tau: FloatArray = self.inner.compute(state, reference, wrench)
        finally:
            self._times.append(state.t)
            self._states.append(self.inner.safe_state.name)
        return tau

    def reset(self) -> None:
        """Reset the guarded controller (the recorded states are kept)."""
        self.inner.reset()

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)

    def at(self, t: float) -> str | None:
        """The safe state after the last control cycle at or before ``t`` [s].

        None before the first cycle.
        """
        k = int(np.searchsorted(self._times, t, side="right")) - 1
        return self._states[k] if k >= 0 else None


def _ffmpeg() -> Any:
    try:
        import imageio_ffmpeg
    except ImportError:
        raise VideoUnavailableError(
            "no mp4 encoder: install the video extra (pip install 'forceguard[video]', which "
            "brings imageio-ffmpeg), or write a .gif"
        ) from None
    return imageio_ffmpeg


def render_frames(
    plant: Plant,
    trace: Trace,
    rows: Iterable[int],
    size: tuple[int, int] = SIZE,
    guard: GuardStates | None = None,
) -> Iterator[np.ndarray]:
    """The frames of a run at the trace ``rows`` (e.g. :func:`frame_rows`), (height, width, 3).

    Args:
        plant: The plant of the run.
        trace: The run.
        rows: The trace rows shown.
        size: (width, height) [pixels].
        guard: The guard's states (None: no guard).

    Raises:
        VideoUnavailableError: If no headless OpenGL context can be made.
    """
    with FrameRenderer(plant, *size) as renderer:
        renderer.aim(trace)
        for row in rows:
            state = None if guard is None else guard.at(float(trace.t[row]))
            yield renderer.render(trace, int(row), state)


def write_video(
    path: str | Path,
    plant: Plant,
    trace: Trace,
    *,
    fps: float = FPS,
    size: tuple[int, int] = SIZE,
    guard: GuardStates | None = None,
) -> int:
    """Write the run's video (``.gif`` or ``.mp4``, by suffix); returns the number of frames.

    Args:
        path: The file.
        plant: The plant of the run.
        trace: The run.
        fps: Frames per simulated second [1/s].
        size: (width, height) [pixels].
        guard: The guard's states (None: no guard).

    Raises:
        ConfigError: On an unknown suffix.
        VideoUnavailableError: If the renderer or the format's encoder is missing.
    """
    out = check_video_path(path)
    frames = render_frames(plant, trace, frame_rows(trace, fps), size, guard)
    if out.suffix.lower() == ".gif":
        return _write_gif(out, frames, fps)
    return _write_mp4(out, frames, fps, size)


def _write_gif(out: Path, frames: Iterator[np.ndarray], fps: float) -> int:
    from PIL import Image

    images = [Image.fromarray(f).quantize(colors=128, dither=Image.Dither.NONE) for f in frames]
    if not images:
        raise ConfigError("trace", 0, "has no rows to render")
    images[0].save(
        out,
        save_all=True,
        append_images=images[1:],
        duration=round(1000.0 / fps),
        loop=0,
        optimize=False,
        disposal=1,
    )
    return len(images)


def _write_mp4(out: Path, frames: Iterator[np.ndarray], fps: float, size: tuple[int, int]) -> int:
    ffmpeg = _ffmpeg()
    writer = ffmpeg.write_frames(
        str(out),
        size,
        fps=fps,
        codec="libx264",
        pix_fmt_out="yuv420p",
        macro_block_size=16,
        quality=7,
        ffmpeg_log_level="error",
    )
    writer.send(None)  # start ffmpeg
    count = 0
    try:
        for frame in frames:
            writer.send(np.ascontiguousarray(frame))
            count += 1
    finally:
        writer.close()
    return count


def write_still(
    path: str | Path,
    plant: Plant,
    trace: Trace,
    *,
    size: tuple[int, int] = (2 * WIDTH, 2 * HEIGHT),
    guard: GuardStates | None = None,
) -> Path:
    """Write one PNG frame of the run: its last row (the path done, the force held).

    Raises:
        VideoUnavailableError: If no headless OpenGL context can be made.
    """
    from PIL import Image

    out = Path(path)
    (frame,) = render_frames(plant, trace, [len(trace) - 1], size, guard)
    Image.fromarray(frame).save(out, optimize=True)
    return out


def render_outputs(
    plant: Plant,
    trace: Trace,
    guard: GuardStates | None,
    *,
    video: Path | None = None,
    still: Path | None = None,
) -> tuple[dict[str, str], str | None]:
    """Write a run's video and still, as asked; what was written, and why not, if skipped.

    Returns:
        ``(files, skipped)``: ``{"video": path, "still": path}`` for those written, and a
        one-line reason when the renderer or encoder is missing (then nothing is written).
    """
    files: dict[str, str] = {}
    try:
        if video is not None:
            write_video(video, plant, trace, guard=guard)
            files["video"] = str(video)
        if still is not None:
            files["still"] = str(write_still(still, plant, trace, guard=guard))
    except VideoUnavailableError as exc:
        return files, exc.missing
    return files, None


def frame_count(path: str | Path) -> int:
    """The number of frames in a video written by :func:`write_video`.

    Raises:
        VideoUnavailableError: For an ``.mp4`` without ``imageio-ffmpeg``.
    """
    out = Path(path)
    if out.suffix.lower() == ".gif":
        from PIL import Image

        with Image.open(out) as image:
            return int(getattr(image, "n_frames", 1))
    frames, _ = _ffmpeg().count_frames_and_secs(str(out))
    return int(frames)


__all__ = [
    "FORMATS",
    "FPS",
    "SIZE",
    "GuardStates",
    "VideoUnavailableError",
    "check_video_path",
    "frame_count",
    "frame_rows",
    "render_frames",
    "render_outputs",
    "write_still",
    "write_video",
]
