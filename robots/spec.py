"""The Go2 + ViperX 300 legged manipulator as data.

This module is the one source of truth for joint names, order, limits, actuator
figures and the arm's kinematic and inertial parameters. ``robots.description``
turns it (plus Unitree's Go2 URDF from ``example-robot-data``) into a Pinocchio
model, a Placo ``RobotWrapper`` and a MuJoCo model.

Sources of the figures:

* Go2 geometry, masses, inertias, joint ranges: ``example-robot-data`` 6.0
  ``go2_description/urdf/go2.urdf`` (Unitree's SolidWorks export; trunk + legs
  16.085 kg).
* Go2 motor torque limits (hip/thigh 23.7 N m, calf 45.43 N m): the same URDF's
  ``effort`` fields, identical to MuJoCo Menagerie's ``unitree_go2``.
* Go2 joint damping 0.1 N m s/rad, armature 0.01 kg m^2, friction loss 0.2 N m:
  MuJoCo Menagerie ``unitree_go2/go2.xml`` defaults.
* ViperX 300 (6 DoF, "vx300s") kinematics, masses, inertias, joint ranges,
  damping, armature and friction loss: Trossen Robotics
  ``interbotix_xsarm_descriptions`` (vx300s), as re-expressed in MuJoCo
  Menagerie's ``trossen_vx300s/vx300s.xml`` (inertias as principal axes).
* ViperX 300 torque limits: ROBOTIS Dynamixel stall torques at 12 V, XM540-W270
  10.6 N m (shoulder and elbow are driven by two of them: 21.2 N m),
  XM430-W350 4.1 N m (wrist rotate), per Trossen's vx300s hardware page.
* Gripper: the parallel two-finger gripper is two prismatic fingers coupled
  1:-1 (as in Menagerie); the finger force limit (25 N) is ours, chosen so a
  closed grip cannot crush the hook.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

import numpy as np


class JointGroup(str, Enum):
    LEG = "leg"
    ARM = "arm"
    GRIPPER = "gripper"


@dataclass(frozen=True)
class JointSpec:
    """One actuated or coupled joint.

    Attributes:
        name: joint name, identical in Pinocchio, Placo and MuJoCo.
        group: leg, arm or gripper.
        effort_limit: torque [N m] or force [N] limit of its motor.
        damping: viscous damping [N m s/rad] (or [N s/m]).
        armature: reflected rotor inertia [kg m^2] (or [kg]).
        frictionloss: dry friction [N m] (or [N]).
        actuated: whether a MuJoCo motor drives it (the right finger follows the
            left through an equality constraint).
    """

    name: str
    group: JointGroup
    effort_limit: float
    damping: float
    armature: float
    frictionloss: float
    actuated: bool = True


LEG_NAMES = ("FL", "FR", "RL", "RR")
LEG_JOINT_KINDS = ("hip", "thigh", "calf")

_GO2_EFFORT = {"hip": 23.7, "thigh": 23.7, "calf": 45.43}
_GO2_DAMPING = 0.1
_GO2_ARMATURE = 0.01
_GO2_FRICTIONLOSS = 0.2


def _leg_joints() -> list[JointSpec]:
    out = []
    for leg in LEG_NAMES:
        for kind in LEG_JOINT_KINDS:
            out.append(
                JointSpec(
                    name=f"{leg}_{kind}_joint",
                    group=JointGroup.LEG,
                    effort_limit=_GO2_EFFORT[kind],
                    damping=_GO2_DAMPING,
                    armature=_GO2_ARMATURE,
                    frictionloss=_GO2_FRICTIONLOSS,
                )
            )
    return out


ARM_JOINTS: tuple[JointSpec, ...] = (
    JointSpec("waist", JointGroup.ARM, 10.6, 2.86, 0.0, 0.0),
    JointSpec("shoulder", JointGroup.ARM, 21.2, 6.25, 0.004, 0.06),
    JointSpec("elbow", JointGroup.ARM, 21.2, 8.15, 0.072, 1.74),
    JointSpec("forearm_roll", JointGroup.ARM, 10.6, 3.07, 0.06, 0.0),
    JointSpec("wrist_angle", JointGroup.ARM, 10.6, 1.18, 0.0, 0.0),
    JointSpec("wrist_rotate", JointGroup.ARM, 4.1, 0.78, 0.0, 0.0),
)

GRIPPER_JOINTS: tuple[JointSpec, ...] = (
    JointSpec("left_finger", JointGroup.GRIPPER, 25.0, 10.0, 0.251, 0.0),
    JointSpec("right_finger", JointGroup.GRIPPER, 25.0, 10.0, 0.251, 0.0, actuated=False),
)

#: Every non-floating joint, in the order all three backends use.
JOINTS: tuple[JointSpec, ...] = (*_leg_joints(), *ARM_JOINTS, *GRIPPER_JOINTS)
JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in JOINTS)
ACTUATED_JOINTS: tuple[JointSpec, ...] = tuple(j for j in JOINTS if j.actuated)
ACTUATOR_NAMES: tuple[str, ...] = tuple(j.name for j in ACTUATED_JOINTS)

LEG_JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in JOINTS if j.group is JointGroup.LEG)
ARM_JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in ARM_JOINTS)
GRIPPER_JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in GRIPPER_JOINTS)

#: Frame names shared by all backends.
BASE_FRAME = "base"
EE_FRAME = "ee"
#: Bodies of the gripper: contacts of these with an object are manipulation, not collision.
GRIPPER_BODIES: tuple[str, ...] = ("gripper_link", "gripper_prop_link", "left_finger_link", "right_finger_link", "ee")
LEFT_FINGER_BODY, RIGHT_FINGER_BODY = "left_finger_link", "right_finger_link"
IMU_FRAME = "imu"
FOOT_FRAMES: tuple[str, ...] = tuple(f"{leg}_foot" for leg in LEG_NAMES)

#: Foot contact sphere radius [m] (Menagerie's Go2 value) at each foot frame.
FOOT_RADIUS_M = 0.022
FOOT_FRICTION = 0.8

#: Where the arm's base_link sits in the Go2 trunk frame [m]: on the back plate,
#: slightly forward of the trunk's centre of mass so the arm's weight sits over
#: the support polygon in the nominal pose.
ARM_MOUNT_XYZ_M = (0.03, 0.0, 0.057)

#: The end-effector frame: the pinch point between the fingertips, on the
#: gripper link's x axis (approach axis). Its z axis is the gripper's
#: dorsal-palmar axis used by the alignment reward.
EE_OFFSET_IN_GRIPPER_M = (0.1, 0.0, 0.0)


@dataclass(frozen=True)
class ArmLinkSpec:
    """One link of the ViperX 300 and the joint that carries it.

    ``joint_xyz`` is the joint origin in the parent link frame [m]; ``axis`` the
    joint axis in the child frame; ``inertial_quat_wxyz`` rotates the principal
    axes of ``diag_inertia`` [kg m^2] into the link frame.
    """

    name: str
    parent: str
    joint: str | None
    joint_type: str  # "revolute", "prismatic" or "fixed"
    joint_xyz: tuple[float, float, float]
    axis: tuple[float, float, float]
    lower: float
    upper: float
    mass: float
    com: tuple[float, float, float]
    inertial_quat_wxyz: tuple[float, float, float, float]
    diag_inertia: tuple[float, float, float]
    velocity_limit: float = 3.14


_Y = (0.0, 1.0, 0.0)
_X = (1.0, 0.0, 0.0)
_Z = (0.0, 0.0, 1.0)

#: ViperX 300 (vx300s) links; figures from Trossen's description (see module doc).
ARM_LINKS: tuple[ArmLinkSpec, ...] = (
    ArmLinkSpec(
        "arm_base_link",
        "base",
        None,
        "fixed",
        ARM_MOUNT_XYZ_M,
        _Z,
        0,
        0,
        0.969034,
        (-0.0534774, -0.000562575, 0.0205961),
        (-0.00292324, 0.712517, 0.00480387, 0.701633),
        (0.0071633, 0.00602451, 0.00169819),
    ),
    ArmLinkSpec(
        "shoulder_link",
        "arm_base_link",
        "waist",
        "revolute",
        (0.0, 0.0, 0.079),
        _Z,
        -3.14158,
        3.14158,
        0.798614,
        (0.000259233, -3.3552e-06, 0.0116129),
        (-0.476119, 0.476083, 0.52279, 0.522826),
        (0.00120156, 0.00113744, 0.0009388),
    ),
    ArmLinkSpec(
        "upper_arm_link",
        "shoulder_link",
        "shoulder",
        "revolute",
        (0.0, 0.0, 0.04805),
        _Y,
        -1.85005,
        1.25664,
        0.792592,
        (0.0206949, 4e-10, 0.226459),
        (0.0, 0.0728458, 0.0, 0.997343),
        (0.00911338, 0.008925, 0.000759317),
    ),
    ArmLinkSpec(
        "upper_forearm_link",
        "upper_arm_link",
        "elbow",
        "revolute",
        (0.05955, 0.0, 0.3),
        _Y,
        -1.76278,
        1.6057,
        0.322228,
        (0.105723, 0.0, 0.0),
        (-0.000621631, 0.704724, 0.0105292, 0.709403),
        (0.00144107, 0.00134228, 0.000152047),
    ),
    ArmLinkSpec(
        "lower_forearm_link",
        "upper_forearm_link",
        "forearm_roll",
        "revolute",
        (0.2, 0.0, 0.0),
        _X,
        -3.14158,
        3.14158,
        0.414823,
        (0.0513477, 0.00680462, 0.0),
        (-0.702604, -0.0796724, -0.702604, 0.0796724),
        (0.0005911, 0.000546493, 0.000155707),
    ),
    ArmLinkSpec(
        "wrist_link",
        "lower_forearm_link",
        "wrist_angle",
        "revolute",
        (0.1, 0.0, 0.0),
        _Y,
        -1.8675,
        2.23402,
        0.115395,
        (0.046743, -7.6652e-06, 0.010565),
        (-0.00100191, 0.544586, 0.0026583, 0.8387),
        (5.45707e-05, 4.63101e-05, 4.32692e-05),
    ),
    ArmLinkSpec(
        "gripper_link",
        "wrist_link",
        "wrist_rotate",
        "revolute",
        (0.069744, 0.0, 0.0),
        _X,
        -3.14158,
        3.14158,
        0.251652,
        (0.0395662, -2.56311e-07, 0.00400649),
        (0.62033, 0.619916, -0.339682, 0.339869),
        (0.000689546, 0.000650316, 0.000468142),
    ),
    ArmLinkSpec(
        "gripper_prop_link",
        "gripper_link",
        None,
        "fixed",
        (0.0485, 0.0, 0.0),
        _Z,
        0,
        0,
        0.008009,
        (0.002378, 2.85e-08, 0.0),
        (0.0, 0.0, 0.897698, 0.440611),
        (4.2979e-06, 2.8868e-06, 1.5314e-06),
    ),
    ArmLinkSpec(
        "left_finger_link",
        "gripper_link",
        "left_finger",
        "prismatic",
        (0.0687, 0.0, 0.0),
        _Y,
        0.021,
        0.057,
        0.034796,
        (0.017344, -0.0060692, 0.0),
        (0.449364, 0.449364, -0.54596, -0.54596),
        (2.48003e-05, 1.417e-05, 1.20797e-05),
        0.5,
    ),
    ArmLinkSpec(
        "right_finger_link",
        "gripper_link",
        "right_finger",
        "prismatic",
        (0.0687, 0.0, 0.0),
        _Y,
        -0.057,
        -0.021,
        0.034796,
        (0.017344, 0.0060692, 0.0),
        (0.44937, -0.44937, 0.545955, -0.545955),
        (2.48002e-05, 1.417e-05, 1.20798e-05),
        0.5,
    ),
)

#: Finger pad inner face offset from the finger joint origin along y [m]: the
#: gap between the pads is ``2 * q_left_finger - 2 * FINGER_PAD_INSET_M``.
FINGER_PAD_INSET_M = 0.0125
#: Hook at each fingertip, pointing inward [m] (the paper's small tip hook).
HOOK_LENGTH_M = 0.007


def finger_distance_m(q_left_finger: float) -> float:
    """Distance between the finger pads [m] for a left-finger position [m]."""
    return 2.0 * (q_left_finger - FINGER_PAD_INSET_M)


_LEFT_FINGER = JOINT_NAMES.index("left_finger")


def finger_gap_m(joint_pos: np.ndarray) -> float:
    """Distance between the finger pads [m] for a joint-position vector (``JOINT_NAMES`` order,
    ``RobotState.joint_pos``)."""
    return finger_distance_m(float(joint_pos[_LEFT_FINGER]))


@dataclass(frozen=True)
class StandingPose:
    """A nominal standing configuration (joint angles by name) and base height."""

    base_height_m: float
    joints_rad: dict[str, float] = field(default_factory=dict)

    def vector(self) -> np.ndarray:
        """Joint positions in ``JOINT_NAMES`` order, shape (len(JOINT_NAMES),)."""
        return np.array([self.joints_rad[n] for n in JOINT_NAMES])


def standing_pose() -> StandingPose:
    """Go2 nominal stance (thigh 0.8, calf -1.5) with the arm folded forward."""
    joints: dict[str, float] = {}
    for leg in LEG_NAMES:
        joints[f"{leg}_hip_joint"] = 0.0
        joints[f"{leg}_thigh_joint"] = 0.8
        joints[f"{leg}_calf_joint"] = -1.5
    joints.update(
        {
            "waist": 0.0,
            "shoulder": -0.6,
            "elbow": 0.6,
            "forearm_roll": 0.0,
            "wrist_angle": 0.4,
            "wrist_rotate": 0.0,
            "left_finger": 0.057,
            "right_finger": -0.057,
        }
    )
    return StandingPose(base_height_m=0.32, joints_rad=joints)
