"""robot_from_urdf: example-robot-data's UR5 against the built-in ur5, and the bad-URDF corpus."""

from __future__ import annotations

import pickle
import re
from importlib.metadata import PackageNotFoundError, distribution
from pathlib import Path

import numpy as np
import pytest

from controllers import ConfigError, robot, robot_from_urdf
from controllers.ik.fit import FamilyMismatch
from controllers.robot.urdf import URDFError

# The built-in ur5 writes π/2 exactly where the URDF writes 1.57079632679 (5e-12 rad off):
# agreement to ~1e-11 is seen; the acceptance bound is 1e-9.
MODEL_ATOL = 1e-9  # [m], [-], [kg·m²], [N·m]
RESIDUAL_TOL = 1e-9  # [m] and [rad]


def _ur5_urdf() -> Path:
    try:
        dist = distribution("example-robot-data")
    except PackageNotFoundError:
        pytest.skip("example-robot-data is not installed (pip install 'forceguard[test]')")
    for f in dist.files or ():
        if str(f).endswith("ur_description/urdf/ur5_robot.urdf"):
            return Path(str(dist.locate_file(f)))
    pytest.skip("example-robot-data ships no ur_description/urdf/ur5_robot.urdf")


def test_ur5_agrees_with_pinocchio_on_the_urdf() -> None:
    pin = pytest.importorskip("pinocchio")
    path = _ur5_urdf()
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    fid = model.getFrameId("tool0")
    ur5 = robot("ur5")
    rng = np.random.default_rng(7)
    for _ in range(100):
        q = rng.uniform(ur5.limits.lower, ur5.limits.upper)
        pin.forwardKinematics(model, data, q)
        T = pin.updateFramePlacement(model, data, fid).homogeneous
        J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(ur5.fk(q), T, atol=MODEL_ATOL, rtol=0)
        np.testing.assert_allclose(ur5.jacobian(q), J, atol=MODEL_ATOL, rtol=0)
        np.testing.assert_allclose(
            ur5.mass_matrix(q), pin.crba(model, data, q), atol=MODEL_ATOL, rtol=0
        )
        g = pin.computeGeneralizedGravity(model, data, q)
        np.testing.assert_allclose(ur5.gravity(q), g, atol=MODEL_ATOL, rtol=0)
        # the built-in's IK reproduces the URDF model's pose, q among the solutions
        sols = ur5.ik(T).q
        for s in sols:
            pin.forwardKinematics(model, data, s)
            Ts = pin.updateFramePlacement(model, data, fid).homogeneous
            np.testing.assert_allclose(Ts, T, atol=RESIDUAL_TOL, rtol=0)
        wrapped = (sols - q + np.pi) % (2 * np.pi) - np.pi
        assert np.abs(wrapped).max(axis=1).min() <= 1e-7


def test_the_urdf_gives_the_built_in_ik_parameters() -> None:
    arm = robot_from_urdf(_ur5_urdf(), "ur", flange_link="tool0")
    assert arm.family == "ur"
    got, want = arm.ik_parameters, robot("ur5").ik_parameters
    assert got.keys() == want.keys()
    for key in got:
        np.testing.assert_allclose(got[key], want[key], atol=1e-9, rtol=0)  # type: ignore[arg-type]
    # UR's published CB3 DH lengths, up to the signs the chain's axis directions give them
    lengths = [abs(float(got[k])) for k in ("d1", "a2", "a3", "d4", "d5", "d6")]  # type: ignore[arg-type]
    np.testing.assert_allclose(
        lengths, [0.089159, 0.425, 0.39225, 0.10915, 0.09465, 0.0823], atol=1e-12
    )


def _edited(tmp_path: Path, pattern: str, repl: str, count: int = 1) -> Path:
    text, n = re.subn(pattern, repl, _ur5_urdf().read_text(), count=count, flags=re.S)
    assert n == count, pattern
    out = tmp_path / "edited.urdf"
    out.write_text(text)
    return out


