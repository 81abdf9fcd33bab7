"""planner.probe_alpha_track: the tracker read beside the committed planner, which it must not change."""

from __future__ import annotations

import numpy as np
import pytest

from openheart.evaluation import StepView, run_episode
from planner.alpha_track import JOINTS, joint_of_direction
from planner.articulated import list_objects
from planner.policy import DEFAULT_CHECKPOINT, LearnedPlanner
from planner.probe_alpha_track import Row, TrackerReadout, main, summarize


def test_each_opening_direction_names_its_joint() -> None:
    assert [JOINTS[joint_of_direction(d)] for d in ("left", "right", "up", "down", "out")] == list(JOINTS)


def test_the_readout_leaves_the_actor_as_it_is_and_reads_every_step() -> None:
    obj = list_objects("test")[0]
    plain = run_episode(obj, LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT), "ideal", seed=3, episode_s=0.3)
    readout = TrackerReadout(
        LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT), joint_of_direction(obj.opening_direction)
    )
    views: list[StepView] = []
    res = run_episode(obj, readout, "ideal", seed=3, episode_s=0.3, on_step=views.append)  # type: ignore[arg-type]
    assert res.err_entire == plain.err_entire  # the actor saw ArtIEst's own alpha
    assert len(views) == len(readout.tracked_w) == len(readout.identified_w) == len(readout.true_joint_w) == 15
    assert len(readout.joints) == 15 and readout.identifier.identified is None  # 0.3 s: nothing held
    assert [v.step for v in views] == list(range(15)) and {v.phase for v in views} <= {"before", "during", "after"}
    for v, tj in zip(views, readout.true_joint_w, strict=True):
        # The object is closed here: the tracker on its own joint is the true alpha.
        truth_w = v.base_rot @ v.truth_b
        np.testing.assert_allclose(tj / np.linalg.norm(tj), truth_w / np.linalg.norm(truth_w), atol=1e-4)
        assert v.open_fraction == pytest.approx(0.0, abs=1e-6)


def test_the_summary_splits_the_steps_by_phase_and_the_after_phase_by_opening() -> None:
    rows = [
        Row("before", 0.0, (0.2, 0.1, 0.1, 0.0), (False, False)),
        Row("during", 0.2, (0.4, 0.2, 0.15, 0.1), (False, True)),
        Row("after", 0.0, (0.3, 0.6, 0.5, 0.5), (True, True)),
        Row("after", 0.5, (0.9, 0.3, 0.25, 0.2), (False, True)),
    ]
    out = summarize(rows)
    assert out["steps"] == 4
    assert out["entire"]["artiest"] == pytest.approx(0.45)
    assert out["before"] == pytest.approx(
        {"share": 0.25, "artiest": 0.2, "tracker": 0.1, "tracker_identified": 0.1, "tracker_true_joint": 0.0}
    )
    assert out["after"]["share"] == 0.5 and out["after"]["tracker"] == pytest.approx(0.45)
    assert out["joint_right"]["entire"] == pytest.approx({"tracker": 0.25, "tracker_identified": 0.75})
    assert out["joint_right"]["before"] == {"tracker": 0.0, "tracker_identified": 0.0}
    assert out["joint_right"]["after"] == pytest.approx({"tracker": 0.5, "tracker_identified": 1.0})
    bins = out["after_by_open_fraction"]
    assert bins["[0, 0.05)"] == pytest.approx(
        {"share_of_after": 0.5, "artiest": 0.3, "tracker": 0.6, "tracker_identified": 0.5, "tracker_true_joint": 0.5}
    )
    assert bins["[0.05, 0.33)"]["share_of_after"] == 0.0 and bins["[0.05, 0.33)"]["artiest"] is None
    assert bins["[0.33, inf)"]["artiest"] == pytest.approx(0.9)


def test_the_cli_refuses_a_bad_count() -> None:
    with pytest.raises(SystemExit, match="at least 1"):
        main(["--episodes", "0"])
    with pytest.raises(SystemExit, match="identify-m"):
        main(["--identify-m", "-1"])
