"""Carry ArtIEst's estimate round the hinge while the gripper holds a handle that moves outward.

``probe_pulls --tracking`` shows that ``alpha_mix`` does not follow a turning part: on the
training objects' pulls its error grows from 0.16 rad just after the part starts to open to
0.76 rad once it is a third open, while the closed-object estimate carried by the handle's own
displacement stays within 0.15-0.31 rad (docs/planner.md, "Stage 26"). :class:`HingeAnchor` does that carrying from what the planner
observes, without simulator facts:

* when the gripper closes on something (its command is "close" and the fingers stop apart, at
  more than :data:`HOLD_FINGER_MIN_M`) and the current estimate is revolute (shorter than
  :data:`REVOLUTE_RADIUS_MAX_M`; a prismatic joint's alpha is a unit
  vector), it anchors the hinge point ``EE + alpha`` relative to the closed handle centre, in the
  odometry's yaw frame;
* while the grasp holds and the EE has moved more than :data:`OUTWARD_MIN_M` out of the closed
  panel's plane since that grasp (the part opens), alpha is ``hinge - EE``; otherwise it is
  ``alpha_mix``.

The EE stands in for the handle, so a grasp that slides along the handle shifts the anchor. It
is an option of the learned planner (``openheart eval --hinge-anchor``), not part of the paper's
ArtIEst. Every tensor here holds a batch of envs, so the same code runs in the planner (one env)
and on a probe's rows.
"""

from __future__ import annotations

import torch

from planner.anchor_options import ANCHOR_MODES
from planner.observations import PROPRIO_GROUPS

#: An estimate shorter than this [m] is read as revolute (a prismatic joint's alpha is a unit vector).
REVOLUTE_RADIUS_MAX_M = 0.7

#: Index of the gripper command of the previous action in the proprioception (> 0: close).
GRIP_COMMAND = PROPRIO_GROUPS["prev_action"].start + 9
#: Index of the finger distance in the proprioception.
FINGER = PROPRIO_GROUPS["finger"].start
#: The fingers have closed on something when they stop farther apart than this [m].
HOLD_FINGER_MIN_M = 0.02
#: The part is taken to open once the EE has moved this far [m] out of the closed panel's plane
#: since the grasp.
OUTWARD_MIN_M = 0.02


def _yaw_rotation(heading: torch.Tensor) -> torch.Tensor:
    """(n, 3, 3) rotations about z from the observation's heading (sin yaw, cos yaw)."""
    s, c = heading[:, 0], heading[:, 1]
    z, o = torch.zeros_like(s), torch.ones_like(s)
    return torch.stack([c, -s, z, s, c, z, z, z, o], -1).reshape(-1, 3, 3)


def panel_normal(panel_points: torch.Tensor) -> torch.Tensor:
    """(n, 3) unit normals of the closed panels, toward the robot, from their SAFE points
    (n, k, 3) in the base frame: the axis along which the points spread least."""
    centre = panel_points.mean(1, keepdim=True)
    c = panel_points - centre
    _, vec = torch.linalg.eigh(c.transpose(1, 2) @ c)
    n = vec[..., 0]
    return n * torch.where((n * -centre[:, 0]).sum(-1, keepdim=True) >= 0.0, 1.0, -1.0)


