"""The simulator service: MuJoCo physics for one robot (and an optional object) over a bus.

Publishes ``state`` every control period (and the planner ticks' states again on
``planner_state``) and ``perception`` at 10 Hz, applies the
``joint_command`` answering each state, and runs episodes on request (``episode`` RESET).

Episode protocol (both clocks)::

    client  -> RESET(ep, seed, object, duration, clock)
    sim     -> BEGIN(ep, seed, object, duration, physics dt, clock)
    ctrl    -> READY(ep, control period)      planner -> READY(ep, planner period)
    sim     :  steps (below) until the duration, a fall, or an abort
    sim     -> END(ep), then SUMMARY(ep, JSON)

Lockstep: state ``k`` is published and physics waits for the joint command with seq ``k``
(bounded by ``step_timeout_s``; a peer going down aborts the episode). Real time: state
``k`` is published on the wall clock; a joint command that has not arrived by the next
period is a missed deadline and the previous one is held.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from openheart.contracts import JointCommand
from openheart.errors import MessageError, OpenHeartError
from openheart.keys import Keys
from openheart.messages import (
    STATE_PERCEPTION_FRESH,
    STATE_PLANNER_TICK,
    Clock,
    EpisodeAction,
    EpisodeControl,
    JointCommandCodec,
    PerceptionCodec,
    Role,
    StateCodec,
    encode_summary,
)
from openheart.services.controller import damping_command
from openheart.services.runtime import ServiceBase, Stopped, Tag
from openheart.services.schedule import Schedule
from openheart.services.simnode import SimNode, episode_summary, start_pose
from openheart.services.summary import ABORTED_BY_SIGNAL, EpisodeSummary, Timings
from openheart.transport import Bus

CLOCKS = {"lockstep": Clock.LOCKSTEP, "realtime": Clock.REALTIME}


@dataclass(frozen=True)
class SimServiceConfig:
    """Attributes:
    clock: the default clock (a RESET may choose another).
    peers: services that must be up and READY before an episode starts.
    start: start pose mode (``near`` / ``paper``).
    step_timeout_s: lockstep: longest wait for one joint command [s].
    start_timeout_s: longest wait for the peers at episode start [s].
    video: write an MP4 of each episode here (None: no video).
    video_fps: frames per second of the video.
    """

    clock: Clock = Clock.LOCKSTEP
    peers: tuple[str, ...] = ("controller", "planner")
    start: str = "near"
    step_timeout_s: float = 10.0
    start_timeout_s: float = 60.0
    video: Path | None = None
    video_fps: int = 30


class _Abort(OpenHeartError):
    """The episode cannot go on (reason in the message)."""


class _Video:
    """Frames of the episode, written as they are rendered (a front-left view of robot and object)."""

    def __init__(self, node: SimNode, path: Path, fps: int) -> None:
        import imageio.v2 as iio2

        from openheart.render import Renderer

        path.parent.mkdir(parents=True, exist_ok=True)
        self.path = path
        self._node = node
        self._every = max(1, round(1.0 / (fps * node.dt_s)))
        self._renderer = Renderer(node.world.model, 640, 480)
        real_fps = 1.0 / (self._every * node.dt_s)
        self._writer: Any = iio2.get_writer(path, fps=real_fps, codec="libx264", quality=7, macro_block_size=8)  # type: ignore[attr-defined]
        self.frames = 0

    def maybe_frame(self, k_before: int, k_after: int) -> None:
        if k_after // self._every == k_before // self._every and k_before != 0:
            return
        w = self._node.world
        target = w.data.xpos[w.idx.base_body].copy()
        if self._node.obj is not None:
            target = 0.5 * (target + self._node.obj.handle_corners_world.mean(axis=0))
        target[2] = 0.35
        self._renderer.look_at(target, distance=2.0, azimuth=60.0, elevation=-15.0)
        self._writer.append_data(self._renderer.frame(w.data))
        self.frames += 1

    def close(self) -> None:
        self._writer.close()
        self._renderer.close()


class SimService(ServiceBase):
    """The simulator process's loop.

    Args:
        bus: transport session.
        keys: the robot's keys.
        config: clock, peers, timeouts, video.
        obj: object to load before the first RESET (speeds up the first episode).
    """

    def __init__(self, bus: Bus, keys: Keys, config: SimServiceConfig | None = None, obj: Any = None) -> None:
        super().__init__("sim", bus, keys)
        self.cfg = config or SimServiceConfig()
        self.node = SimNode(obj)
        self._pub_state = bus.publisher(keys.state)
        self._pub_planner_state = bus.publisher(keys.planner_state)
        self._pub_perception = bus.publisher(keys.perception)
        self._pub_summary = bus.publisher(keys.summary)
        self._state_codec, self._perc_codec, self._jc_codec = StateCodec(), PerceptionCodec(), JointCommandCodec()
        bus.subscribe(keys.joint_command, self.inbox, Tag.JOINT_COMMAND)
        self._shutdown = False
        self.episodes = 0
        self.last_summary: EpisodeSummary | None = None
        self._overruns = 0
        self._t_publish, self._t_wait, self._t_physics = Timings(), Timings(), Timings()
        self.announce()

    def stats(self) -> dict[str, Any]:
        return {**super().stats(), "episodes": self.episodes, "object": self.node.object_name}

    # -- idle loop ---------------------------------------------------------------------------------
    def run(self) -> int:
        while not self._shutdown:
            item = self.inbox.get(timeout_s=0.5)
            if item is None:
                continue
            tag, payload = item
            if tag == Tag.EPISODE:
                msg = self.decode_episode(payload)
                if msg is None:
                    continue
                if msg.action == EpisodeAction.SHUTDOWN:
                    self.log.info("shutdown requested")
                    return 0
                if msg.action == EpisodeAction.RESET:
                    self.run_episode(msg)
            elif tag == Tag.PEER:
                self.handle_peer(payload)
            elif tag == Tag.STOP:
                raise Stopped("signal")
            elif tag == Tag.JOINT_COMMAND:  # no episode runs: a late answer, or a bad message
                try:
                    self._jc_codec.decode(payload)
                except MessageError as e:
                    self.rejects.reject("joint_command", e)
        return 0

    # -- one episode -------------------------------------------------------------------------------
    def run_episode(self, req: EpisodeControl) -> EpisodeSummary:
        """Run the episode ``req`` asks for; publishes END and SUMMARY whatever happens."""
        clock = req.clock if req.clock != Clock.UNSET else self.cfg.clock
        self.episodes += 1
        counters = {"missed_deadlines": 0, "stale_messages": 0}
        aborted: str | None = None
        planner_steps = 0
        wall_s = 0.0
        rejected0 = self.rejects.total
        fell = False
        video: _Video | None = None
        self._overruns = 0
        self._t_publish, self._t_wait, self._t_physics = Timings(), Timings(), Timings()
        try:
            self.node.load(req.object_name or None)
            self.node.reset(start_pose(self.cfg.start, self.node.obj is not None, req.seed))
            schedule = self._begin(req, clock)
            if self.cfg.video is not None:
                try:
                    video = _Video(self.node, self._video_path(req.episode), self.cfg.video_fps)
                except Exception as e:  # no renderer or encoder here: run the episode without a video
                    self.log.error("no video: %s", e)
            n_steps = schedule.steps_for(req.duration_s) if req.duration_s > 0 else 2**62
            step = self._lockstep if clock == Clock.LOCKSTEP else self._realtime
            t0 = time.perf_counter()
            try:
                planner_steps, fell = step(schedule, n_steps, counters, video)
            finally:
                wall_s = time.perf_counter() - t0
        except _Abort as e:
            aborted = str(e)
            self.log.warning("episode %d aborted: %s", req.episode, aborted)
        except OpenHeartError as e:  # a bad object or configuration: report it, keep serving
            aborted = f"{type(e).__name__}: {e}"
            self.log.error("episode %d failed: %s", req.episode, e)
        finally:
            if video is not None:
                video.close()
        summary = episode_summary(
            self.node,
            seed=req.seed,
            clock=clock.name.lower(),
            wall_s=wall_s,
            planner_steps=planner_steps,
            fell=fell,
            rejected_messages=self.rejects.total - rejected0,
            aborted=aborted,
            extra={
                "sim_overruns": self._overruns,
                "sim_timing": {
                    "publish": self._t_publish.to_dict(),
                    "wait_joint_command": self._t_wait.to_dict(),
                    "physics": self._t_physics.to_dict(),
                },
                **self._peer_stats(),
                **({"video": str(video.path), "video_frames": video.frames} if video else {}),
            },
            **counters,
        )
        self.episode_message(
            EpisodeControl(EpisodeAction.END, req.episode, req.seed, sender=Role.SIM, stamp_s=self.node.time_s)
        )
        self._pub_summary(encode_summary(req.episode, summary.to_dict(), self.node.time_s))
        self.last_summary = summary
        self.log.info(
            "episode %d: %.2f s simulated in %.2f s (rtf %.2f)%s",
            req.episode,
            summary.sim_s,
            summary.wall_s,
            summary.rtf,
            f", aborted: {aborted}" if aborted else "",
        )
        return summary

    def _video_path(self, episode: int) -> Path:
        assert self.cfg.video is not None
        return (
            self.cfg.video if self.episodes == 1 else self.cfg.video.with_name(f"{self.cfg.video.stem}_{episode}.mp4")
        )

    def _begin(self, req: EpisodeControl, clock: Clock) -> Schedule:
        """BEGIN, then collect a READY from every required peer; the schedule they imply."""
        peers = set(self.cfg.peers)
        deadline = time.monotonic() + self.cfg.start_timeout_s
        while not self.peers.wait_for(peers, timeout_s=0.0):
            if time.monotonic() > deadline:
                raise _Abort(f"peers not up within {self.cfg.start_timeout_s} s: {sorted(peers - self.peers.alive())}")
            item = self._next(min(deadline, time.monotonic() + 0.2), set())  # a signal still stops us
            if item is not None and item[0] == Tag.EPISODE:
                msg = self.decode_episode(item[1])
                if msg is not None and msg.action == EpisodeAction.SHUTDOWN:
                    self._shutdown = True
                    raise _Abort("shutdown requested")
        self.log.info(
            "episode %d begins: %s, seed %d, %s, %.2f s",
            req.episode,
            req.object_name or "robot only",
            req.seed,
            clock.name.lower(),
            req.duration_s,
        )
        self.episode_message(
            EpisodeControl(
                EpisodeAction.BEGIN,
                req.episode,
                req.seed,
                req.object_name,
                req.duration_s,
                self.node.dt_s,
                Role.SIM,
                clock,
            )
        )
        periods: dict[str, float] = {}
        deadline = time.monotonic() + self.cfg.start_timeout_s
        while set(periods) < peers:
            item = self._next(deadline, peers)
            if item is None:
                raise _Abort(f"no READY from {sorted(peers - set(periods))} within {self.cfg.start_timeout_s} s")
            tag, payload = item
            if tag != Tag.EPISODE:
                continue
            msg = self.decode_episode(payload)
            if msg is not None and msg.action == EpisodeAction.READY and msg.episode == req.episode:
                name = {Role.CONTROLLER: "controller", Role.PLANNER: "planner"}.get(msg.sender)
                if name is not None:
                    periods[name] = msg.period_s
            elif msg is not None and msg.action == EpisodeAction.SHUTDOWN:
                self._shutdown = True
                raise _Abort("shutdown requested")
        control = periods.get("controller", self.node.dt_s)
        return Schedule.of(self.node.dt_s, control, periods.get("planner"))

    def _next(self, deadline: float, peers: set[str]) -> tuple[int, bytes] | None:
        """The next inbox item before ``deadline`` (None after); aborts on stop or a lost peer."""
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return None
            item = self.inbox.get(timeout_s=min(remaining, 0.5))
            if item is None:
                continue
            tag, payload = item
            if tag == Tag.STOP:
                self._shutdown = True
                raise _Abort(ABORTED_BY_SIGNAL)
            if tag == Tag.PEER:
                service, alive = self.handle_peer(payload)
                if not alive and service in peers:
                    if not self.inbox.stop_requested:
                        time.sleep(0.05)  # a Ctrl-C to the whole group may reach this process last
                    if self.inbox.stop_requested:  # the same signal stopped the peer: stop as asked
                        self._shutdown = True
                        raise _Abort(ABORTED_BY_SIGNAL)
                    raise _Abort(f"{service} went down")
                continue
            return item

    def _joint_command(self, k: int, deadline: float, counters: dict[str, int]) -> JointCommand | None:
        """The joint command answering state ``k``, or None at ``deadline``."""
        peers = set(self.cfg.peers)
        while True:
            item = self._next(deadline, peers)
            if item is None:
                return None
            tag, payload = item
            if tag == Tag.JOINT_COMMAND:
                try:
                    j = self._jc_codec.decode(payload)
                except MessageError as e:
                    self.rejects.reject("joint_command", e)
                    continue
                if j.seq == k:
                    return j
                counters["stale_messages"] += 1
            elif tag == Tag.EPISODE:
                msg = self.decode_episode(payload)
                if msg is not None and msg.action == EpisodeAction.SHUTDOWN:
                    self._shutdown = True
                    raise _Abort("shutdown requested")
                if msg is not None and msg.action == EpisodeAction.RESET:
                    self.log.warning("RESET for episode %d ignored: an episode is running", msg.episode)

    def _publish(self, schedule: Schedule) -> bool:
        """Perception (on its ticks) then state for the current step; True on a planner tick."""
        node = self.node
        k = node.k
        flags = 0
        if schedule.is_perception_tick(k):
            self._pub_perception(self._perc_codec.encode(node.perception()))
            flags |= STATE_PERCEPTION_FRESH
        tick = schedule.is_planner_tick(k)
        if tick:
            flags |= STATE_PLANNER_TICK
        msg = self._state_codec.encode(node.state(), flags)
        if tick:  # the planner first: its command is on the critical path of this step
            self._pub_planner_state(msg)
        self._pub_state(msg)
        return tick

    def _lockstep(
        self, schedule: Schedule, n_steps: int, counters: dict[str, int], video: _Video | None
    ) -> tuple[int, bool]:
        node, cs = self.node, schedule.control_steps
        ticks = 0
        clock = time.perf_counter
        while node.k < n_steps:
            k = node.k
            t0 = clock()
            ticks += self._publish(schedule)
            t1 = clock()
            j = self._joint_command(k, time.monotonic() + self.cfg.step_timeout_s, counters)
            if j is None:
                raise _Abort(f"no joint command for step {k} within {self.cfg.step_timeout_s} s")
            t2 = clock()
            node.advance(j, cs)
            t3 = clock()
            self._t_publish.add(t1 - t0)
            self._t_wait.add(t2 - t1)
            self._t_physics.add(t3 - t2)
            if video is not None:
                video.maybe_frame(k, node.k)
            if node.fell():
                return ticks, True
        return ticks, False

    def _realtime(
        self, schedule: Schedule, n_steps: int, counters: dict[str, int], video: _Video | None
    ) -> tuple[int, bool]:
        node, cs = self.node, schedule.control_steps
        period = schedule.control_dt_s
        # Step 0 waits as long as lockstep would (the controller warms up), then the clock starts.
        ticks = int(self._publish(schedule))
        held = self._joint_command(0, time.monotonic() + self.cfg.step_timeout_s, counters)
        if held is None:
            raise _Abort(f"no joint command for step 0 within {self.cfg.step_timeout_s} s")
        t0 = time.monotonic()
        i = 0
        while True:
            node.advance(held, cs)
            if video is not None:
                video.maybe_frame(node.k - cs, node.k)
            if node.fell():
                return ticks, True
            if node.k >= n_steps:
                return ticks, False
            i += 1
            tick_at = t0 + i * period
            now = time.monotonic()
            if now < tick_at:
                time.sleep(tick_at - now)
            elif now > tick_at + period:  # the simulator itself fell behind: re-anchor the clock
                self._overruns += 1
                t0 += math.floor((now - tick_at) / period) * period
            k = node.k
            ticks += self._publish(schedule)
            j = self._joint_command(k, t0 + (i + 1) * period, counters)
            if j is None:
                counters["missed_deadlines"] += 1
                j = held if held.seq + cs * 20 >= k else damping_command(node.state())
            held = j

    def _peer_stats(self) -> dict[str, Any]:
        """Each peer's counters (best effort: a peer that does not answer is left out)."""
        out: dict[str, Any] = {}
        for name in self.cfg.peers:
            try:
                replies = self.bus.query(self.keys.stats(name), timeout_s=1.0)
                if replies:
                    out[name] = json.loads(replies[0])
            except Exception as e:  # a stats query must never fail an episode
                self.log.debug("no stats from %s: %s", name, e)
        return out
