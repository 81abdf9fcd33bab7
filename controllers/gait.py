"""Trot scheduler, swing-foot trajectories and foothold placement.

The scheduler keeps one gait phase ``phi`` in [0, 1). Leg ``k`` has the local
phase ``s_k = (phi + offset_k) mod 1``; it is in stance while ``s_k < duty`` and
swings for the rest of the cycle. A trot pairs the diagonals (FL+RR, FR+RL) with
offsets 0 and 0.5. With ``duty > 0.5`` the cycle has two four-foot windows
(``phi`` in ``[0, duty - 0.5)`` and ``[0.5, duty)``): the gait starts and stops
only inside one, so a start or stop never cuts a swing short.

Footholds follow Raibert's rule with a capture-point correction (as in
Quadruped-PyMPC and MIT Cheetah 3):

    p_foot = p_hip(t_td) + (T_stance / 2) v_hip_cmd + sqrt(h / g) (v_hip - v_hip_cmd)

with ``p_hip(t_td)`` the hip's nominal foot position predicted at touchdown from
the measured base velocity and the commanded yaw rate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from robots import spec

GRAVITY_MPS2 = 9.81

#: Diagonal trot: FL and RR together, FR and RL half a cycle later (spec.FOOT_FRAMES order).
TROT_OFFSETS = (0.0, 0.5, 0.5, 0.0)


@dataclass(frozen=True)
class GaitConfig:
    """Trot timing and foot placement.

    Attributes:
        period_s: gait cycle [s].
        duty: stance fraction of the cycle per leg (> 0.5 gives four-foot windows).
        swing_height_m: apex of the swing above the lift-off/touch-down line [m].
        start_speed: command norm above which the robot trots
            (|v| [m/s] + 0.3 m * |yaw rate| [rad/s]).
        capture_gain_s: gain on the hip velocity error [s]; ``None`` uses sqrt(h / g).
        max_step_m: cap on the foothold's distance from the nominal foot position [m].
        early_contact_progress: swing progress after which a touching foot turns to stance.
    """

    period_s: float = 0.36
    duty: float = 0.6
    swing_height_m: float = 0.07
    start_speed: float = 0.03
    capture_gain_s: float | None = None
    max_step_m: float = 0.18
    early_contact_progress: float = 0.75

    @property
    def stance_s(self) -> float:
        return self.duty * self.period_s

    @property
    def swing_s(self) -> float:
        return (1.0 - self.duty) * self.period_s

    def trots(self, base_vel: np.ndarray) -> bool:
        """Whether the base command (vx, vy, yaw rate) makes the robot trot: its
        :func:`command_speed` is over ``start_speed`` (below it the robot stands on four feet)."""
        return command_speed(base_vel) > self.start_speed


def command_speed(base_vel: np.ndarray) -> float:
    """The base command's norm the trot starts on (:attr:`GaitConfig.start_speed`):
    |v| [m/s] + 0.3 m * |yaw rate| [rad/s] of (vx, vy, yaw rate)."""
    return math.hypot(float(base_vel[0]), float(base_vel[1])) + 0.3 * abs(float(base_vel[2]))


@dataclass(frozen=True)
class LegPhase:
    """Where one leg is in its cycle.

    Attributes:
        stance: scheduled stance.
        progress: swing progress in [0, 1] (0 while in stance).
        time_to_touchdown_s: time left in the swing [s] (0 in stance).
    """

    stance: bool
    progress: float
    time_to_touchdown_s: float


class TrotScheduler:
    """Phase clock with stand/trot switching inside the four-foot windows."""

    def __init__(self, config: GaitConfig) -> None:
        self.config = config
        self.offsets = np.array(TROT_OFFSETS)
        self.phi = 0.0
        self.walking = False

    def reset(self) -> None:
        self.phi = 0.0
        self.walking = False

    def _in_four_foot_window(self, phi: float) -> bool:
        d = self.config.duty - 0.5
        return (phi % 0.5) < d - 1e-9

    def advance(self, dt_s: float, want_walk: bool) -> None:
        """Advance the clock by ``dt_s``; start or stop only inside a four-foot window."""
        if not self.walking:
            if want_walk:
                self.walking = True
                # Enter the window's start so the first swing comes after a short four-foot phase.
                self.phi = 0.5 if self.phi >= 0.5 else 0.0
            else:
                return
        if not want_walk and self._in_four_foot_window(self.phi):
            self.walking = False
            return
        self.phi = (self.phi + dt_s / self.config.period_s) % 1.0

    def legs(self) -> list[LegPhase]:
        """The four legs' phases, spec.FOOT_FRAMES order."""
        if not self.walking:
            return [LegPhase(True, 0.0, 0.0) for _ in range(4)]
        cfg = self.config
        out = []
        for off in self.offsets:
            s = (self.phi + off) % 1.0
            if s < cfg.duty:
                out.append(LegPhase(True, 0.0, 0.0))
            else:
                progress = (s - cfg.duty) / (1.0 - cfg.duty)
                out.append(LegPhase(False, float(progress), float((1.0 - progress) * cfg.swing_s)))
        return out


