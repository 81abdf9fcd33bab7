"""Image strip of the whole-body QP: trot, stop, reach, grip and pull.

``python -m controllers.figures [--out docs/images]`` writes
``controller_strip.png`` (one row of frames) from a deterministic run.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from controllers.kinematics import ee_pose_heading
from controllers.simloop import SimLoop
from controllers.wbc import WholeBodyQP
from openheart.contracts import Command
from openheart.render import Renderer, grid, write_png

#: (start time [s], base velocity, EE position in the heading frame, EE rpy, gripper closed, pull [N]:
#: the force a handle that resists being pulled out puts on the gripper, toward +x of the heading frame).
SCRIPT = (
    (0.0, (0.4, 0.0, 0.0), None, (0.0, 0.0, 0.0), False, 0.0),
    (2.0, (0.2, 0.0, 0.6), None, (0.0, 0.0, 0.0), False, 0.0),
    (3.5, (0.0, 0.0, 0.0), (0.6, 0.15, 0.15), (0.0, 0.5, 0.3), False, 0.0),
    (5.0, (0.0, 0.0, 0.0), (0.55, -0.1, 0.4), (0.0, -0.2, -0.3), True, 0.0),
    (6.0, (0.0, 0.0, 0.0), (0.55, -0.1, 0.4), (0.0, -0.2, -0.3), True, 20.0),
)
SNAP_TIMES_S = (0.6, 1.6, 2.8, 4.6, 5.8, 7.4)


def render_strip(out_dir: Path, width: int = 480, height: int = 360) -> Path:
    loop = SimLoop(WholeBodyQP())
    state = loop.reset()
    ee0 = ee_pose_heading(state)[0]
    frames = []
    dt = loop.world.dt_s
    with Renderer(loop.world.model, width=width, height=height) as r:
        for i in range(int(max(SNAP_TIMES_S) / dt) + 1):
            t = i * dt
            seg = [s for s in SCRIPT if s[0] <= t][-1]
            _, vel, pos, rpy, close, pull = seg
            cmd = Command(
                ee_pos_m=np.array(ee0 if pos is None else pos),
                ee_quat_xyzw=Rotation.from_euler("xyz", rpy).as_quat(),
                base_vel=np.array(vel),
                gripper_close=close,
            )
            s = loop.world.robot_state()
            loop.set_ee_force_heading(s, np.array([pull, 0.0, 0.0]))
            loop.step(cmd)
            if any(abs(t - ts) < dt / 2 for ts in SNAP_TIMES_S):
                base = loop.world.data.xpos[loop.world.idx.base_body].copy()
                r.look_at(base + np.array([0.1, 0.0, 0.05]), distance=1.6, azimuth=120.0, elevation=-18.0)
                frames.append(r.frame(loop.world.data))
    return write_png(out_dir / "controller_strip.png", grid(frames, cols=len(frames)))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--out", type=Path, default=Path("docs/images"))
    args = p.parse_args()
    print(render_strip(args.out))


if __name__ == "__main__":
    main()
