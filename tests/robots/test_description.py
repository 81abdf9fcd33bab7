"""The three backends agree on the robot."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from openheart.errors import RobotDescriptionError
from openheart.world import World
from robots import spec
from robots.checks import fk_agreement
from robots.description import go2_description_dir, parse_go2_urdf
from robots.loaders import arm_model, pinocchio_model, placo_robot

GO2_MASS_KG = 16.085


def test_joint_names_and_order_agree_across_backends() -> None:
    model = pinocchio_model()
    assert tuple(model.names[2:]) == spec.JOINT_NAMES
    robot = placo_robot()
    assert tuple(robot.model.names[2:]) == spec.JOINT_NAMES
    world = World()
    import mujoco

    mj_names = tuple(world.model.joint(i).name for i in range(world.model.njnt))
    assert mj_names[0] == "root"
    robot_joints = tuple(n for n in mj_names[1:] if n in spec.JOINT_NAMES)
    assert robot_joints == spec.JOINT_NAMES
    act = tuple(mujoco.mj_id2name(world.model, mujoco.mjtObj.mjOBJ_ACTUATOR, i) for i in range(world.model.nu))
    assert act == spec.ACTUATOR_NAMES


def test_sizes_and_mass_agree() -> None:
    model = pinocchio_model()
    world = World()
    assert (model.nq, model.nv) == (world.model.nq, world.model.nv) == (27, 26)
    assert placo_robot().model.nq == model.nq
    arm = sum(link.mass for link in spec.ARM_LINKS)
    assert pin.computeTotalMass(model) == pytest.approx(GO2_MASS_KG + arm, abs=1e-9)
    assert float(np.sum(world.model.body_mass)) == pytest.approx(GO2_MASS_KG + arm, abs=1e-9)


def test_forward_kinematics_agree_at_random_configurations() -> None:
    fk = fk_agreement(n=120, seed=3)
    assert fk.max_pos_err_m <= 1e-6
    assert fk.max_rot_err_rad <= 1e-6


def test_actuator_limits_follow_the_table() -> None:
    world = World()
    for k, j in enumerate(spec.ACTUATED_JOINTS):
        lo, hi = world.model.actuator_ctrlrange[world.idx.actuator[k]]
        assert (lo, hi) == (-j.effort_limit, j.effort_limit)
    legs = {j.name: j.effort_limit for j in spec.JOINTS if j.group is spec.JointGroup.LEG}
    assert legs["FL_hip_joint"] == 23.7 and legs["RR_thigh_joint"] == 23.7 and legs["FR_calf_joint"] == 45.43


def test_manipulator_friction_is_zero() -> None:
    world = World()
    m = world.model
    arm_bodies = {m.body(n).id for n in (ls.name for ls in spec.ARM_LINKS) if n != "arm_base_link"}
    arm_geoms = [g for g in range(m.ngeom) if m.geom_bodyid[g] in arm_bodies]
    assert arm_geoms, "arm has collision geoms"
    assert np.all(m.geom_friction[arm_geoms, 0] == 0.0)
    hooks = [g for g in arm_geoms if "hook" in (m.geom(g).name or "")]
    assert len(hooks) == 2


def test_missing_robot_file_names_the_file(tmp_path: Path) -> None:
    missing = tmp_path / "nope.urdf"
    with pytest.raises(RobotDescriptionError, match=r"nope\.urdf"):
        parse_go2_urdf(missing)


def test_malformed_urdf_names_the_file(tmp_path: Path) -> None:
    bad = tmp_path / "urdf" / "broken.urdf"
    bad.parent.mkdir()
    bad.write_text("<robot><link name='a'>")
    with pytest.raises(RobotDescriptionError, match=r"broken\.urdf"):
        parse_go2_urdf(bad)


def test_missing_mesh_names_the_mesh(tmp_path: Path) -> None:
    src = go2_description_dir() / "urdf" / "go2.urdf"
    root = ET.parse(src).getroot()
    mesh = root.find("link/collision/geometry/mesh")
    assert mesh is not None
    mesh.set("filename", "package://x/collisions/does_not_exist.stl")
    (tmp_path / "urdf").mkdir()
    (tmp_path / "collisions").mkdir()
    out = tmp_path / "urdf" / "go2.urdf"
    ET.ElementTree(root).write(out)
    with pytest.raises(RobotDescriptionError, match=r"does_not_exist\.stl"):
        parse_go2_urdf(out)


def test_manipulator_contacts_are_frictionless() -> None:
    """A real contact between the gripper and an environment geom has zero friction."""
    import mujoco

    world = World()
    world.set_q_pinocchio(standing_configuration_with_arm_low())
    m, d = world.model, world.data
    mujoco.mj_forward(m, d)
    pads = [g for g in range(m.ngeom) if (m.geom(g).name or "").endswith("_pad")]
    floor = m.geom("floor").id
    found = 0
    for i in range(d.ncon):
        c = d.contact[i]
        if {c.geom1, c.geom2} & set(pads) and floor in (c.geom1, c.geom2):
            assert c.dim == 1  # normal force only: a frictionless contact
            found += 1
    assert found > 0, "the pose should put a finger pad on the floor"


def standing_configuration_with_arm_low() -> np.ndarray:
    """The stance lowered until the gripper's pinch point is 1 cm into the floor (a contact probe)."""
    import pinocchio as pin

    from robots.loaders import standing_configuration

    model = pinocchio_model()
    data = model.createData()
    q = standing_configuration()
    q[7 + spec.JOINT_NAMES.index("wrist_angle")] = 1.2
    pin.framesForwardKinematics(model, data, q)
    q[2] -= data.oMf[model.getFrameId(spec.EE_FRAME)].translation[2] + 0.01
    return q


