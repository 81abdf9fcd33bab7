"""Build the Go2 + ViperX 300 for Pinocchio, Placo and MuJoCo from one tree.

The tree (:class:`RobotTree`) is made from Unitree's Go2 URDF (shipped by
``example-robot-data``) and the arm table in :mod:`robots.spec`. From it we emit

* a URDF with inertias only (for Pinocchio and Placo; a free-flyer root is added
  by the loaders), and
* an MJCF (for MuJoCo) with a free joint, torque motors at the real limits,
  joint damping/armature/friction, foot spheres, IMU and foot-touch sensors.

Both files are written to a cache folder keyed by a hash of their content, so
every process agrees on them and nothing is regenerated needlessly.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from openheart.errors import RobotDescriptionError
from robots import spec

_GO2_REL = Path("share/example-robot-data/robots/go2_description")


@dataclass
class Geom:
    """A collision/visual primitive or mesh in its link frame."""

    kind: str  # "mesh", "sphere", "box", "capsule"
    size: tuple[float, ...] = ()
    mesh_file: str | None = None
    pos: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quat_wxyz: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)
    fromto: tuple[float, ...] | None = None
    name: str | None = None
    friction: float | None = None
    rgba: str = "0.7 0.7 0.7 1"


@dataclass
class Link:
    name: str
    mass: float
    com: np.ndarray  # (3,) [m] in link frame
    inertia: np.ndarray  # (3, 3) [kg m^2] about the CoM, link-frame axes
    geoms: list[Geom] = field(default_factory=list)
    sites: dict[str, tuple[float, float, float]] = field(default_factory=dict)


@dataclass
class Joint:
    name: str
    kind: str  # "revolute", "prismatic", "fixed"
    parent: str
    child: str
    xyz: np.ndarray  # (3,) origin in parent frame [m]
    rpy: np.ndarray  # (3,) origin rotation [rad]
    axis: np.ndarray = field(default_factory=lambda: np.zeros(3))
    lower: float = 0.0
    upper: float = 0.0
    effort: float = 0.0
    velocity: float = 0.0


@dataclass
class RobotTree:
    """Links and joints of the whole robot; ``joints`` is in depth-first order."""

    root: str
    links: dict[str, Link]
    joints: list[Joint]
    mesh_dir: Path

    def children(self, link: str) -> list[Joint]:
        return [j for j in self.joints if j.parent == link]

    def total_mass(self) -> float:
        return float(sum(link.mass for link in self.links.values()))


def go2_description_dir() -> Path:
    """Folder of ``go2_description`` inside the installed example-robot-data."""
    import site
    import sysconfig

    roots = [os.environ.get("CMEEL_PREFIX", "")]
    roots += [str(Path(p) / "cmeel.prefix") for p in (sysconfig.get_paths()["purelib"], *site.getsitepackages())]
    for r in roots:
        c = Path(r) / _GO2_REL
        if r and (c / "urdf" / "go2.urdf").is_file():
            return c
    raise RobotDescriptionError(
        "go2_description not found: install example-robot-data (pip install example-robot-data) into this environment"
    )


def _floats(text: str | None, n: int, what: str, path: Path) -> np.ndarray:
    try:
        vals = np.array([float(t) for t in (text or "").split()])
    except ValueError as e:
        raise RobotDescriptionError(f"{path}: {what} is not a list of numbers: {text!r}") from e
    if vals.shape != (n,) or not np.all(np.isfinite(vals)):
        raise RobotDescriptionError(f"{path}: {what} must be {n} finite numbers, got {text!r}")
    return vals


def _number(text: str, what: str, path: Path) -> float:
    try:
        x = float(text)
    except ValueError as e:
        raise RobotDescriptionError(f"{path}: {what} is not a number: {text!r}") from e
    if not np.isfinite(x):
        raise RobotDescriptionError(f"{path}: {what} is not finite: {text!r}")
    return x


def parse_go2_urdf(path: Path) -> RobotTree:
    """Parse Unitree's Go2 URDF into a :class:`RobotTree` (collision meshes kept)."""
    if not path.is_file():
        raise RobotDescriptionError(f"robot description not found: {path}")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise RobotDescriptionError(f"{path}: malformed URDF XML: {e}") from e
    mesh_dir = path.parent.parent / "collisions"
    links: dict[str, Link] = {}
    for el in root.findall("link"):
        name = el.get("name", "")
        inertial = el.find("inertial")
        mass, com, inertia = 0.0, np.zeros(3), np.zeros((3, 3))
        if inertial is not None:
            origin = inertial.find("origin")
            com = _floats(origin.get("xyz") if origin is not None else "0 0 0", 3, f"{name} com", path)
            rpy = _floats(origin.get("rpy", "0 0 0") if origin is not None else "0 0 0", 3, "rpy", path)
            m_el = inertial.find("mass")
            mass = _number(m_el.get("value", "0"), f"link {name} mass", path) if m_el is not None else 0.0
            i_el = inertial.find("inertia")
            if i_el is not None:
                g = {
                    k: _number(i_el.get(k, "0"), f"link {name} inertia {k}", path)
                    for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
                }
                inertia = np.array(
                    [
                        [g["ixx"], g["ixy"], g["ixz"]],
                        [g["ixy"], g["iyy"], g["iyz"]],
                        [g["ixz"], g["iyz"], g["izz"]],
                    ]
                )
                rot = Rotation.from_euler("xyz", rpy).as_matrix()
                inertia = rot @ inertia @ rot.T
        geoms: list[Geom] = []
        for col in el.findall("collision"):
            mesh = col.find("geometry/mesh")
            if mesh is None:
                continue
            fname = Path(mesh.get("filename", "")).name
            mesh_path = mesh_dir / fname
            if not mesh_path.is_file():
                raise RobotDescriptionError(f"{path}: link {name}: mesh file not found: {mesh_path}")
            if "foot" in fname:
                continue  # feet use a contact sphere instead (clean point contacts)
            geoms.append(Geom(kind="mesh", mesh_file=str(mesh_path)))
        links[name] = Link(name=name, mass=mass, com=com, inertia=inertia, geoms=geoms)
    joints: list[Joint] = []
    for el in root.findall("joint"):
        origin = el.find("origin")
        axis_el = el.find("axis")
        lim = el.find("limit")
        parent_el, child_el = el.find("parent"), el.find("child")
        if parent_el is None or child_el is None:
            raise RobotDescriptionError(f"{path}: joint {el.get('name')} lacks parent or child")
        joints.append(
            Joint(
                name=el.get("name", ""),
                kind=el.get("type", "fixed"),
                parent=parent_el.get("link", ""),
                child=child_el.get("link", ""),
                xyz=_floats(origin.get("xyz", "0 0 0") if origin is not None else "0 0 0", 3, "xyz", path),
                rpy=_floats(origin.get("rpy", "0 0 0") if origin is not None else "0 0 0", 3, "rpy", path),
                axis=_floats(axis_el.get("xyz") if axis_el is not None else "0 0 0", 3, "axis", path),
                lower=_number(lim.get("lower", "0"), f"joint {el.get('name')} lower", path) if lim is not None else 0.0,
                upper=_number(lim.get("upper", "0"), f"joint {el.get('name')} upper", path) if lim is not None else 0.0,
                effort=_number(lim.get("effort", "0"), f"joint {el.get('name')} effort", path)
                if lim is not None
                else 0.0,
                velocity=_number(lim.get("velocity", "0"), f"joint {el.get('name')} velocity", path)
                if lim is not None
                else 0.0,
            )
        )
    # Drop frames that carry no mass and no child: lidar/radar mounts.
    keep = [j for j in joints if not (j.kind == "fixed" and j.child in ("radar",))]
    links.pop("radar", None)
    return RobotTree(root="base", links=links, joints=keep, mesh_dir=mesh_dir)


