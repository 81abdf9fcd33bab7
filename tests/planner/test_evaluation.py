"""An evaluation episode on the idealised tracker and the summary fields the CLI prints."""

from __future__ import annotations

from pathlib import Path

import pytest

from openheart.errors import ConfigError
from openheart.evaluation import (
    EpisodeResult,
    EvalConfig,
    RegraspCounter,
    by_extrapolation,
    evaluate,
    extrapolation_groups,
    fall_causes,
    paired_comparison,
    run_episode,
    summarize,
    wilson_interval,
)
from planner.articulated import list_objects, procedural_objects
from planner.config import TrainConfig
from planner.policy import LearnedPlanner
from planner.runner import build_model


def test_short_ideal_episode(tmp_path: Path) -> None:
    obj = procedural_objects("test", tmp_path)[0]
    cfg = TrainConfig()
    planner = LearnedPlanner(build_model(cfg), cfg)
    res = run_episode(obj, planner, "ideal", seed=0, episode_s=0.5)
    assert 0.0 <= res.open_fraction <= 1.0
    assert len(res.err_entire) == 25 and len(res.err_before) <= 25
    assert 0.0 <= res.final_open_fraction <= res.open_fraction and res.openings == int(res.success)
    out = summarize([res], "ideal", "test")
    for k in (
        "success_rate",
        "episodes",
        "mean_open_fraction",
        "open_at_end_rate",
        "artiest_err_before_rad",
        "artiest_err_during_rad",
        "artiest_err_entire_rad",
        "low_level",
    ):
        assert k in out
    assert out["episodes"] == 1 and out["low_level"] == "ideal"


def test_eval_cli_scripted_baseline(capsys) -> None:
    import json

    from openheart.cli import main

    rc = main(["eval", "--planner", "scripted", "--low-level", "ideal", "--split", "train", "--objects", "1",
               "--episodes", "1", "--json"])  # fmt: skip
    assert rc == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert out["planner"] == "scripted" and out["episodes"] == 1 and out["low_level"] == "ideal"
    assert out["artiest_err_entire_rad"] is None  # the scripted planner estimates nothing
    assert 0.0 <= out["success_rate"] <= 1.0


def test_eval_cli_teacher_reference(capsys) -> None:
    import json

    import pytest

    from openheart.cli import main

    rc = main(["eval", "--planner", "teacher", "--low-level", "ideal", "--split", "train", "--objects", "1",
               "--episodes", "1", "--json"])  # fmt: skip
    assert rc == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert out["planner"] == "teacher" and out["episodes"] == 1
    with pytest.raises(SystemExit):  # it has no checkpoint
        main(["eval", "--planner", "teacher", "--checkpoint", "x.pt", "--objects", "1", "--episodes", "1"])


def test_eval_cli_rejects_loose_trunk_on_the_legged_robot() -> None:
    import pytest

    from openheart.cli import main

    with pytest.raises(SystemExit, match="--low-level ideal only"):
        main(["eval", "--planner", "scripted", "--trunk-limits", "loose", "--objects", "1", "--episodes", "1"])


def test_regrasp_counts_onsets_after_a_long_enough_loss() -> None:
    c = RegraspCounter(gap_steps=3)
    seq = [0, 1, 1, 0, 1]  # first grasp, a 1-step flicker: no re-grasp
    seq += [0, 0, 0, 1]  # lost for 3 steps, touched again: one re-grasp
    seq += [0, 0, 0, 0, 0, 1, 1]  # another
    counts = [c.update(bool(x)) for x in seq]
    assert counts[4] == 0 and counts[8] == 1 and counts[-1] == 2
    assert RegraspCounter(3).update(True) == 0


def test_wilson_interval() -> None:
    lo, hi = wilson_interval(0, 10)
    assert lo == 0.0 and 0.25 < hi < 0.35  # 0/10: [0, 0.278]
    lo, hi = wilson_interval(11, 30)
    assert lo < 11 / 30 < hi and abs(lo - 0.219) < 0.005 and abs(hi - 0.545) < 0.005
    assert wilson_interval(0, 0) == (0.0, 1.0)