def test_a_moved_joint_is_refused_naming_it(tmp_path: Path) -> None:
    path = _edited(
        tmp_path,
        r'(<joint name="wrist_2_joint" type="revolute">.*?<origin rpy="0.0 0.0 0.0" xyz=)'
        r'"0.0 0.093 0.0"',
        r'\1"0.01 0.093 0.0"',
    )
    with pytest.raises(FamilyMismatch) as err:
        robot_from_urdf(path, "ur", flange_link="tool0")
    assert err.value.joint == "wrist_2_joint" and "misses" in err.value.mismatch
    assert str(err.value).startswith(f"{path}: joint 'wrist_2_joint' does not fit the 'ur' IK")


BAD = {
    "prismatic": (r'name="elbow_joint" type="revolute"', 'name="elbow_joint" type="prismatic"',
                  "joint 'elbow_joint'"),
    "five joints": (r'name="wrist_3_joint" type="revolute"', 'name="wrist_3_joint" type="fixed"',
                    "robot"),
    "nan mass": (r'<mass value="8.393"/>', '<mass value="nan"/>',
                 "link 'upper_arm_link' <inertial>"),
    "negative mass": (r'<mass value="8.393"/>', '<mass value="-1"/>',
                      "link 'upper_arm_link' <inertial>"),
    "triangle": (r'izz="0.0151074"', 'izz="5.0"', "link 'upper_arm_link' <inertial>"),
    "bad origin": (r'xyz="0.0 -0.1197 0.425"', 'xyz="0.0 inf 0.425"',
                   "joint 'elbow_joint' <origin xyz>"),
    "inf moment": (r'ixx="0.22689067591"', 'ixx="inf"',
                   "link 'upper_arm_link' <inertial> ixx"),
    "negative moments": (r'ixx="0.22689067591" ixy="0.0" ixz="0.0" iyy="0.22689067591"',
                         'ixx="-0.2" ixy="0.0" ixz="0.0" iyy="-0.2"',
                         "link 'upper_arm_link' <inertial>"),
    "seven joints": (r'name="ee_fixed_joint" type="fixed"', 'name="ee_fixed_joint" type="revolute"',
                     "robot"),
    "branch": (r'(<joint name="ee_fixed_joint" type=)"fixed">(\s*<parent link=")wrist_3_link"',
               r'\1"revolute">\2forearm_link"', "link 'forearm_link'"),
    "zero axis": (r'(name="elbow_joint".*?)<axis xyz="0 1 0"/>', r'\1<axis xyz="0 0 0"/>',
                  "joint 'elbow_joint' <axis>"),
}  # fmt: skip


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_urdf_is_refused_naming_file_and_element(tmp_path: Path, case: str) -> None:
    pattern, repl, element = BAD[case]
    path = _edited(tmp_path, pattern, repl)
    with pytest.raises(URDFError) as err:
        robot_from_urdf(path, "ur", flange_link="tool0")
    assert err.value.file == str(path) and err.value.element == element
    assert str(err.value).startswith(f"{path}: {element}: ")
    assert isinstance(err.value, ConfigError)
    back = pickle.loads(pickle.dumps(err.value))  # crosses process pools intact
    assert str(back) == str(err.value) and back.element == element


def test_unreadable_and_malformed_files_are_refused(tmp_path: Path) -> None:
    missing = tmp_path / "none.urdf"
    with pytest.raises(URDFError, match=r"none\.urdf: file: cannot be read"):
        robot_from_urdf(missing, "ur")
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot><link name='a'>")
    with pytest.raises(URDFError, match=r"bad\.urdf: file: is not well-formed"):
        robot_from_urdf(bad, "ur")
    bomb = tmp_path / "bomb.urdf"
    bomb.write_text('<!DOCTYPE r [<!ENTITY a "aaaa">]><robot>&a;</robot>')
    with pytest.raises(URDFError, match=r"bomb\.urdf: file"):
        robot_from_urdf(bomb, "ur")
    with pytest.raises(ConfigError, match="family"):
        robot_from_urdf(bad, "scara")