def _quat_to_matrix(q_wxyz: tuple[float, float, float, float]) -> np.ndarray:
    w, x, y, z = q_wxyz
    return Rotation.from_quat([x, y, z, w]).as_matrix()


def _add_arm(tree: RobotTree) -> None:
    """Append the ViperX 300 (and the EE frame) to the tree."""
    for ls in spec.ARM_LINKS:
        rot = _quat_to_matrix(ls.inertial_quat_wxyz)
        inertia = rot @ np.diag(ls.diag_inertia) @ rot.T
        tree.links[ls.name] = Link(ls.name, ls.mass, np.array(ls.com), inertia, geoms=_arm_geoms(ls.name))
        tree.joints.append(
            Joint(
                name=ls.joint or f"{ls.name}_fixed",
                kind=ls.joint_type,
                parent=ls.parent,
                child=ls.name,
                xyz=np.array(ls.joint_xyz),
                rpy=np.zeros(3),
                axis=np.array(ls.axis),
                lower=ls.lower,
                upper=ls.upper,
                effort=next((j.effort_limit for j in spec.JOINTS if j.name == ls.joint), 0.0),
                velocity=ls.velocity_limit,
            )
        )
    tree.links[spec.EE_FRAME] = Link(spec.EE_FRAME, 0.0, np.zeros(3), np.zeros((3, 3)))
    tree.joints.append(
        Joint(
            name="ee_fixed",
            kind="fixed",
            parent="gripper_link",
            child=spec.EE_FRAME,
            xyz=np.array(spec.EE_OFFSET_IN_GRIPPER_M),
            rpy=np.zeros(3),
        )
    )


