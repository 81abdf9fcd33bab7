"""DAgger kickstart: the command <-> action map, the recording planner, the actor fit."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from openheart.contracts import DEFAULT_EE_POS_M, Command
from openheart.errors import ConfigError
from openheart.rotations import rotvec_to_quat
from planner.imitation import DaggerPlanner, Round, fit_actor
from planner.observations import action_to_command, command_to_action
from planner.policy import LearnedPlanner


def test_command_to_action_inverts_action_to_command():
    a = np.array([0.2, -0.5, 0.9, 0.3, -0.7, 0.1, 0.5, -0.4, 0.8, 1.0])
    back, clipped = command_to_action(action_to_command(a))
    assert not clipped
    np.testing.assert_allclose(back, a, atol=1e-9)


def test_command_to_action_by_hand_and_clip():
    # EE 0.35 m ahead of nominal is +1 on x; vx 0.4 m/s is 0.5 of 0.8; yaw 0.8 rad about z is 1.0 of 0.8.
    p = np.array(DEFAULT_EE_POS_M) + np.array([0.35, 0.0, -0.07])
    c = Command(p, rotvec_to_quat(np.array([0.0, 0.0, 0.8])), np.array([0.4, 0.0, -0.25]), False)
    a, clipped = command_to_action(c)
    np.testing.assert_allclose(a, [1.0, 0.0, -0.2, 0.0, 0.0, 1.0, 0.5, 0.0, -0.25, -1.0], atol=1e-9)
    assert not clipped
    far = Command(np.array(DEFAULT_EE_POS_M) + np.array([0.7, 0.0, 0.0]), c.ee_quat_xyzw, c.base_vel, True)
    a, clipped = command_to_action(far)
    assert clipped and a[0] == 1.0 and a[9] == 1.0


def test_round_parse():
    assert Round.parse("qp:0.5:2") == Round("qp", 0.5, 2)
    for bad in ("qp:0.5", "sim:0.5:2", "ideal:1.5:2", "ideal:0.5:0", "ideal:x:2"):
        with pytest.raises(ConfigError):
            Round.parse(bad)
    assert Round.parse_many("ideal:0.1:1x3") == [Round("ideal", 0.1, 1)] * 3
    assert Round.parse_many("qp:1:2") == [Round("qp", 1.0, 2)]
    with pytest.raises(ConfigError, match="3 rounds"):
        Round.parse("ideal:0.1:1x3")
    for bad in ("ideal:0.1:1x0", "ideal:0.1:1xz", "ideal:0.1x2"):
        with pytest.raises(ConfigError):
            Round.parse_many(bad)


def test_fit_actor_caps_steps_and_anneals_to_zero():
    torch.manual_seed(0)
    x, y = torch.randn(1000, 4), torch.randn(1000, 2)
    actor = torch.nn.Linear(4, 2)
    # 950 training samples in batches of 100: 10 steps an epoch, 50 over 5 epochs, capped at 23.
    out = fit_actor(actor, x, y, epochs=5, lr=1e-3, seed=0, batch=100)
    assert out["fit_steps"] == 50 and out["lr_end"] == 1e-3
    out = fit_actor(actor, x, y, epochs=5, lr=1e-3, seed=0, batch=100, max_steps=23, cosine=True)
    assert out["fit_steps"] == 23 and out["lr_end"] == pytest.approx(0.0, abs=1e-12)


@pytest.fixture
def adam_rates(monkeypatch: pytest.MonkeyPatch) -> list[float]:
    """The learning rate of every Adam step taken while the test runs, in order."""
    rates: list[float] = []
    step = torch.optim.Adam.step

    def spy(self, *args, **kwargs):
        rates.append(self.param_groups[0]["lr"])
        return step(self, *args, **kwargs)

    monkeypatch.setattr(torch.optim.Adam, "step", spy)
    return rates


def test_fit_actor_warms_up_linearly_then_anneals(adam_rates):
    torch.manual_seed(0)
    x, y = torch.randn(1000, 4), torch.randn(1000, 2)
    actor = torch.nn.Linear(4, 2)
    # 50 steps, the first 10 (20 %) ramping up: 1/10, 2/10, ... of the rate, then the cosine.
    out = fit_actor(actor, x, y, epochs=5, lr=1e-2, seed=0, batch=100, cosine=True, warmup=0.2)
    assert out["fit_steps"] == 50 and len(adam_rates) == 50
    assert adam_rates[:3] == pytest.approx([1e-3, 2e-3, 3e-3]) and adam_rates[9] == pytest.approx(1e-2)
    assert adam_rates[10] == pytest.approx(1e-2) and adam_rates[30] == pytest.approx(0.5e-2)  # half-way down the cosine
    assert out["lr_end"] == pytest.approx(0.0, abs=1e-12)
    out = fit_actor(actor, x, y, epochs=5, lr=1e-2, seed=0, batch=100, warmup=0.2)  # no cosine: holds the rate
    assert out["lr_end"] == pytest.approx(1e-2)
    with pytest.raises(ConfigError, match="warmup"):
        fit_actor(actor, x, y, epochs=1, lr=1e-2, seed=0, batch=100, warmup=1.0)


def test_run_stops_at_the_wall_clock_budget(tmp_path):
    from planner.imitation import run
    from planner.policy import DEFAULT_CHECKPOINT

    rep = run(
        Path(DEFAULT_CHECKPOINT), tmp_path / "dagger", [Round("ideal", 0.1, 1)] * 3, max_wall_s=0.0, fresh_objects=4
    )
    assert rep["rounds"] == [] and rep["rounds_skipped"] == 3 and rep["fresh_objects"] == 4
    assert (tmp_path / "dagger" / "round_0" / "student.pt").is_file()
    with pytest.raises(ConfigError, match="fresh objects"):  # refused before any work
        run(Path(DEFAULT_CHECKPOINT), tmp_path / "bad", [Round("ideal", 0.1, 1)], fresh_objects=501)
    assert not (tmp_path / "bad").exists()


def test_fit_actor_learns_a_linear_map():
    torch.manual_seed(0)
    x = torch.randn(4000, 8)
    w = torch.randn(8, 3)
    y = torch.tanh(x @ w * 0.3)
    actor = torch.nn.Sequential(torch.nn.Linear(8, 64), torch.nn.ELU(), torch.nn.Linear(64, 3))
    with torch.no_grad():
        before = float(torch.nn.functional.mse_loss(actor(x), y))
    out = fit_actor(actor, x, y, epochs=40, lr=3e-3, seed=0, batch=256)
    assert out["loss_val"] < 0.1 * before
    assert out["loss_val"] < 0.01


def test_dagger_planner_records_scripted_labels_on_the_tracker():
    from openheart.evaluation import run_episode
    from planner.articulated import list_objects

    obj = list_objects("train")[0]
    p = DaggerPlanner(LearnedPlanner.from_checkpoint(), beta=1.0)
    run_episode(obj, p, "ideal", seed=3, episode_s=1.0)
    assert p.expert_drives
    x, y = np.stack(p.inputs), np.stack(p.labels)
    assert x.shape == (50, p.student.model.actor_dim) and y.shape == (50, 10)
    assert np.all(np.abs(y) <= 1.0)
    # The scripted planner walks first: gripper open, EE at its nominal pose, the base moving.
    assert np.all(y[:, 9] == -1.0)
    np.testing.assert_allclose(y[:, 0:6], 0.0, atol=1e-9)
    assert np.abs(y[:, 6:9]).max() > 0.1
    # The actor's features were fed the scripted action, which it then sees as its previous one.
    np.testing.assert_allclose(p.student.features.prev_action, y[-1], atol=1e-6)

    with pytest.raises(ConfigError):
        DaggerPlanner(p.student, beta=1.5)


def test_fit_actor_weights_samples():
    # One input, two conflicting labels: the weighted MSE is least at the weighted mean,
    # (3 * 1 + 1 * -1) / 4 = 0.5.
    torch.manual_seed(0)
    actor = torch.nn.Linear(1, 1)
    x = torch.ones(400, 1)
    y = torch.cat([torch.ones(200, 1), -torch.ones(200, 1)])
    w = torch.cat([torch.full((200,), 3.0), torch.ones(200)])
    fit_actor(actor, x, y, epochs=300, lr=1e-2, seed=0, batch=400, weights=w)
    assert float(actor(torch.ones(1, 1))) == pytest.approx(0.5, abs=0.02)


def test_fresh_objects_are_new_training_range_draws_and_reproduce(tmp_path):
    import json

    from assets.sampling import HANDLE_Z_TRAIN
    from openheart.objects import list_objects as stored
    from openheart.objects_format import ARTICULATION_TYPES, HANDLE_TYPES
    from planner.imitation import FRESH_SEED0, draw_fresh_objects, load_objects

    paths = draw_fresh_objects(16, 1, tmp_path / "a")
    assert len(paths) == 16 and all(p.is_file() and p.with_suffix(".xml").is_file() for p in paths)
    objs = load_objects("train", tuple(str(p) for p in paths))
    n_train = len(stored("train"))
    fresh = objs[n_train:]
    assert len(objs) == n_train + 16
    # The types cycle as the geometry bank's do: 5 articulation types, then the next handle type.
    for k, o in enumerate(fresh):
        joint_type, direction = ARTICULATION_TYPES[k % 5]
        assert o.joint_type == joint_type and o.opening_direction == direction
        assert o.handle_type == HANDLE_TYPES[(k // 5) % 3]
        # Training ranges: the handle height lies in the training band.
        z = o.handle_corners_world[:, 2].mean()
        assert HANDLE_Z_TRAIN[0] - 1e-6 <= z <= HANDLE_Z_TRAIN[1] + 1e-6
    # No stored object's seed is reused, and the same round draws the same files again.
    assert FRESH_SEED0 > max(i.seed for i in stored())
    again = draw_fresh_objects(16, 1, tmp_path / "b")
    assert [p.read_text() for p in paths] == [p.read_text() for p in again]
    other = draw_fresh_objects(16, 2, tmp_path / "c")
    first = json.loads(paths[0].read_text())["handle"]
    assert first != json.loads(other[0].read_text())["handle"]
    with pytest.raises(ConfigError):
        draw_fresh_objects(-1, 1, tmp_path / "d")


def test_dagger_workers_run_episodes_on_fresh_objects(tmp_path):
    from planner import imitation
    from planner.policy import DEFAULT_CHECKPOINT

    paths = imitation.draw_fresh_objects(1, 3, tmp_path)
    c = imitation.Collection("feedback", grasp_weight=5.0, pull_weight=3.0, extra=(str(paths[0]),))
    imitation._init(str(DEFAULT_CHECKPOINT), 1.0, "train", c)
    objs = imitation._w["objs"]
    assert objs[-1].name == paths[0].stem
    d = imitation._episode((len(objs) - 1, 11, "ideal"))
    assert d.object == paths[0].stem and d.expert_drives
    assert d.inputs.shape[0] == d.labels.shape[0] == 750
    # The feedback teacher grasps and pulls on every fresh object, so some labels carry the
    # grasp weight and some the pull weight; a pull label keeps the gripper closed.
    assert set(np.unique(d.weights)) == {1.0, 3.0, 5.0}
    assert np.all(d.labels[d.weights == 3.0, 9] == 1.0)


def test_fit_round_undoes_a_fit_that_ends_worse():
    from planner.imitation import fit_round, pool_loss

    torch.manual_seed(0)
    x = torch.randn(512, 3)
    y = x @ torch.tensor([[1.0], [-2.0], [0.5]])
    w = torch.ones(512)
    actor = torch.nn.Linear(3, 1)
    start = pool_loss(actor, x, y, w)
    good = fit_round(actor, x, y, w, True, epochs=40, lr=1e-2, seed=0, batch=64)
    assert not good["fit_rejected"] and good["pool_loss_before"] == pytest.approx(start)
    assert good["pool_loss_after"] < 0.01 * start
    kept = {k: v.clone() for k, v in actor.state_dict().items()}
    # A rate far too high throws the fit off: it is undone and the actor keeps its weights.
    bad = fit_round(actor, x, y, w, True, epochs=2, lr=1e4, seed=0, batch=64)
    assert bad["fit_rejected"] and bad["pool_loss_after"] > bad["pool_loss_before"]
    for k, v in actor.state_dict().items():
        assert torch.equal(v, kept[k])
    # Without the guard the same fit stands.
    plain = fit_round(actor, x, y, w, False, epochs=2, lr=1e4, seed=0, batch=64)
    assert "fit_rejected" not in plain and pool_loss(actor, x, y, w) > 100 * good["pool_loss_after"]


def test_fit_actor_keeps_a_given_optimizer_and_resets_its_rate(adam_rates):
    torch.manual_seed(0)
    x, y = torch.randn(1000, 4), torch.randn(1000, 2)
    actor = torch.nn.Linear(4, 2)
    opt = torch.optim.Adam(actor.parameters(), lr=1e-2)
    fit_actor(actor, x, y, epochs=1, lr=1e-2, seed=0, batch=100, cosine=True, optimizer=opt)
    assert opt.param_groups[0]["lr"] == pytest.approx(0.0, abs=1e-12)
    assert [int(s["step"]) for s in opt.state.values()] == [10, 10]  # 950 training samples, batches of 100
    # The second fit goes on with the same moments (20 steps in all) from the full rate again.
    fit_actor(actor, x, y, epochs=1, lr=5e-3, seed=1, batch=100, cosine=True, optimizer=opt)
    assert len(adam_rates) == 20 and adam_rates[0] == pytest.approx(1e-2)
    assert adam_rates[10] == pytest.approx(5e-3) and adam_rates[15] == pytest.approx(2.5e-3)
    assert [int(s["step"]) for s in opt.state.values()] == [20, 20]


def test_fit_round_undoes_the_optimizer_with_the_weights():
    from planner.imitation import fit_round

    torch.manual_seed(0)
    x = torch.randn(512, 3)
    y = x @ torch.tensor([[1.0], [-2.0], [0.5]])
    w = torch.ones(512)
    actor = torch.nn.Linear(3, 1)
    opt = torch.optim.Adam(actor.parameters(), lr=1e-2)
    fit_round(actor, x, y, w, True, epochs=5, lr=1e-2, seed=0, batch=64, optimizer=opt)
    moments = {k: {n: t.clone() for n, t in s.items()} for k, s in opt.state.items()}
    bad = fit_round(actor, x, y, w, True, epochs=2, lr=1e4, seed=0, batch=64, optimizer=opt)
    assert bad["fit_rejected"]
    for p, s in opt.state.items():
        for n, t in s.items():
            assert torch.equal(t, moments[p][n])


def _stopped_run(tmp_path: Path) -> tuple[Path, dict]:
    """A run directory as ``planner.imitation --save-data`` leaves it after one round."""
    from planner.imitation import save_student
    from planner.policy import DEFAULT_CHECKPOINT

    out = tmp_path / "dagger"
    student = LearnedPlanner.from_checkpoint(DEFAULT_CHECKPOINT)
    cfg = Path(DEFAULT_CHECKPOINT).parent / "config.json"
    save_student(student.model, cfg, out / "round_0" / "student.pt")
    save_student(student.model, cfg, out / "round_1" / "student.pt")
    n, d = 40, student.model.actor_dim
    np.savez(out / "round_1" / "data.npz", inputs=np.ones((n, d), np.float32), labels=np.zeros((n, 10), np.float32),
             weights=np.ones(n, np.float32))  # fmt: skip
    report = {
        "init": str(DEFAULT_CHECKPOINT),
        "seed": 0,
        "teacher": "scripted",
        "epochs": 30,
        "lr": 1e-3,
        "batch": 2048,
        "grasp_weight": 1.0,
        "max_fit_steps": None,
        "cosine": False,
        "max_wall_s": None,
        "fresh_objects": 0,
        "rounds": [{"round": 1, "low_level": "ideal", "beta": 0.5, "wall_s": 120.0}],
    }  # fmt: skip  (made before pull_weight, reject_worse_fits, keep_optimizer and teacher_set existed)
    (out / "dagger.json").write_text(json.dumps(report))
    return out, report


def test_resume_goes_on_from_the_stopped_round(tmp_path):
    from planner.imitation import run
    from planner.policy import DEFAULT_CHECKPOINT

    out, _ = _stopped_run(tmp_path)
    rounds = [Round("ideal", 0.5, 1), Round("ideal", 0.1, 1), Round("ideal", 0.1, 1)]
    # The budget is spent: the clock counts on from the stopped run's 120 s, so no round starts,
    # yet the pool and the student were read back and the report keeps round 1.
    rep = run(Path(DEFAULT_CHECKPOINT), out, rounds, max_wall_s=200.0, resume=True)
    assert [r["round"] for r in rep["rounds"]] == [1] and rep["rounds_skipped"] == 2
    assert rep["resumed_after_round"] == [1] and rep["wall_s"] >= 120.0
    assert json.loads((out / "dagger.json").read_text())["resumed_after_round"] == [1]


def test_resume_refuses_what_it_cannot_go_on_with(tmp_path):
    from planner.imitation import run
    from planner.policy import DEFAULT_CHECKPOINT

    ck = Path(DEFAULT_CHECKPOINT)
    two = [Round("ideal", 0.5, 1), Round("ideal", 0.1, 1)]
    with pytest.raises(ConfigError, match="nothing to resume"):
        run(ck, tmp_path / "none", two, resume=True)
    out, _ = _stopped_run(tmp_path)
    with pytest.raises(ConfigError, match=r"lr 0.001 \(run\) != 0.005 \(now\)"):
        run(ck, out, two, lr=5e-3, resume=True)
    with pytest.raises(ConfigError, match=r"pull_weight 1\.0"):  # the default of a report without the key
        run(ck, out, two, pull_weight=5.0, resume=True)
    with pytest.raises(ConfigError, match=r"round 1 ran ideal:0\.5"):
        run(ck, out, [Round("ideal", 0.2, 1)] * 2, resume=True)
    with pytest.raises(ConfigError, match="nothing left to run"):
        run(ck, out, two[:1], resume=True)
    with pytest.raises(ConfigError, match="optimizer"):
        run(ck, out, two, keep_optimizer=True, resume=True)
    (out / "round_1" / "data.npz").unlink()
    with pytest.raises(ConfigError, match="--save-data"):
        run(ck, out, two, resume=True)
    (out / "dagger.json").write_text("{not json")
    with pytest.raises(ConfigError, match="not a DAgger report"):
        run(ck, out, two, resume=True)


def test_a_tracker_setting_is_checked_before_any_work_and_on_resume(tmp_path):
    from planner.imitation import run
    from planner.policy import DEFAULT_CHECKPOINT

    ck = Path(DEFAULT_CHECKPOINT)
    two = [Round("ideal", 0.5, 1), Round("ideal", 0.1, 1)]
    with pytest.raises(ConfigError, match=r"tracker setting 'trot_sway=0\.1'"):
        run(ck, tmp_path / "bad", two, tracker_set=("trot_sway=0.1",))
    assert not (tmp_path / "bad").exists()
    out, _ = _stopped_run(tmp_path)  # a report made before tracker_set existed: none was set
    with pytest.raises(ConfigError, match=r"tracker_set \[\] \(run\) != \['trot_sway_vel_mps=0.04,0.09'\]"):
        run(ck, out, two, tracker_set=("trot_sway_vel_mps=0.04,0.09",), resume=True)