def test_placo_forward_kinematics_agree_with_pinocchio() -> None:
    from robots.checks import FK_FRAMES, random_configuration

    model = pinocchio_model()
    data = model.createData()
    robot = placo_robot()
    rng = np.random.default_rng(7)
    for _ in range(100):
        q = random_configuration(model, rng)
        pin.framesForwardKinematics(model, data, q)
        robot.state.q = q
        robot.update_kinematics()
        for frame in FK_FRAMES:
            T = robot.get_T_world_frame(frame)
            oMf = data.oMf[model.getFrameId(frame)]
            assert np.linalg.norm(T[:3, 3] - oMf.translation) <= 1e-6
            assert np.linalg.norm(pin.log3(T[:3, :3].T @ oMf.rotation)) <= 1e-6
    assert robot.total_mass() == pytest.approx(pin.computeTotalMass(model), abs=1e-9)


def test_malformed_number_names_the_file_and_field(tmp_path: Path) -> None:
    src = go2_description_dir() / "urdf" / "go2.urdf"
    root = ET.parse(src).getroot()
    mass = root.find("link/inertial/mass")
    assert mass is not None
    mass.set("value", "abc")
    (tmp_path / "urdf").mkdir()
    out = tmp_path / "urdf" / "go2.urdf"
    ET.ElementTree(root).write(out)
    with pytest.raises(RobotDescriptionError, match=r"go2\.urdf: link base mass is not a number"):
        parse_go2_urdf(out)


def test_arm_model_is_the_arm_in_the_base_frame() -> None:
    """The reduced arm model (the tracker's IK, the planner's kinematics) has the arm's joints in
    order and puts the EE where the full model does, relative to the base, at any arm angles
    with the legs and fingers at the standing pose."""
    arm, full = arm_model(), pinocchio_model()
    assert tuple(arm.names[i] for i in range(1, arm.njoints)) == spec.ARM_JOINT_NAMES
    arm_data, full_data = arm.createData(), full.createData()
    q_full = pin.neutral(full)
    for n, val in spec.standing_pose().joints_rad.items():
        q_full[full.joints[full.getJointId(n)].idx_q] = val
    q_full[:3] = [0.4, -0.2, 0.3]
    q_full[3:7] = [0.0, 0.0, np.sin(0.35), np.cos(0.35)]
    rng = np.random.default_rng(3)
    for _ in range(5):
        q_arm = rng.uniform(arm.lowerPositionLimit, arm.upperPositionLimit)
        for n, val in zip(spec.ARM_JOINT_NAMES, q_arm, strict=True):
            q_full[full.joints[full.getJointId(n)].idx_q] = val
        pin.framesForwardKinematics(arm, arm_data, q_arm)
        pin.framesForwardKinematics(full, full_data, q_full)
        base = full_data.oMf[full.getFrameId(spec.BASE_FRAME)]
        ee_full = base.actInv(full_data.oMf[full.getFrameId(spec.EE_FRAME)])
        ee_arm = arm_data.oMf[arm.getFrameId(spec.EE_FRAME)]
        np.testing.assert_allclose(ee_arm.translation, ee_full.translation, atol=1e-9)
        np.testing.assert_allclose(ee_arm.rotation, ee_full.rotation, atol=1e-9)


def test_the_finger_gap_reads_the_left_finger_of_a_joint_vector() -> None:
    q = np.zeros(len(spec.JOINT_NAMES))
    q[spec.JOINT_NAMES.index("left_finger")] = 0.03
    q[spec.JOINT_NAMES.index("right_finger")] = -0.5  # not read
    assert spec.finger_gap_m(q) == pytest.approx(2.0 * (0.03 - spec.FINGER_PAD_INSET_M))
    assert spec.finger_gap_m(q) == spec.finger_distance_m(0.03)