@dataclass(frozen=True)
class SwingSample:
    """Swing-foot reference in the world: position [m], velocity [m/s], acceleration [m/s^2]."""

    pos: np.ndarray
    vel: np.ndarray
    acc: np.ndarray


def swing_reference(
    p_liftoff: np.ndarray, p_touchdown: np.ndarray, progress: float, swing_s: float, height_m: float
) -> SwingSample:
    """Swing trajectory: cubic smoothstep in xyz plus a quartic apex bump in z.

    ``b(s) = 3 s^2 - 2 s^3`` moves the foot from lift-off to touch-down with zero
    velocity at both ends; ``16 h s^2 (1 - s)^2`` lifts it to ``h`` at mid-swing.

    Args:
        p_liftoff, p_touchdown: (3,) world positions [m].
        progress: swing progress s in [0, 1].
        swing_s: swing duration [s].
        height_m: apex height above the straight line [m].
    """
    s = min(max(float(progress), 0.0), 1.0)
    ds = 1.0 / swing_s
    b, db, ddb = 3 * s**2 - 2 * s**3, 6 * s - 6 * s**2, 6 - 12 * s
    bump = 16 * height_m * s**2 * (1 - s) ** 2
    dbump = 32 * height_m * s * (1 - s) * (1 - 2 * s)
    ddbump = 32 * height_m * ((1 - 2 * s) ** 2 - 2 * s * (1 - s))
    delta = p_touchdown - p_liftoff
    up = np.array([0.0, 0.0, 1.0])
    pos = p_liftoff + delta * b + up * bump
    vel = (delta * db + up * dbump) * ds
    acc = (delta * ddb + up * ddbump) * ds * ds
    return SwingSample(pos=pos, vel=vel, acc=acc)


def foothold(
    p_nominal_heading: np.ndarray,
    base_pos_world: np.ndarray,
    base_vel_world: np.ndarray,
    yaw_rad: float,
    cmd_vel_heading: np.ndarray,
    time_to_touchdown_s: float,
    config: GaitConfig,
    height_m: float,
) -> np.ndarray:
    """Touch-down position (3,) in the world, z on the ground (foot radius).

    Args:
        p_nominal_heading: (3,) nominal foot position in the heading frame [m].
        base_pos_world: (3,) base position [m].
        base_vel_world: (3,) measured base linear velocity in the world [m/s].
        yaw_rad: base yaw [rad].
        cmd_vel_heading: (3,) commanded (vx, vy [m/s], yaw rate [rad/s]) in the heading frame.
        time_to_touchdown_s: time left in the swing [s].
        config: gait configuration.
        height_m: trunk height for the capture-point gain [m].
    """
    wz = float(cmd_vel_heading[2])
    yaw_td = yaw_rad + wz * time_to_touchdown_s
    c, s = np.cos(yaw_td), np.sin(yaw_td)
    R = np.array([[c, -s], [s, c]])
    r_hip = R @ p_nominal_heading[:2]
    c0, s0 = np.cos(yaw_rad), np.sin(yaw_rad)
    R0 = np.array([[c0, -s0], [s0, c0]])
    v_cmd = R0 @ cmd_vel_heading[:2]
    # The hip's velocity includes the yaw rate's tangential part.
    v_hip_cmd = v_cmd + wz * np.array([-r_hip[1], r_hip[0]])
    v_hip = base_vel_world[:2] + wz * np.array([-r_hip[1], r_hip[0]])
    k = config.capture_gain_s if config.capture_gain_s is not None else np.sqrt(height_m / GRAVITY_MPS2)
    hip_td = base_pos_world[:2] + base_vel_world[:2] * time_to_touchdown_s + r_hip
    step = 0.5 * config.stance_s * v_hip_cmd + k * (v_hip - v_hip_cmd)
    n = math.hypot(step[0], step[1])
    if n > config.max_step_m:
        step *= config.max_step_m / n
    xy = hip_td + step
    return np.array([xy[0], xy[1], spec.FOOT_RADIUS_M])
