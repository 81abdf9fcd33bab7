"""ArtIEst's alpha snapped onto the object's possible joints, and carried round the hinge by the EE.

ArtIEst regresses ``alpha`` as a free 3-vector. The objects it is asked about have only five
possible joints (SPEC "Articulation information"): a hinge along one of the panel's four edges
(a side door hinged left or right, a flap hinged at the top or the bottom), or a slide, whose
alpha is the downward unit vector. The panel's cuboid, which the planner perceives once per
episode, fixes each hinge's line, so each of the five gives one alpha for the closed part.
:class:`AlphaTracker` does two things with them, from what the planner observes only (the
perceived cuboids, odometry, the EE position and the finger gap of the proprioception):

* **snap**: of the five closed-part alphas, it takes the one nearest to ArtIEst's ``alpha_mix``
  of this step (as vectors: a slide's alpha is a unit vector, a hinge's as long as its
  radius). Where ArtIEst names the right joint but points a little off (0.115 rad on average
  before contact on the training screen, docs/planner.md "Stage 39"), the snapped alpha is
  that joint's alpha exactly. Where it names the wrong joint, the snap keeps it wrong.
* **carry**: a hinged part turns as it opens, and its alpha with it. ArtIEst does not follow
  that (docs/planner.md "Stage 26"). For each hinge, the tracker keeps the angle the part is
  open by: while the EE lies on the circle that hinge's handle sweeps (within
  :attr:`AlphaTrackConfig.radial_tol_m` of its radius, and within
  :attr:`AlphaTrackConfig.axial_tol_m` of the handle along the hinge axis), the part is taken to
  be where the EE is, if the fingers are not wide open (they hold, close or let go of the
  handle); with the fingers wide open the EE can only push the part shut, so the angle only
  falls to the EE's. Elsewhere the angle stays as it was. The angle is measured about the hinge
  axis, so the fingers sliding along the handle (along the axis, or along the radius) do not
  move it.
* **identify** (an option, off by default: :attr:`AlphaTrackConfig.identify_m`): once the EE,
  holding, has moved ``identify_m`` from where a hold began, the joint whose path fits the held
  EE's (a circle about a hinge, a line along the panel normal) within
  :attr:`AlphaTrackConfig.fit_tol_m`, and :attr:`AlphaTrackConfig.fit_margin` times better than
  any other, replaces the snap's. It names the joint from how the held handle moves, where the
  grasp holds; with the committed planner's grasps the held EE does not follow the part (the
  part is flung ahead of it, a pinched knob pivots in the pads), and it names a wrong joint as
  often as it mends one (docs/planner.md, "Stage 41").

The hinge lines are put on the panel's back face (the side away from the robot) at its edges.
Every object of the catalogue has its hinge there: for all 75 training and test objects the
nearest of the five alphas is the object's own, to 1e-7 rad. The object generator
(``assets.generate``, the geometry bank) puts it on the front face instead, one panel
thickness nearer the robot, which turns the alpha by at most 0.09 rad.

It is an option of the learned planner (``openheart eval --alpha-track``), off by default, not
part of the paper's ArtIEst. Its alpha is nearer the truth on the training objects (0.17 rad
over the episode against ArtIEst's 0.27) and a little on the test ones (0.37 against 0.41), but
the committed student, fitted on ArtIEst's own alpha, opens fewer knobs with it (test success
0.920 -> 0.807; docs/planner.md "Stage 39"). A student fitted with it in the DAgger loop
(``python -m planner.imitation --alpha-track``) opens fewer still (0.790, against 0.853 for a
rerun of the same DAgger step without it; docs/planner.md "Stage 40").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from openheart.errors import ConfigError
from openheart.rotations import axis_angle_matrix

#: The five joints, in the order of :attr:`JointHypotheses.alphas`: a hinge on the panel's left
#: or right edge (as the robot faces the panel), on its top or bottom edge, and a slide.
JOINTS = ("hinge_left", "hinge_right", "hinge_top", "hinge_bottom", "slide")
#: How :class:`AlphaTracker`'s snap measures nearness (:attr:`AlphaTrackConfig.nearest`).
NEAREST = ("vector", "direction")
#: A slide's alpha: the downward unit vector (SPEC "Articulation information").
SLIDE_ALPHA = np.array([0.0, 0.0, -1.0])
#: The hinge of each catalogue opening direction (a drawer, ``out``, slides).
_HINGE_OF_DIRECTION = {"left": "hinge_left", "right": "hinge_right", "up": "hinge_top", "down": "hinge_bottom"}


def joint_of_direction(opening_direction: str) -> int:
    """Index in :data:`JOINTS` of the joint of an object that opens toward ``opening_direction``
    (``planner.articulated.Articulated.opening_direction``)."""
    return JOINTS.index(_HINGE_OF_DIRECTION.get(opening_direction, "slide"))


@dataclass(frozen=True)
class AlphaTrackConfig:
    """Settings of :class:`AlphaTracker`."""

    #: The EE lies on a hinge's circle when its distance from the hinge axis is within this of the
    #: handle centre's [m].
    radial_tol_m: float = 0.05
    #: ... and it lies within this of the handle centre along the hinge axis [m].
    axial_tol_m: float = 0.15
    #: Fingers at least this far apart [m] are wide open: the EE can push the part shut, not pull
    #: it open. (Open, they stand 0.089 m apart; closed on nothing, 0.016 m.)
    open_finger_m: float = 0.07
    #: How the snap finds the joint nearest ArtIEst's alpha: ``"vector"``, the least distance
    #: between the vectors (ArtIEst is fitted by MSE on the vector, and its length, a hinge's
    #: radius or a slide's 1, tells a drawer from a flap hinged at the bottom, whose alphas both
    #: point down); ``"direction"``, the least angle.
    nearest: str = "vector"
    #: **identify**: once the EE, holding, has moved this far [m] from where the hold began, the
    #: joint is the one whose path the held EE fits best, not the snap's (``inf``: never, the
    #: snap only; the default). See :class:`AlphaTracker`.
    identify_m: float = float("inf")
    #: A hold begins where the fingers close within this [m] of the handle (closed, or where a
    #: hinge's tracked angle puts it); it ends when they open wide.
    hold_start_m: float = 0.1
    #: ... and a joint is named only where its path fits the held EE's within this RMS [m] (a
    #: hand that slipped off the handle, still closed, fits none) ...
    fit_tol_m: float = 0.015
    #: ... and every other joint's fits it at least this many times worse.
    fit_margin: float = 1.5
    #: The held EE path's samples kept for the fit (the latest ones) [steps].
    hold_window: int = 250

    def __post_init__(self) -> None:
        if self.nearest not in NEAREST:
            raise ConfigError(f"alpha track nearest {self.nearest!r}: one of {', '.join(NEAREST)}")
        for name in ("radial_tol_m", "axial_tol_m", "open_finger_m", "hold_start_m", "fit_tol_m"):
            value = getattr(self, name)
            if not np.isfinite(value) or value <= 0.0:
                raise ConfigError(f"alpha track {name} {value}: must be a positive number")
        if np.isnan(self.identify_m) or self.identify_m <= 0.0:
            raise ConfigError(f"alpha track identify_m {self.identify_m}: must be positive (inf: never)")
        if not np.isfinite(self.fit_margin) or self.fit_margin < 1.0:
            raise ConfigError(f"alpha track fit_margin {self.fit_margin}: must be a number >= 1")
        if int(self.hold_window) != self.hold_window or self.hold_window < 2:
            raise ConfigError(f"alpha track hold_window {self.hold_window}: must be an integer >= 2")


def _cuboid_axes(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(axes (3, 3) columns longest side first, half extents (3,), centre (3,)) of 8 corners."""
    from planner.articulated import cuboid_axes

    return cuboid_axes(np.asarray(corners, dtype=float))