def test_parallel_evaluation_matches_one_process() -> None:
    from functools import partial

    from planner.scripted import ScriptedPlanner

    cfg = EvalConfig(split="train", episodes=2, objects=2, low_level="ideal", episode_s=1.0)
    make = partial(ScriptedPlanner, "handle")
    one, two = evaluate(cfg, make), evaluate(cfg, make, workers=2)
    strip = [{k: v for k, v in r.items() if k != "wall_s"} for r in one["per_episode"]]
    assert strip == [{k: v for k, v in r.items() if k != "wall_s"} for r in two["per_episode"]]
    assert len(strip) == 4 and [r["episode"] for r in strip] == [0, 1, 0, 1]
    directions = {o.name: o.opening_direction for o in list_objects("train")}
    assert all(r["direction"] == directions[r["object"]] for r in strip)
    assert sum(d["episodes"] for d in one["by_direction"].values()) == 4
    assert one["success_rate"] == two["success_rate"] and one["success_ci95"] == two["success_ci95"]


def test_fall_causes_group_the_contacts_before_a_fall() -> None:
    def ep(fell: bool, contacts: list[str]) -> EpisodeResult:
        return EpisodeResult(object="o", success=False, open_fraction=0.0, fell=fell, fall_contacts=contacts)

    results = [
        ep(True, ["left_finger_link>static:obj_face_low", "right_finger_link>static:obj_face_low", "wrist_link>floor"]),
        ep(True, ["upper_arm_link>moving:obj_panel", "FR_thigh>static:obj_plinth"]),
        ep(True, []),
        ep(False, ["left_finger_link>static:obj_face_low"]),  # no fall: not counted
    ]
    assert fall_causes(results) == {
        "arm>floor": 1,
        "arm>moving": 1,
        "body>static": 1,
        "gripper>static": 1,
        "none": 1,
    }


def test_by_direction_splits_the_episodes_by_opening_direction() -> None:
    from openheart.evaluation import by_direction, summarize

    def ep(direction: str, success: bool, opened: float, fell: bool = False) -> EpisodeResult:
        return EpisodeResult(object=direction, success=success, open_fraction=opened, fell=fell, direction=direction)

    results = [ep("left", True, 0.5), ep("left", False, 0.1, fell=True), ep("out", False, 0.0), ep("left", True, 0.9)]
    got = by_direction(results)
    assert list(got) == ["left", "out"]
    assert got["left"] == {
        "episodes": 3,
        "success_rate": 2 / 3,
        "mean_open_fraction": 0.5,
        "open_at_end_rate": 0.0,
        "falls": 1,
    }
    assert got["out"] == {
        "episodes": 1,
        "success_rate": 0.0,
        "mean_open_fraction": 0.0,
        "open_at_end_rate": 0.0,
        "falls": 0,
    }
    assert summarize(results, "ideal", "train")["by_direction"] == got


def test_the_opening_counter_counts_a_part_opened_again_only_after_it_shut() -> None:
    from openheart.evaluation import OpeningCounter

    c = OpeningCounter()
    # opens past a third, sags to 0.1 (not shut) and rises again: one opening; shuts, opens: two
    trace = [0.0, 0.2, 0.34, 0.5, 0.1, 0.4, 0.06, 0.049, 0.2, 0.33, 0.9, 0.0]
    assert [c.update(x) for x in trace] == [0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0]


def test_the_report_says_whether_the_part_is_still_open_at_the_end() -> None:
    from openheart.evaluation import open_at_end

    def ep(opened: float, final: float, openings: int) -> EpisodeResult:
        return EpisodeResult(
            object="o", success=opened >= 0.33, open_fraction=opened, final_open_fraction=final, openings=openings
        )

    results = [ep(0.9, 0.8, 1), ep(0.6, 0.0, 3), ep(0.5, 0.2, 2), ep(0.1, 0.1, 0)]
    assert open_at_end(results) == pytest.approx(
        {"open_at_end_rate": 0.25, "mean_final_open_fraction": 0.275, "reopened_episodes": 2, "mean_openings": 2.0}
    )
    out = summarize(results, "ideal", "test")
    assert out["open_at_end_rate"] == 0.25 and out["reopened_episodes"] == 2
    assert out["by_direction"][""]["open_at_end_rate"] == 0.25
    assert open_at_end([]) == {
        "open_at_end_rate": 0.0,
        "mean_final_open_fraction": 0.0,
        "reopened_episodes": 0,
        "mean_openings": None,
    }


def test_push_summary_counts_falls_after_a_push() -> None:
    from openheart.evaluation import push_summary

    def ep(fell: bool, peak: float, before: float | None) -> EpisodeResult:
        return EpisodeResult(
            object="o",
            success=False,
            open_fraction=0.0,
            fell=fell,
            push_excess_max=peak,
            push_excess_before_fall=before,
        )

    results = [ep(True, 3.0, 2.5), ep(True, 2.0, 0.4), ep(False, 1.5, None), ep(False, 0.5, None)]
    assert push_summary(results) == {"falls_after_push": 1, "pushed_episodes": 3, "pushed_without_fall": 1}
    assert push_summary([EpisodeResult(object="o", success=False, open_fraction=0.0)]) == {}


