"""Vectorised environments across worker processes (one :class:`BatchEnv` per worker).

``num_workers = 0`` runs the batch in the calling process (tests, debugging).
Workers are started with ``spawn`` so no torch state is forked.
"""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Callable
from multiprocessing.connection import Connection

import numpy as np

from planner.articulated import Articulated
from planner.env import BatchEnv, Curriculum, EnvConfig


def _worker(conn: Connection, objects: list[Articulated], cfg: EnvConfig, num_envs: int, seed: int) -> None:
    import torch

    torch.set_num_threads(1)
    env = BatchEnv(objects, cfg, num_envs, seed)
    try:
        while True:
            cmd, arg = conn.recv()
            if cmd == "step":
                conn.send((env.step(arg), env.labels()))
            elif cmd == "reset":
                conn.send((env.reset(), env.labels()))
            elif cmd == "curriculum":
                env.set_curriculum(arg)
                conn.send(None)
            elif cmd == "desync":
                env.desync()
                conn.send(None)
            elif cmd == "close":
                break
    except (EOFError, KeyboardInterrupt):
        pass
    finally:
        conn.close()


class VecEnv:
    """``num_workers`` x ``envs_per_worker`` environments stepped in parallel."""

    def __init__(
        self, objects: list[Articulated], cfg: EnvConfig, envs_per_worker: int, num_workers: int, seed: int
    ) -> None:
        self.num_workers = num_workers
        self.envs_per_worker = envs_per_worker
        self.num_envs = envs_per_worker * max(num_workers, 1)
        self._local: BatchEnv | None = None
        #: With ``EnvConfig.teacher_labels``: the teacher's actions (num_envs, 10) for the
        #: observations the last :meth:`reset` or :meth:`step` returned, and their weights.
        self.labels: tuple[np.ndarray, np.ndarray] | None = None
        self._conns: list[Connection] = []
        self._procs: list[mp.process.BaseProcess] = []
        if num_workers == 0:
            self._local = BatchEnv(objects, cfg, envs_per_worker, seed)
            self.obs_dim = self._local.layout.dim
            return
        ctx = mp.get_context("spawn")
        for w in range(num_workers):
            a, b = ctx.Pipe()
            p = ctx.Process(target=_worker, args=(b, objects, cfg, envs_per_worker, seed + w + 1), daemon=True)
            p.start()
            b.close()
            self._conns.append(a)
            self._procs.append(p)
        from planner.observations import ObsLayout

        self.obs_dim = ObsLayout(cfg.safe.dim).dim

    def _call(self, cmd: str, args: list[object] | None = None) -> list:
        if self._local is not None:
            fn: dict[str, Callable[..., object]] = {"step": self._local.step, "reset": self._local.reset}
            if cmd == "curriculum":
                self._local.set_curriculum(args[0])  # type: ignore[index,arg-type]
                return [None]
            if cmd == "desync":
                self._local.desync()
                return [None]
            out = fn[cmd](*([] if args is None else [args[0]]))
            return [(out, self._local.labels())]
        for i, c in enumerate(self._conns):
            c.send((cmd, None if args is None else args[i]))
        return [c.recv() for c in self._conns]

    def _keep_labels(self, parts: list[tuple[np.ndarray, np.ndarray] | None]) -> None:
        kept = [p for p in parts if p is not None]
        if len(kept) < len(parts):
            self.labels = None
            return
        self.labels = (np.concatenate([p[0] for p in kept]), np.concatenate([p[1] for p in kept]))

    def reset(self) -> np.ndarray:
        res = self._call("reset")
        self._keep_labels([r[1] for r in res])
        return np.concatenate([r[0] for r in res])

    def set_curriculum(self, c: Curriculum) -> None:
        self._call("curriculum", [c] * max(self.num_workers, 1))

    def desync(self) -> None:
        self._call("desync", [None] * max(self.num_workers, 1))

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[dict]]:
        chunks = np.split(actions, max(self.num_workers, 1))
        both = self._call("step", list(chunks))
        self._keep_labels([b[1] for b in both])
        res = [b[0] for b in both]
        obs = np.concatenate([r[0] for r in res])
        rew = np.concatenate([r[1] for r in res])
        done = np.concatenate([r[2] for r in res])
        tout = np.concatenate([r[3] for r in res])
        eps = [e for r in res for e in r[4]]
        return obs, rew, done, tout, eps

    def close(self) -> None:
        for c in self._conns:
            try:
                c.send(("close", None))
            except (BrokenPipeError, OSError):
                pass
        for p in self._procs:
            p.join(timeout=5)
            if p.is_alive():
                p.terminate()
        self._conns, self._procs = [], []