class HingeAnchor:
    """The estimate of :mod:`planner.hinge_anchor` for ``num_envs`` envs stepped together."""

    def __init__(self, num_envs: int, mode: str = "point", settle_steps: int = 0) -> None:
        """``settle_steps`` > 0: a grasp holds once the gripper command has been "close" for more
        than this many steps, whatever the finger gap (the fingers' closed stop on the tracker,
        17 mm apart, is as thin as the thinner grips, so the gap test of stage 26 misses most
        grasps of U-handles and thin bars); 0: the gap test (:data:`HOLD_FINGER_MIN_M`)."""
        if mode not in ANCHOR_MODES:
            raise ValueError(f"unknown hinge anchor mode {mode!r}; choose one of {ANCHOR_MODES}")
        if settle_steps < 0:
            raise ValueError(f"settle_steps {settle_steps}: >= 0")
        self.num_envs = num_envs
        self.mode = mode
        self.settle_steps = settle_steps
        #: Consecutive steps each env's gripper command has been "close".
        self.closed_steps = torch.zeros(num_envs, dtype=torch.long)
        #: Whether each env holds an anchor, and whether its gripper held something last step.
        self.anchored = torch.zeros(num_envs, dtype=torch.bool)
        self.holding = torch.zeros(num_envs, dtype=torch.bool)
        #: Hinge point minus the closed handle centre, EE minus the closed handle centre at the
        #: grasp that set it, and the closed panel's normal (the odometry's yaw frame).
        self.hinge_w = torch.zeros(num_envs, 3)
        self.grasp_w = torch.zeros(num_envs, 3)
        self.normal_w = torch.zeros(num_envs, 3)
        #: The hinge axis's direction at the grasp, ``alpha x normal`` (mode ``"line"``).
        self.axis_w = torch.zeros(num_envs, 3)

    def reset(self, envs: torch.Tensor | None = None) -> None:
        """Forget the anchor of ``envs`` (a bool mask; default all), as at an episode start."""
        if envs is None:
            envs = torch.ones(self.num_envs, dtype=torch.bool)
        self.anchored[envs] = False
        self.holding[envs] = False
        self.closed_steps[envs] = 0

    def __call__(self, groups: dict[str, torch.Tensor], alpha_mix: torch.Tensor) -> torch.Tensor:
        """This step's alpha (n, 3, base frame) from the raw observation groups
        (:meth:`planner.networks.PlannerModel.groups`) and ArtIEst's ``alpha_mix``."""
        pro = groups["raw_proprio"]
        closed = pro[:, GRIP_COMMAND] > 0.0
        self.closed_steps = torch.where(closed, self.closed_steps + 1, 0)
        if self.settle_steps > 0:
            holding = self.closed_steps > self.settle_steps
        else:
            holding = closed & (pro[:, FINGER] > HOLD_FINGER_MIN_M)
        new_grasp = holding & ~self.holding
        self.holding = holding
        if not (new_grasp | (self.anchored & holding)).any():
            return alpha_mix  # nothing to anchor or carry this step (most steps of an episode)
        rot = _yaw_rotation(groups["raw_heading"])
        ee_b = -groups["raw_ee_to_handle"]  # EE minus the closed handle centre
        ee_w = (rot @ ee_b[..., None])[..., 0]
        if new_grasp.any():
            # The normal of an anchor is the one taken at its grasp: the panel's SAFE points are
            # fixed in the world, so it holds for the episode (and the eigen-solve runs only here).
            carried = self._carried(rot, ee_w)
            current = torch.where((self.anchored & self._moved_out(ee_w))[:, None], carried, alpha_mix)
            grab = new_grasp & (current.norm(dim=-1) < REVOLUTE_RADIUS_MAX_M)
            if grab.any():
                n = panel_normal(groups["raw_safe_panel"][grab].reshape(int(grab.sum()), -1, 3))
                self.normal_w[grab] = (rot[grab] @ n[..., None])[..., 0]
                alpha_w = (rot[grab] @ current[grab][..., None])[..., 0]
                self.hinge_w[grab] = alpha_w + ee_w[grab]
                axis = torch.linalg.cross(alpha_w, self.normal_w[grab])
                self.axis_w[grab] = axis / axis.norm(dim=-1, keepdim=True).clamp(min=1e-9)
                self.grasp_w[grab] = ee_w[grab]
                self.anchored |= grab
        use = self.anchored & holding & self._moved_out(ee_w)
        if not use.any():
            return alpha_mix
        carried = self._carried(rot, ee_w)
        return torch.where(use[:, None], carried, alpha_mix)

    def _carried(self, rot: torch.Tensor, ee_w: torch.Tensor) -> torch.Tensor:
        """(n, 3) the anchored hinge minus the EE, in the base frame; in mode ``"line"`` its part
        along the hinge axis is dropped, so the fingers sliding along the axis move nothing."""
        d = self.hinge_w - ee_w
        if self.mode == "line":
            d = d - (d * self.axis_w).sum(-1, keepdim=True) * self.axis_w
        return (rot.transpose(1, 2) @ d[..., None])[..., 0]

    def _moved_out(self, ee_w: torch.Tensor) -> torch.Tensor:
        """(n,) whether the EE has moved more than :data:`OUTWARD_MIN_M` out of the panel since
        the grasp that set each env's anchor."""
        return ((ee_w - self.grasp_w) * self.normal_w).sum(-1) > OUTWARD_MIN_M