def test_robot_contact_wrench_has_the_right_sign_and_lever() -> None:
    """A 2 kg 'robot' resting on a table by its gripper, 0.2 m in front of the trunk: the table
    pushes it up by its weight, and about the floor point below the trunk that force pitches it
    backwards (M_y = -0.2 m x F_z)."""
    import mujoco
    import numpy as np

    from openheart.evaluation import _RobotContacts

    xml = """<mujoco><worldbody>
      <geom name="floor" type="plane" size="2 2 .1"/>
      <geom name="table" type="box" pos="0.2 0 0.05" size="0.1 0.1 0.05"/>
      <body name="robot_root" pos="0 0 0.3">
        <joint name="lift" type="slide" axis="0 0 1"/>
        <body name="base"><geom type="box" size="0.05 0.05 0.05" mass="1" contype="0" conaffinity="0"/>
          <body name="gripper_link" pos="0.2 0 -0.17"><geom type="sphere" size="0.03" mass="1"/></body>
        </body>
      </body></worldbody></mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    for _ in range(2000):
        mujoco.mj_step(model, data)
    rc = _RobotContacts(model, feet=np.array([], dtype=int), moving=np.zeros(model.ngeom, dtype=bool))
    force, moment = rc.update(data)
    assert abs(force[2] - 2 * 9.81) < 0.5
    assert abs(force[0]) < 1e-6 and abs(force[1]) < 1e-6
    assert abs(moment[1] + 0.2 * force[2]) < 0.05
    assert any(k.startswith("gripper_link>static:table") for k in rc.since(0.0))


def test_a_subsample_repeats_the_full_runs_episodes_of_its_objects() -> None:
    from functools import partial

    from openheart.evaluation import episode_seed
    from planner.scripted import ScriptedPlanner

    names = [o.name for o in list_objects("train")]
    cfg = EvalConfig(split="train", episodes=1, objects=2, low_level="ideal", episode_s=0.5)
    out = evaluate(cfg, partial(ScriptedPlanner, "handle"))
    for r in out["per_episode"]:
        # Seeded by the object's place in the whole split, not in the subsample.
        assert r["seed"] == episode_seed(cfg.seed, names.index(r["object"]), r["episode"])
    assert any(names.index(r["object"]) > 1 for r in out["per_episode"])


def test_only_keeps_the_objects_whose_name_matches_and_refuses_a_text_none_matches() -> None:
    from openheart.evaluation import _objects

    names = [o.name for o in list_objects("test")]
    got = [o.name for _, o in _objects(EvalConfig(split="test", only=("right_knob", "test_13_")))]
    assert got == [n for n in names if "right_knob" in n or "test_13_" in n] and len(got) == 3
    # Each keeps its index in the whole split, so its episodes are the full run's.
    assert [i for i, _ in _objects(EvalConfig(split="test", only=("right_knob",)))] == [
        names.index(n) for n in got if "right_knob" in n
    ]
    with pytest.raises(ConfigError, match="no test object's name contains it"):
        _objects(EvalConfig(split="test", only=("knob", "sofa")))


def test_results_record_versions_and_machine() -> None:
    from functools import partial

    from planner.scripted import ScriptedPlanner

    cfg = EvalConfig(split="train", episodes=1, objects=1, low_level="ideal", episode_s=0.2)
    out = evaluate(cfg, partial(ScriptedPlanner, "handle"))
    import mujoco

    assert out["versions"]["mujoco"] == mujoco.__version__
    assert out["machine"]["cpus"] >= 1 and out["machine"]["cpu"]


def _report(successes: dict[tuple[str, int], bool], seed: int = 0) -> dict:
    rows = [
        {"object": o, "direction": o.split("_")[0], "episode": e, "seed": seed + e, "success": ok}
        for (o, e), ok in successes.items()
    ]
    return {"per_episode": rows}


def test_paired_comparison_counts_gains_losses_and_mcnemar_by_hand() -> None:
    a = _report({("left_a", 0): False, ("left_a", 1): False, ("left_a", 2): True, ("up_b", 0): True, ("up_b", 1): True})
    b = _report({("left_a", 0): True, ("left_a", 1): True, ("left_a", 2): True, ("up_b", 0): False, ("up_b", 9): True})
    out = paired_comparison(a, b)
    # Four shared episodes; B gains two on left_a and loses one on up_b.
    assert out["pairs"] == 4 and out["only_in_a"] == 1 and out["only_in_b"] == 1
    assert (out["gained"], out["lost"]) == (2, 1)
    assert out["success_a"] == pytest.approx(2 / 4) and out["success_b"] == pytest.approx(3 / 4)
    # McNemar exact: 3 discordant pairs split 2:1 -> P(X <= 1 or X >= 2 | n=3, p=1/2) = 1.
    assert out["mcnemar_p"] == pytest.approx(1.0)
    left = out["by_direction"]["left"]
    assert (left["pairs"], left["gained"], left["lost"]) == (3, 2, 0)
    assert left["mcnemar_p"] == pytest.approx(0.5)  # 2:0 -> 2 * (1/2)^2


def test_paired_comparison_refuses_reports_it_cannot_pair() -> None:
    a = _report({("left_a", 0): True})
    with pytest.raises(ConfigError, match="per_episode"):
        paired_comparison(a, {"success_rate": 0.5})
    with pytest.raises(ConfigError, match="lacks"):
        paired_comparison(a, {"per_episode": [{"object": "left_a", "episode": 0}]})
    with pytest.raises(ConfigError, match="lacks"):
        paired_comparison({"per_episode": ["not a record"]}, a)
    with pytest.raises(ConfigError, match="same --seed"):
        paired_comparison(a, _report({("left_a", 0): True}, seed=7))


def test_by_extrapolation_splits_in_range_from_extrapolating_objects() -> None:
    def res(name: str, ok: bool, fell: bool = False) -> EpisodeResult:
        return EpisodeResult(object=name, success=ok, open_fraction=0.5 if ok else 0.0, fell=fell)

    ood = {"a": (), "b": ("size",), "c": ("size", "handle")}
    out = by_extrapolation([res("a", True), res("a", False), res("b", True), res("c", False, fell=True)], ood)
    assert list(out) == ["in_range", "extrapolating", "size", "handle"]
    assert out["in_range"] == {
        "episodes": 2,
        "success_rate": 0.5,
        "mean_open_fraction": 0.25,
        "open_at_end_rate": 0.0,
        "falls": 0,
    }
    assert out["extrapolating"]["episodes"] == 2 and out["extrapolating"]["falls"] == 1
    assert out["size"]["success_rate"] == 0.5 and out["handle"]["success_rate"] == 0.0
    # An object the map does not know counts as in range (the training split, user objects).
    assert by_extrapolation([res("zz", True)], ood)["in_range"]["episodes"] == 1


def test_the_stored_test_split_extrapolates_three_objects_in_four() -> None:
    ood = extrapolation_groups()
    test = [n for n in ood if n.startswith("test_")]
    assert len(test) == 30
    assert sum(bool(ood[n]) for n in test) == 21  # assets/generate.py: a quarter stays in range, by chance
    assert not any(ood[n] for n in ood if n.startswith("train_"))


def test_paired_comparison_by_extrapolation() -> None:
    a = _report({("left_a", 0): False, ("left_a", 1): True, ("up_b", 0): False})
    b = _report({("left_a", 0): True, ("left_a", 1): True, ("up_b", 0): True})
    out = paired_comparison(a, b, ood={"left_a": (), "up_b": ("placement",)})
    ext = out["by_extrapolation"]
    assert list(ext) == ["in_range", "extrapolating", "placement"]
    assert (ext["in_range"]["pairs"], ext["in_range"]["gained"]) == (2, 1)
    assert (ext["placement"]["pairs"], ext["placement"]["gained"], ext["placement"]["lost"]) == (1, 1, 0)
    # The records' own "extrapolates" field wins over the map; without either there is no split.
    for r in a["per_episode"]:
        r["extrapolates"] = ["size"]
    assert list(paired_comparison(a, b, ood={"left_a": ()})["by_extrapolation"]) == ["extrapolating", "size"]
    assert "by_extrapolation" not in paired_comparison(_report({("x", 0): True}), _report({("x", 0): False}))


def test_a_test_split_report_names_what_each_object_extrapolates() -> None:
    from functools import partial

    from planner.scripted import ScriptedPlanner

    ood = extrapolation_groups()
    cfg = EvalConfig(split="test", episodes=1, objects=4, low_level="ideal", episode_s=0.2)
    out = evaluate(cfg, partial(ScriptedPlanner, "handle"))
    for r in out["per_episode"]:
        assert r["extrapolates"] == list(ood[r["object"]])
    n_in = sum(not r["extrapolates"] for r in out["per_episode"])
    assert out["by_extrapolation"].get("in_range", {"episodes": 0})["episodes"] == n_in
    if n_in < 4:
        assert out["by_extrapolation"]["extrapolating"]["episodes"] == 4 - n_in