_ARM_RGBA = "0.15 0.15 0.15 1"


def _arm_geoms(link: str) -> list[Geom]:
    """Primitive collision shapes for the arm (Trossen's meshes are not shipped)."""
    zero = 0.0  # manipulator friction is zero, as in the paper
    if link == "arm_base_link":
        return [Geom("box", (0.05, 0.045, 0.03), pos=(-0.02, 0.0, 0.03), friction=zero, rgba=_ARM_RGBA)]
    if link == "shoulder_link":
        return [Geom("cylinder", (0.035, 0.02), pos=(0.0, 0.0, 0.02), friction=zero, rgba=_ARM_RGBA)]
    if link == "upper_arm_link":
        return [Geom("capsule", (0.025,), fromto=(0, 0, 0.03, 0.05955, 0, 0.3), friction=zero, rgba=_ARM_RGBA)]
    if link == "upper_forearm_link":
        return [Geom("capsule", (0.022,), fromto=(0.02, 0, 0, 0.2, 0, 0), friction=zero, rgba=_ARM_RGBA)]
    if link == "lower_forearm_link":
        return [Geom("capsule", (0.02,), fromto=(0.0, 0, 0, 0.08, 0, 0), friction=zero, rgba=_ARM_RGBA)]
    if link == "wrist_link":
        return [Geom("box", (0.025, 0.025, 0.02), pos=(0.035, 0, 0), friction=zero, rgba=_ARM_RGBA)]
    if link == "gripper_link":
        return [Geom("box", (0.02, 0.05, 0.02), pos=(0.045, 0, 0), friction=zero, rgba=_ARM_RGBA)]
    if link in ("left_finger_link", "right_finger_link"):
        sgn = -1.0 if link == "left_finger_link" else 1.0
        # Pads 12 mm thick (inner face at the inset): thin pads let a squeezed bar tunnel through.
        pad_half_m = 0.006
        pad_y = sgn * (spec.FINGER_PAD_INSET_M - pad_half_m)
        hook_y = sgn * (spec.FINGER_PAD_INSET_M + spec.HOOK_LENGTH_M / 2.0 - 0.0005)
        return [
            Geom(
                "box",
                (0.03, pad_half_m, 0.012),
                pos=(0.03, pad_y, 0.0),
                friction=zero,
                name=f"{link}_pad",
                rgba="0.3 0.3 0.3 1",
            ),
            Geom(
                "box",
                (0.004, spec.HOOK_LENGTH_M / 2.0, 0.01),
                pos=(0.056, hook_y, 0.0),
                friction=zero,
                name=f"{link}_hook",
                rgba="0.8 0.4 0.1 1",
            ),
        ]
    return []


@lru_cache(maxsize=1)
def build_tree() -> RobotTree:
    """The whole robot: Go2 from example-robot-data plus the ViperX 300 arm."""
    tree = parse_go2_urdf(go2_description_dir() / "urdf" / "go2.urdf")
    _add_arm(tree)
    for foot in spec.FOOT_FRAMES:
        if foot not in tree.links:
            raise RobotDescriptionError(f"Go2 URDF lacks the foot frame {foot}")
        tree.links[foot].geoms.append(
            Geom("sphere", (spec.FOOT_RADIUS_M,), name=foot, friction=spec.FOOT_FRICTION, rgba="0.2 0.2 0.2 1")
        )
        tree.links[foot].sites[foot] = (0.0, 0.0, 0.0)
    if spec.IMU_FRAME not in tree.links:
        raise RobotDescriptionError(f"Go2 URDF lacks the {spec.IMU_FRAME!r} link")
    tree.links[spec.IMU_FRAME].sites[spec.IMU_FRAME] = (0.0, 0.0, 0.0)
    tree.links[spec.EE_FRAME].sites[spec.EE_FRAME] = (0.0, 0.0, 0.0)
    tree.joints = _depth_first(tree)
    names = [j.name for j in tree.joints if j.kind != "fixed"]
    if tuple(names) != spec.JOINT_NAMES:
        raise RobotDescriptionError(f"joint order {names} differs from robots.spec.JOINT_NAMES")
    return tree


