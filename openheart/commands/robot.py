"""``openheart robot info``: the robot model as all three backends see it."""

from __future__ import annotations

import argparse
import json


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("robot", help="inspect the Go2 + ViperX 300 model")
    rsub = p.add_subparsers(dest="robot_command", metavar="SUBCOMMAND", required=True)
    info = rsub.add_parser("info", help="joint table, mass, and Pinocchio/MuJoCo FK agreement")
    info.add_argument("--json", action="store_true", help="print one JSON object")
    info.add_argument("--configs", type=int, default=100, help="random configurations for the FK check")
    info.set_defaults(handler=_info)


def _info(args: argparse.Namespace) -> int:
    import pinocchio as pin

    from openheart.world import World
    from robots import spec
    from robots.checks import fk_agreement
    from robots.description import mjcf_path, urdf_path
    from robots.loaders import pinocchio_model

    model = pinocchio_model()
    from robots.description import go2_description_dir, parse_go2_urdf

    arm_mass = float(sum(link.mass for link in spec.ARM_LINKS))
    go2_mass = parse_go2_urdf(go2_description_dir() / "urdf" / "go2.urdf").total_mass()
    world = World()
    fk = fk_agreement(args.configs)
    out = {
        "robot": "go2_vx300s",
        "nq": int(model.nq),
        "nv": int(model.nv),
        "nu": int(world.model.nu),
        "mass_kg": round(float(pin.computeTotalMass(model)), 6),
        "mass_go2_kg": round(go2_mass, 6),
        "mass_arm_kg": round(arm_mass, 6),
        "joint_names": list(spec.JOINT_NAMES),
        "actuator_names": list(spec.ACTUATOR_NAMES),
        "effort_limits": {j.name: j.effort_limit for j in spec.ACTUATED_JOINTS},
        "fk_max_err_m": fk.max_pos_err_m,
        "fk_max_rot_err_rad": fk.max_rot_err_rad,
        "fk_configurations": fk.configurations,
        "urdf": str(urdf_path()),
        "mjcf": str(mjcf_path()),
    }
    if args.json:
        print(json.dumps(out))
    else:
        for k, v in out.items():
            print(f"{k:>20}: {v}")
    return 0
