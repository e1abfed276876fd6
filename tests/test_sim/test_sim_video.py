"""``forceguard simulate --video``: frames chosen, rendered headless, encoded, not blank.

The rendering tests need a headless OpenGL (EGL, or OSMesa with ``MUJOCO_GL=osmesa``) and, for
``.mp4``, the ``video`` extra; without them they are skipped with the message naming what is
missing.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from safety.cli import main
from sim.render import STATE_COLOURS
from sim.trace import Trace
from sim.video import (
    GuardStates,
    VideoUnavailableError,
    check_video_path,
    frame_count,
    frame_rows,
    write_video,
)

#: A small frame, cheap for a software renderer [pixels] (multiples of 16).
SMALL = (160, 96)
#: Frames per second of the rendered tests [1/s].
TEST_FPS = 10.0
#: A frame is not blank when its pixels spread by more than this (grey levels 0-255) [-]:
#: a uniform image has 0, the scene with the arm, the wall and the banner has tens.
MIN_PIXEL_STD = 8.0
#: How far a banner pixel may be from its state's colour [grey levels] (GIF palette and H.264
#: chroma rounding, and the banner's 85 % opacity over the scene).
BANNER_TOLERANCE = 60.0


def _trace(n: int, period: float) -> Trace:
    z3, z6 = np.zeros((n, 3)), np.zeros((n, 6))
    return Trace(
        t=np.arange(n) * period, q=z6, dq=z6, tau=z6, tool_pos=z3,
        tool_rot=np.zeros((n, 3, 3)), wrench_true=z6, wrench_sensed=z6, ref_pos=z3,
        ref_rot=np.zeros((n, 3, 3)), ref_wrench=z6, delivered=np.ones(n, bool),
        control_period=period,
    )  # fmt: skip


@given(
    n=st.integers(1, 3000),
    fps=st.floats(0.5, 120.0),
    period=st.sampled_from([5e-4, 1e-3, 2e-3, 4e-3]),
)
def test_frame_rows_one_per_period_from_the_first_row(n: int, fps: float, period: float) -> None:
    trace = _trace(n, period)
    rows = frame_rows(trace, fps)
    assert rows[0] == 0 and np.all(np.diff(rows) > 0) and rows[-1] < n
    if fps * period <= 1.0:  # at most one frame per control cycle: one per 1/fps seconds
        assert len(rows) == math.floor(trace.t[-1] * fps + 1e-9) + 1
        np.testing.assert_allclose(trace.t[rows], np.arange(len(rows)) / fps, atol=period)


def test_bad_fps_and_suffix_are_refused() -> None:
    with pytest.raises(ValueError, match="fps"):
        frame_rows(_trace(10, 1e-3), 0.0)
    with pytest.raises(ValueError, match=r"\.gif or \.mp4"):
        check_video_path("run.avi")


class _Guarded:
    """A stand-in guarded controller whose safe state changes at given times."""

    def __init__(self) -> None:
        from monitors.verdict import SafeState

        self.safe_state = SafeState.RUN
        self._states = SafeState
        self.brakes_engaged = False

    def compute(self, state: Any, reference: Any, wrench: Any) -> np.ndarray:
        self.safe_state = self._states.STOP1 if state.t >= 0.5 else self._states.RUN
        return np.zeros(6)

    def reset(self) -> None:
        self.safe_state = self._states.RUN


def test_guard_states_follow_the_guarded_controller() -> None:
    from controllers.types import RobotState

    states = GuardStates(_Guarded())
    assert states.at(0.0) is None and states.brakes_engaged is False
    for t in (0.0, 0.25, 0.5, 0.75):
        states.compute(RobotState(t, np.zeros(6), np.zeros(6)), None, None)
    assert [states.at(t) for t in (0.1, 0.49, 0.5, 2.0)] == ["RUN", "RUN", "STOP1", "STOP1"]


@pytest.fixture(scope="module")
def guarded_run() -> tuple[Any, Trace, GuardStates]:
    from controllers.schemes.factory import make_scheme
    from monitors import guard
    from sim.loop import simulate
    from sim.monitor_set import monitor_set
    from sim.workspace import scheme_settings, setup

    plant, task = setup("modified-hybrid")
    controller = make_scheme("modified-hybrid", plant.robot, **scheme_settings(task))
    guarded = guard(
        controller,
        monitor_set(plant.robot),
        kinematics=plant.robot,
        control_period=plant.control_period,
    )
    states = GuardStates(guarded)
    trace = simulate(plant, states, task, 0.45)
    return plant, trace, states


def _first_frame(path: Path) -> np.ndarray:
    if path.suffix == ".gif":
        from PIL import Image

        with Image.open(path) as image:
            return np.asarray(image.convert("RGB"))
    import imageio_ffmpeg

    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    width, height = meta["size"]
    frame = np.frombuffer(next(reader), dtype=np.uint8).reshape(height, width, 3)
    reader.close()
    return frame


@pytest.mark.parametrize("suffix", [".gif", ".mp4"])
def test_a_video_has_the_expected_frames_and_is_not_blank(
    tmp_path: Path, guarded_run: tuple[Any, Trace, GuardStates], suffix: str
) -> None:
    plant, trace, states = guarded_run
    path = tmp_path / f"run{suffix}"
    width, height = SMALL
    try:
        written = write_video(path, plant, trace, fps=TEST_FPS, size=SMALL, guard=states)
    except VideoUnavailableError as exc:
        pytest.skip(f"video not made here: {exc.missing}")
    expected = len(frame_rows(trace, TEST_FPS))
    assert written == expected == 5  # 0.45 s at 10 frames/s: t = 0, 0.1, …, 0.4
    assert path.stat().st_size > 0 and frame_count(path) == expected
    frame = _first_frame(path).astype(float)
    assert frame.shape == (height, width, 3)
    assert frame.std() > MIN_PIXEL_STD
    # the banner shows the guard's state: RUN is green
    banner = frame[4, width // 2]
    run = 255.0 * np.array(STATE_COLOURS["RUN"])
    assert np.abs(banner - run).max() < BANNER_TOLERANCE, banner


def test_simulate_video_writes_only_the_video(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    argv = ["simulate", "--scheme", "modified-hybrid", "--duration", "0.2", "--json"]
    assert main([*argv, "--video", "run.gif"]) == 0
    captured = capsys.readouterr()
    if "video and still skipped" in captured.err:
        pytest.skip(captured.err.strip())
    assert [p.name for p in tmp_path.iterdir()] == ["run.gif"]
    assert frame_count(tmp_path / "run.gif") == 4  # 0.2 s at 20 frames/s: t = 0, …, 0.15 s
    assert '"video": "run.gif"' in captured.out


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        (["--video", "run.avi"], "--video run.avi: the file must end in .gif or .mp4"),
        (["--video", "run.gif", "--scheme", "all"], "one video per run"),
        (["--still"], "--still writes OUT/<scheme>/still.png"),
    ],
)
def test_video_usage_errors_are_one_line(
    capsys: pytest.CaptureFixture[str], extra: list[str], needle: str
) -> None:
    assert main(["simulate", "--scheme", "modified-hybrid", *extra]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err, err


def test_the_report_embeds_the_still_of_each_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import base64

    from safety.report.document import Image
    from safety.report.sections_sim import simulation_section

    argv = ["simulate", "--scheme", "modified-hybrid", "--duration", "0.2", "--json"]
    assert main([*argv, "--out", str(tmp_path), "--still"]) == 0
    captured = capsys.readouterr()
    if "video and still skipped" in captured.err:
        pytest.skip(captured.err.strip())
    still = tmp_path / "modified-hybrid" / "still.png"
    assert f'"still": "{still}"' in captured.out
    images = [b for b in simulation_section(tmp_path).blocks if isinstance(b, Image)]
    (embedded,) = [b for b in images if b.caption == "modified-hybrid: still"]
    assert base64.b64decode(embedded.data_uri.split(",", 1)[1]) == still.read_bytes()
