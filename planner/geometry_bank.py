"""Closed-object observations for fitting and probing ArtIEst's exteroceptive estimator.

A *geometry bank* is a set of objects drawn by the object generator from the **training**
ranges (seeds 20000+k, never the test set's). Its episode-start observations (closed object,
robot from the paper's start distribution) carry the GT opening direction, so they can train
or probe the exteroceptive estimator on far more geometry than the 45 training objects.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import torch

from planner.networks import PlannerModel

if TYPE_CHECKING:
    from openheart.objects_format import ObjectAnnotation
    from planner.articulated import Articulated


def _draws(n: int, seed0: int) -> Iterator[tuple[str, str, ObjectAnnotation]]:
    """(name, MJCF text, annotation) of ``n`` generated objects, cycling over the 15
    (articulation, handle) types, drawn from the training ranges (seeds ``seed0 + k``)."""
    from assets.build import build
    from assets.sampling import cycled_type, sample_object

    got, k = 0, 0
    while got < n:
        joint_type, direction, handle = cycled_type(k)
        name = f"bank_{k}"
        try:
            xml, ann = build(sample_object(name, "train", seed0 + k, joint_type, direction, handle))
        except RuntimeError:
            k += 1
            continue  # no valid draw for this seed
        yield name, xml, ann
        got += 1
        k += 1


def bank_geometry(n: int, seed0: int = 20000) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """(handle corners, panel corners, alpha) of ``n`` generated objects (:func:`_draws`)."""
    return [(a.handle_corners_world, a.panel_corners_world, a.alpha_world) for _, _, a in _draws(n, seed0)]


def bank_objects(n: int, folder: Path, seed0: int = 20000) -> list[Articulated]:
    """The same ``n`` generated objects as :func:`bank_geometry`, as simulated objects: their
    models and annotations are written to ``folder`` (which must exist) and loaded back through
    the object catalogue's checks, so an environment can open them."""
    from assets.generate import write_json
    from openheart.objects import load_object
    from openheart.objects_format import annotation_to_dict
    from planner.articulated import from_catalogue

    out = []
    for name, xml, ann in _draws(n, seed0):
        (folder / f"{name}.xml").write_text(xml, encoding="utf-8")
        write_json(folder / f"{name}.json", annotation_to_dict(ann, f"{name}.xml"))
        out.append(from_catalogue(load_object(folder / f"{name}.json")))
    return out


def bank_observations(cfg: Any, geometry: list, per_object: int, seed: int) -> torch.Tensor:
    """Episode-start observations of each bank object from ``per_object`` random starts."""
    from controllers.ideal import IdealTracker
    from planner.env import sample_start
    from planner.features import FeatureBuilder

    tracker = IdealTracker(None, cfg.env.ideal)
    fb = FeatureBuilder(cfg.env.safe)
    rng = np.random.default_rng(seed)
    rows = []
    for handle, panel, alpha in geometry:
        for _ in range(per_object):
            xy, yaw = sample_start(cfg.env, rng, float(rng.uniform(0.0, 1.0)))
            tracker.reset(xy, yaw, rng)
            state = tracker.robot_state()
            pos, _ = tracker.base_pose()
            fb.reset(state, handle, panel, rng)
            c, s = np.cos(yaw), np.sin(yaw)
            rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
            priv = {
                "alpha_gt": rot.T @ alpha,
                "opening_mask": np.zeros(1),
                "contact": np.zeros(1),
                "privileged": np.zeros(9),
            }
            rows.append(fb.observe(state, pos, state.base_quat_xyzw, priv)[0])
    return torch.tensor(np.array(rows), dtype=torch.float32)


def split_observations(cfg: Any, split: str, per_object: int, seed: int) -> torch.Tensor:
    """Episode-start observations of every object of ``split`` from ``per_object`` random starts."""
    from planner.articulated import list_objects
    from planner.env import OpeningEnv

    objs = list_objects(split)
    env = OpeningEnv(objs, cfg.env, seed=seed)
    rows = []
    for k in range(len(objs)):
        for _ in range(per_object):
            env.start_scale = float(env.rng.uniform(0.0, 1.0))
            rows.append(env.reset(k))
    return torch.tensor(np.array(rows), dtype=torch.float32)


def ext_inputs(model: PlannerModel, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(exteroceptive estimator input, GT alpha) of flat observations ``obs``.

    The input is the one :meth:`PlannerModel.features` gives the estimator (SAFE handle ++
    panel, robot orientation and, in the base frame, the EE pose).
    """
    g = model.groups(obs)
    ext_in, _ = model.artiest_inputs(g, torch.zeros(len(obs), model.cfg.latent_dim))
    return ext_in, obs[:, model.layout.slices()["alpha_gt"]]