def _depth_first(tree: RobotTree) -> list[Joint]:
    """Joints ordered depth-first, moving joints of a link before its fixed ones.

    Pinocchio's URDF reader visits children in file order; writing the URDF in
    this order makes Pinocchio's joint order equal to the MJCF body order.
    """
    order: list[Joint] = []

    def visit(link: str) -> None:
        kids = tree.children(link)
        for j in kids:
            order.append(j)
            visit(j.child)

    visit(tree.root)
    return order


# ---------------------------------------------------------------- URDF output


def _num(x: float) -> str:
    return repr(float(x))


def _fmt(v: np.ndarray | tuple[float, ...]) -> str:
    return " ".join(repr(float(x)) for x in v)


def to_urdf(tree: RobotTree) -> str:
    """URDF text with kinematics and inertias (no geometry)."""
    robot = ET.Element("robot", name="go2_vx300s")
    for link in tree.links.values():
        el = ET.SubElement(robot, "link", name=link.name)
        if link.mass > 0:
            inertial = ET.SubElement(el, "inertial")
            ET.SubElement(inertial, "origin", xyz=_fmt(link.com), rpy="0 0 0")
            ET.SubElement(inertial, "mass", value=_num(link.mass))
            i = link.inertia
            ET.SubElement(
                inertial,
                "inertia",
                ixx=_num(i[0, 0]),
                ixy=_num(i[0, 1]),
                ixz=_num(i[0, 2]),
                iyy=_num(i[1, 1]),
                iyz=_num(i[1, 2]),
                izz=_num(i[2, 2]),
            )
    for j in tree.joints:
        el = ET.SubElement(robot, "joint", name=j.name, type=j.kind)
        ET.SubElement(el, "origin", xyz=_fmt(j.xyz), rpy=_fmt(j.rpy))
        ET.SubElement(el, "parent", link=j.parent)
        ET.SubElement(el, "child", link=j.child)
        if j.kind != "fixed":
            ET.SubElement(el, "axis", xyz=_fmt(j.axis))
            ET.SubElement(
                el,
                "limit",
                lower=_num(j.lower),
                upper=_num(j.upper),
                effort=_num(j.effort),
                velocity=_num(j.velocity),
            )
    ET.indent(robot)
    return ET.tostring(robot, encoding="unicode")


# ---------------------------------------------------------------- MJCF output

#: Collision bits: robot geoms collide with the environment, never with each other.
ROBOT_CONTYPE, ROBOT_CONAFFINITY = 1, 2
ENV_CONTYPE, ENV_CONAFFINITY = 2, 3


def _quat_from_rpy(rpy: np.ndarray) -> np.ndarray:
    x, y, z, w = Rotation.from_euler("xyz", rpy).as_quat()
    return np.array([w, x, y, z])