def _signed_angle(axis: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """Angle [rad] from ``a`` to ``b`` about ``axis`` (both normal to it)."""
    return float(np.arctan2(np.cross(a, b) @ axis, a @ b))


@dataclass(frozen=True)
class JointHypotheses:
    """The five joints a perceived object can have, in the world frame, for the closed part.

    Attributes:
        alphas: (5, 3) each joint's alpha at the handle centre (:data:`JOINTS` order).
        axes: (4, 3) the hinges' unit axes, oriented so that a positive turn opens the part.
        hinge_points: (4, 3) a point on each hinge's line.
        handle_centre: (3,) the closed handle's centre.
        normal: (3,) the panel's unit normal, toward the robot.
    """

    alphas: np.ndarray
    axes: np.ndarray
    hinge_points: np.ndarray
    handle_centre: np.ndarray
    normal: np.ndarray

    @classmethod
    def of(cls, handle_corners: np.ndarray, panel_corners: np.ndarray, robot_xy: np.ndarray) -> JointHypotheses:
        """From the perceived cuboids (8, 3) and where the robot stands (its side of the panel).

        Raises:
            ValueError: a cuboid with non-finite corners, or a panel with no vertical side.
        """
        handle = np.asarray(handle_corners, dtype=float)
        panel = np.asarray(panel_corners, dtype=float)
        if handle.shape != (8, 3) or panel.shape != (8, 3):
            raise ValueError(f"cuboids of 8 corners expected, got {handle.shape} and {panel.shape}")
        if not (np.isfinite(handle).all() and np.isfinite(panel).all()):
            raise ValueError("a perceived cuboid has non-finite corners")
        axes, half, centre = _cuboid_axes(panel)
        normal = axes[:, 2].copy()
        to_robot = np.array([robot_xy[0] - centre[0], robot_xy[1] - centre[1], 0.0])
        if normal @ to_robot < 0.0:
            normal = -normal
        # The panel's in-plane sides: the one nearer the vertical is its height.
        iv = 0 if abs(axes[2, 0]) > abs(axes[2, 1]) else 1
        up, half_up = axes[:, iv].copy(), half[iv]
        if up[2] < 0.0:
            up = -up
        if abs(up[2]) < 0.5:
            raise ValueError("the perceived panel has no side within 60 deg of the vertical")
        left = np.cross(up, -normal)  # the robot's left as it faces the panel
        half_left = half[1 - iv]
        face = centre - normal * half[2]
        handle_centre = handle.mean(axis=0)
        points = np.array([face + left * half_left, face - left * half_left, face + up * half_up, face - up * half_up])
        lines = np.array([up, up, left, left])
        alphas, axes_out = [], []
        for p, u in zip(points, lines, strict=True):
            d = p - handle_centre
            alpha = d - u * (d @ u)
            # Oriented so that a positive turn carries the handle toward the robot.
            axes_out.append(u if np.cross(u, -alpha) @ normal > 0.0 else -u)
            alphas.append(alpha)
        alphas.append(SLIDE_ALPHA)
        return cls(np.array(alphas), np.array(axes_out), points, handle_centre, normal)


class AlphaTracker:
    """:mod:`planner.alpha_track`'s estimate for one robot; :meth:`reset` at each episode start.

    Attributes:
        joint: index in :data:`JOINTS` of the joint the latest step took.
        angles: (4,) how far each hinge's part is taken to be open [rad].
    """

    def __init__(self, config: AlphaTrackConfig | None = None) -> None:
        self.config = config or AlphaTrackConfig()
        self.hyp: JointHypotheses | None = None
        self.joint = len(JOINTS) - 1
        self.angles = np.zeros(4)
        #: the joint the held EE's path named (index in :data:`JOINTS`), None until one did
        self.identified: int | None = None
        self._hold: list[np.ndarray] = []
        self._holding = False

    def reset(self, handle_corners: np.ndarray, panel_corners: np.ndarray, robot_xy: np.ndarray) -> None:
        """A new episode: the perceived cuboids, and the robot's position (world frame)."""
        self.hyp = JointHypotheses.of(handle_corners, panel_corners, robot_xy)
        self.joint = len(JOINTS) - 1
        self.angles = np.zeros(4)
        self.identified = None
        self._hold, self._holding = [], False

    def path_residuals(self, path_w: np.ndarray) -> np.ndarray:
        """(5,) RMS distance [m] of a held point's world path (n, 3) from the nearest path each
        joint could give it (:data:`JOINTS` order): a hinge keeps the point's distance from its
        axis and its place along it (a circle about the axis); a slide moves it along the panel
        normal (a line). Each is fitted to the whole path (the circle's radius and height, the
        line's place), so no one sample anchors it."""
        if self.hyp is None:
            raise RuntimeError("AlphaTracker.reset must be called at the episode start")
        h = self.hyp
        path = np.asarray(path_w, dtype=float)
        out = np.empty(len(JOINTS))
        for k in range(4):
            v = path - h.hinge_points[k]
            along = v @ h.axes[k]
            radial = np.linalg.norm(v - np.outer(along, h.axes[k]), axis=1)
            out[k] = np.sqrt(np.var(radial) + np.var(along))
        off = path - np.outer(path @ h.normal, h.normal)
        out[4] = np.sqrt(np.sum(np.var(off, axis=0)))
        return out

    def _handle_now(self, k: int) -> np.ndarray:
        """Where joint ``k``'s tracked angle puts the handle centre (world)."""
        h = self.hyp
        assert h is not None
        if k == len(JOINTS) - 1:
            return h.handle_centre
        p = h.handle_centre - h.hinge_points[k]
        return h.hinge_points[k] + axis_angle_matrix(h.axes[k], float(self.angles[k])) @ p

    def _follow_hold(self, ee: np.ndarray, holds: bool) -> None:
        """**identify**: keep the held EE's path; once it spans :attr:`AlphaTrackConfig.identify_m`,
        name the joint whose path it fits best, if that fit is close and clearly the best."""
        cfg = self.config
        if not holds:
            self._holding, self._hold = False, []
            return
        if not self._holding:
            near = min(float(np.linalg.norm(ee - self._handle_now(k))) for k in range(len(JOINTS)))
            if near >= cfg.hold_start_m:
                return
            self._holding = True
        self._hold.append(ee.copy())
        if len(self._hold) > cfg.hold_window:
            del self._hold[0]
        path = np.array(self._hold)
        if float(np.max(np.linalg.norm(path - path[0], axis=1))) >= cfg.identify_m:
            res = self.path_residuals(path)
            best, second = np.sort(res)[:2]
            if best < cfg.fit_tol_m and second >= cfg.fit_margin * best:
                self.identified = int(np.argmin(res))

    def __call__(
        self, alpha_b: np.ndarray, base_pos: np.ndarray, base_rot: np.ndarray, ee_pos_b: np.ndarray, finger_m: float
    ) -> np.ndarray:
        """This step's alpha (3,), base frame, from ArtIEst's ``alpha_b`` (base frame), the base's
        odometry (position (3,), rotation (3, 3) base to world), the EE position (3,, base frame)
        and the finger gap [m]. Call it once per planner step: the angles follow the EE."""
        if self.hyp is None:
            raise RuntimeError("AlphaTracker.reset must be called at the episode start")
        h, cfg = self.hyp, self.config
        ee = base_pos + base_rot @ np.asarray(ee_pos_b, dtype=float)
        holds = float(finger_m) < cfg.open_finger_m
        for k in range(4):
            u = h.axes[k]
            v = ee - h.hinge_points[k]
            along = v @ u - (h.handle_centre - h.hinge_points[k]) @ u
            v = v - u * (v @ u)
            radius = float(np.linalg.norm(h.alphas[k]))
            if abs(float(np.linalg.norm(v)) - radius) >= cfg.radial_tol_m or abs(along) >= cfg.axial_tol_m:
                continue
            angle = max(_signed_angle(u, -h.alphas[k], v), 0.0)
            self.angles[k] = angle if holds else min(self.angles[k], angle)
        if np.isfinite(cfg.identify_m):
            self._follow_hold(ee, holds)
        alphas_b = h.alphas @ base_rot  # each row R^T a
        a = np.asarray(alpha_b, dtype=float)
        if self.identified is not None:
            self.joint = self.identified
        elif self.config.nearest == "vector":
            self.joint = int(np.argmin(np.linalg.norm(alphas_b - a, axis=1)))
        else:
            cos = alphas_b @ a / np.maximum(np.linalg.norm(alphas_b, axis=1) * np.linalg.norm(a), 1e-9)
            self.joint = int(np.argmax(cos))
        if self.joint == 4:
            return alphas_b[4]
        return base_rot.T @ self.joint_alpha_w(self.joint)

    def joint_alpha_w(self, joint: int) -> np.ndarray:
        """(3,) world-frame alpha of ``joint`` (index in :data:`JOINTS`) with its part open by
        the angle the tracker keeps for it (a slide's does not turn)."""
        if self.hyp is None:
            raise RuntimeError("AlphaTracker.reset must be called at the episode start")
        if joint == len(JOINTS) - 1:
            return self.hyp.alphas[joint]
        return axis_angle_matrix(self.hyp.axes[joint], float(self.angles[joint])) @ self.hyp.alphas[joint]
