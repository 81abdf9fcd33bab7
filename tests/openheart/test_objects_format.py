"""User object files: the hand-written example passes; malformed ones get one clear message."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from openheart.errors import ObjectFileError
from openheart.objects import load_object
from openheart.objects_format import box_corners, cuboid_of
from openheart.objects_model import check_object

EXAMPLE = Path(__file__).resolve().parents[2] / "assets" / "examples" / "my_cabinet.json"


def _user_copy(
    tmp_path: Path, edit: Callable[[dict[str, Any]], None] | None = None, xml_edit: Callable[[str], str] | None = None
) -> Path:
    shutil.copy(EXAMPLE.with_suffix(".xml"), tmp_path / "my_cabinet.xml")
    raw = json.loads(EXAMPLE.read_text())
    if edit is not None:
        edit(raw)
    path = tmp_path / "my_cabinet.json"
    path.write_text(json.dumps(raw))
    if xml_edit is not None:
        xml = tmp_path / "my_cabinet.xml"
        xml.write_text(xml_edit(xml.read_text()))
    return path


def test_hand_written_example_passes(tmp_path: Path) -> None:
    report = check_object(_user_copy(tmp_path))
    assert report.name == "my_cabinet" and report.handle_geoms[0] == "handle_bar"
    obj = load_object(tmp_path / "my_cabinet.xml")  # the model path finds the annotation beside it
    assert obj.split == "user" and obj.opening_direction == "right"


def _drop_joint(r: dict[str, Any]) -> None:
    del r["joint"]


def _handle_7_corners(r: dict[str, Any]) -> None:
    r["handle"]["corners_world"] = r["handle"]["corners_world"][:7]


def _handle_2_columns(r: dict[str, Any]) -> None:
    r["handle"]["corners_world"] = [c[:2] for c in r["handle"]["corners_world"]]


def _handle_off_panel(r: dict[str, Any]) -> None:
    r["handle"]["corners_world"] = [[x, y + 0.5, z] for x, y, z in r["handle"]["corners_world"]]


def _alpha_nan(r: dict[str, Any]) -> None:
    r["alpha_world"][1] = float("nan")


def _bad_handle_type(r: dict[str, Any]) -> None:
    r["category"]["handle_type"] = "lever"


def _alpha_along_axis(r: dict[str, Any]) -> None:
    r["alpha_world"] = [0.0, -0.3, 0.1]


def _alpha_wrong_side(r: dict[str, Any]) -> None:
    r["alpha_world"] = [0.0475, 0.35, 0.0]


def _not_a_cuboid(r: dict[str, Any]) -> None:
    r["panel"]["corners_world"][7] = [0.05, 0.25, 0.9]


def _limits_reversed(r: dict[str, Any]) -> None:
    r["joint"]["limits"] = [1.6, 0.0]


def _prismatic_left(r: dict[str, Any]) -> None:
    r["joint"]["type"] = "prismatic"


def _missing_model(r: dict[str, Any]) -> None:
    r["model"] = "nowhere.xml"


def _joint_not_in_model(r: dict[str, Any]) -> None:
    r["joint"]["name"] = "my_missing_hinge"


def _axis_flipped(r: dict[str, Any]) -> None:
    r["joint"]["axis"] = [0, 0, -1]


def _axis_differs_from_model(r: dict[str, Any]) -> None:
    # Consistent by itself (opens towards the robot), but not the model's axis.
    r["joint"]["axis"] = [0.03, 0.0, 1.0]


def _handle_cuboid_too_small(r: dict[str, Any]) -> None:
    # 2 cm shorter at both ends (same centre, so alpha still ends on the axis).
    r["handle"]["corners_world"] = [[x, y, min(max(z, 0.47), 0.63)] for x, y, z in r["handle"]["corners_world"]]


def _wrong_format(r: dict[str, Any]) -> None:
    r["format"] = "partnet"


def _corner_text(r: dict[str, Any]) -> None:
    r["panel"]["corners_world"][0][0] = "zero"


@pytest.mark.parametrize(
    ("edit", "expect"),
    [
        (_drop_joint, r"joint: missing"),
        (_handle_7_corners, r"handle\.corners_world: must have shape 8×3, got 7×3"),
        (_handle_2_columns, r"handle\.corners_world: must have shape 8×3, got 8×2"),
        (_handle_off_panel, r"handle\.corners_world: .*handle outside panel"),
        (_alpha_nan, r"alpha_world: contains a non-finite number"),
        (_bad_handle_type, r"category\.handle_type: must be one of bar, handle, knob; got 'lever'"),
        (_alpha_along_axis, r"alpha_world: is not perpendicular to joint\.axis"),
        (_alpha_wrong_side, r"alpha_world: points along .* 'right'"),
        (_not_a_cuboid, r"panel\.corners_world: .*not .*cuboid"),
        (_limits_reversed, r"joint\.limits: must be \[lower, upper\]"),
        (_prismatic_left, r"category\.opening_direction: a prismatic joint opens 'out'"),
        (_missing_model, r"model: model file not found"),
        (_joint_not_in_model, r"joint\.name: joint 'my_missing_hinge' is not in the model"),
        (_axis_flipped, r"joint\.axis: opening along this axis moves the handle into the object"),
        (_axis_differs_from_model, r"joint\.axis: is .* but the model's is"),
        (_handle_cuboid_too_small, r"handle\.corners_world: geom 'handle_bar' sticks .* out of the cuboid"),
        (_wrong_format, r"format: unknown format 'partnet'"),
        (_corner_text, r"panel\.corners_world: must be numbers of shape 8×3"),
    ],
)
def test_malformed_annotation_is_named(tmp_path: Path, edit: Callable[[dict[str, Any]], None], expect: str) -> None:
    path = _user_copy(tmp_path, edit)
    with pytest.raises(ObjectFileError, match=expect) as info:
        check_object(path)
    assert str(path) in str(info.value) or "nowhere.xml" in str(info.value)


def test_not_json_names_the_line(tmp_path: Path) -> None:
    path = tmp_path / "broken.json"
    path.write_text('{"format": "openheart-object/1",\n "name": }')
    with pytest.raises(ObjectFileError, match=r"not valid JSON: .*line 2"):
        load_object(path)


def test_model_that_does_not_compile(tmp_path: Path) -> None:
    path = _user_copy(
        tmp_path, xml_edit=lambda x: x.replace('type="box" pos="-0.01 0.2 0"', 'type="boxx" pos="-0.01 0.2 0"')
    )
    with pytest.raises(ObjectFileError, match=r"MuJoCo could not compile the model"):
        check_object(path)


def test_model_that_starts_open(tmp_path: Path) -> None:
    path = _user_copy(tmp_path, xml_edit=lambda x: x.replace('armature="0.01"', 'armature="0.01" ref="-0.3"'))
    with pytest.raises(ObjectFileError, match=r"joint\.closed: .*must start closed"):
        check_object(path)


def test_door_that_overlaps_the_carcass(tmp_path: Path) -> None:
    # The right side board moved 2.3 cm forward, into the closed door.
    path = _user_copy(tmp_path, xml_edit=lambda x: x.replace('pos="0.223 -0.191 0.55"', 'pos="0.2 -0.191 0.55"'))
    with pytest.raises(ObjectFileError, match=r"model: the part interpenetrates the object or floor by"):
        check_object(path)


def test_name_clash_with_the_robot(tmp_path: Path) -> None:
    path = _user_copy(tmp_path, xml_edit=lambda x: x.replace('name="my_plinth"', 'name="FL_foot"'))
    with pytest.raises(ObjectFileError, match=r"could not compile the world"):
        check_object(path)


def test_cli_check_prints_one_line_not_a_traceback(tmp_path: Path) -> None:
    path = _user_copy(tmp_path, _handle_7_corners)
    r = subprocess.run(
        [sys.executable, "-m", "openheart.cli", "objects", "check", str(path)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    assert r.stderr.strip().count("\n") == 0
    assert "handle.corners_world" in r.stderr


def test_cuboid_recovered_from_shuffled_corners() -> None:
    corners = box_corners((0.0, -0.2, 0.3), (0.02, 0.2, 0.8))
    shuffled = corners[np.random.default_rng(0).permutation(8)]
    box = cuboid_of(shuffled)
    np.testing.assert_allclose(box.centre, [0.01, 0.0, 0.55])
    np.testing.assert_allclose(box.half_extents, [0.25, 0.2, 0.01])
    assert box.contains(np.array([[0.01, 0.19, 0.79]]))[0]


def test_yaml_annotation_reads_like_json(tmp_path: Path) -> None:
    yaml = pytest.importorskip("yaml")
    _user_copy(tmp_path)
    raw = json.loads(EXAMPLE.read_text())
    (tmp_path / "my_cabinet.json").unlink()
    (tmp_path / "my_cabinet.yaml").write_text(yaml.safe_dump(raw))
    obj = load_object(tmp_path / "my_cabinet.xml")
    assert obj.annotation_path.suffix == ".yaml"
    np.testing.assert_allclose(obj.alpha_world, raw["alpha_world"])


def test_non_utf8_annotation_is_a_clear_error(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from openheart.errors import ObjectFileError
    from openheart.objects_format import read_annotation_file

    bad = tmp_path / "bad.json"
    bad.write_bytes(b"\xff\xfe{not text")
    with pytest.raises(ObjectFileError, match="UTF-8"):
        read_annotation_file(bad)