def _mj_body(tree: RobotTree, parent_el: ET.Element, joint: Joint | None, link: Link, meshes: dict[str, str]) -> None:
    attrs = {"name": link.name}
    if joint is not None:
        attrs["pos"] = _fmt(joint.xyz)
        if np.any(joint.rpy != 0):
            attrs["quat"] = _fmt(_quat_from_rpy(joint.rpy))
    body = ET.SubElement(parent_el, "body", attrs)
    if joint is None:
        ET.SubElement(body, "freejoint", name="root")
    if link.mass > 0:
        i = link.inertia
        ET.SubElement(
            body,
            "inertial",
            pos=_fmt(link.com),
            mass=_num(link.mass),
            fullinertia=_fmt((i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2], i[1, 2])),
        )
    if joint is not None and joint.kind in ("revolute", "prismatic"):
        js = next(s for s in spec.JOINTS if s.name == joint.name)
        ET.SubElement(
            body,
            "joint",
            name=joint.name,
            type="hinge" if joint.kind == "revolute" else "slide",
            axis=_fmt(joint.axis),
            range=f"{joint.lower!r} {joint.upper!r}",
            damping=repr(js.damping),
            armature=repr(js.armature),
            frictionloss=repr(js.frictionloss),
        )
    for k, g in enumerate(link.geoms):
        ga = {
            "contype": str(ROBOT_CONTYPE),
            "conaffinity": str(ROBOT_CONAFFINITY),
            "rgba": g.rgba,
            "group": "1",
        }
        if g.name:
            ga["name"] = g.name
        if g.kind == "mesh":
            assert g.mesh_file is not None
            mname = meshes.setdefault(g.mesh_file, Path(g.mesh_file).stem)
            ga.update(type="mesh", mesh=mname)
        else:
            ga["type"] = g.kind
            ga["size"] = _fmt(g.size)
            if g.fromto is not None:
                ga["fromto"] = _fmt(g.fromto)
            else:
                ga["pos"] = _fmt(g.pos)
                ga["quat"] = _fmt(g.quat_wxyz)
        if g.friction is not None:
            ga["friction"] = f"{g.friction!r} 0.005 0.0001"
            if g.friction == 0.0:
                # Frictionless manipulator: condim 1 (normal force only) is MuJoCo's frictionless
                # contact; a near-zero friction in a pyramidal cone is ill-conditioned instead
                # (a squeezed handle can throw the robot). MuJoCo takes condim and friction by
                # max() between equal priorities, so a higher priority makes these win.
                ga["priority"] = "1"
                ga["condim"] = "1"
        if g.kind == "sphere" and g.name in spec.FOOT_FRAMES:
            ga["condim"] = "3"
        ga["mass"] = "0"
        del k
        ET.SubElement(body, "geom", ga)
    for sname, spos in link.sites.items():
        ET.SubElement(
            body,
            "site",
            name=sname,
            pos=_fmt(spos),
            size="0.025" if "foot" in sname else "0.01",
            rgba="1 0 0 0",
            group="4",
        )
    for j in tree.children(link.name):
        _mj_body(tree, body, j, tree.links[j.child], meshes)


def to_mjcf(tree: RobotTree) -> str:
    """MJCF text of the robot alone (no floor): the world adds scene elements."""
    mj = ET.Element("mujoco", model="go2_vx300s")
    ET.SubElement(mj, "compiler", angle="radian", autolimits="true", inertiafromgeom="false")
    asset = ET.SubElement(mj, "asset")
    world = ET.SubElement(mj, "worldbody")
    meshes: dict[str, str] = {}
    _mj_body(tree, world, None, tree.links[tree.root], meshes)
    for f, n in meshes.items():
        ET.SubElement(asset, "mesh", name=n, file=f)
    contact = ET.SubElement(mj, "contact")
    del contact
    eq = ET.SubElement(mj, "equality")
    ET.SubElement(eq, "joint", joint1="left_finger", joint2="right_finger", polycoef="0 -1 0 0 0")
    act = ET.SubElement(mj, "actuator")
    for js in spec.ACTUATED_JOINTS:
        lim = js.effort_limit
        ET.SubElement(act, "motor", name=js.name, joint=js.name, ctrlrange=f"{-lim!r} {lim!r}", ctrllimited="true")
    sens = ET.SubElement(mj, "sensor")
    ET.SubElement(sens, "framequat", name="imu_quat", objtype="site", objname=spec.IMU_FRAME)
    ET.SubElement(sens, "gyro", name="imu_gyro", site=spec.IMU_FRAME)
    ET.SubElement(sens, "accelerometer", name="imu_acc", site=spec.IMU_FRAME)
    ET.SubElement(sens, "velocimeter", name="imu_vel", site=spec.IMU_FRAME)
    for foot in spec.FOOT_FRAMES:
        ET.SubElement(sens, "touch", name=f"{foot}_touch", site=foot)
    ET.indent(mj)
    return ET.tostring(mj, encoding="unicode")


# ---------------------------------------------------------------- cache + loaders


def cache_dir() -> Path:
    d = Path(os.environ.get("OPENHEART_CACHE", Path(tempfile.gettempdir()) / "openheart-cache"))
    d.mkdir(parents=True, exist_ok=True)
    return d


def _write_cached(text: str, suffix: str) -> Path:
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    path = cache_dir() / f"go2_vx300s-{digest}{suffix}"
    if not path.exists():
        tmp = path.with_suffix(path.suffix + f".{os.getpid()}.tmp")
        tmp.write_text(text)
        tmp.replace(path)
    return path


@lru_cache(maxsize=1)
def urdf_path() -> Path:
    """Path of the generated URDF (Pinocchio / Placo)."""
    return _write_cached(to_urdf(build_tree()), ".urdf")


@lru_cache(maxsize=1)
def mjcf_path() -> Path:
    """Path of the generated MJCF of the robot alone."""
    return _write_cached(to_mjcf(build_tree()), ".xml")
