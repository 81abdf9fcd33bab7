"""The stored object set: which objects, drawn with which seeds, written where.

``openheart objects generate`` (or ``python -m assets.generate``) rewrites
``assets/objects/{train,test}/`` and ``assets/objects/manifest.json`` from the
plan below; the same plan always yields the same files.

* train: :data:`TRAIN_PER_TYPE` objects for each of the 15 combinations of the 5
  articulation types and 3 handle types, seeds ``TRAIN_SEED + k``;
* test: :data:`TEST_PER_TYPE` per combination, seeds ``TEST_SEED + k``; three
  test objects in four extrapolate some parameter groups beyond the training
  ranges (see :mod:`assets.sampling`).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from assets.build import build
from assets.sampling import ood_groups, sample_object
from openheart.objects_format import ARTICULATION_TYPES, HANDLE_TYPES, annotation_to_dict

OBJECTS_DIR = Path(__file__).resolve().parent / "objects"
MANIFEST_NAME = "manifest.json"
MANIFEST_FORMAT = "openheart-objects/1"
TRAIN_PER_TYPE = 3
TEST_PER_TYPE = 2
TRAIN_SEED = 1000
TEST_SEED = 5000


@dataclass(frozen=True)
class Planned:
    """One object of the set before it is drawn."""

    name: str
    split: str
    seed: int
    joint_type: str
    opening_direction: str
    handle_type: str
    ood: tuple[str, ...]


def plan() -> list[Planned]:
    """Every object of the stored set, in order (train first)."""
    out: list[Planned] = []
    for split, per, seed0 in (("train", TRAIN_PER_TYPE, TRAIN_SEED), ("test", TEST_PER_TYPE, TEST_SEED)):
        k = 0
        for rep in range(per):
            for joint_type, direction in ARTICULATION_TYPES:
                for handle in HANDLE_TYPES:
                    seed = seed0 + k
                    ood = ood_groups(np.random.default_rng([seed, 1])) if split == "test" else ()
                    token = "drawer" if joint_type == "prismatic" else direction
                    out.append(
                        Planned(f"{split}_{k:02d}_{token}_{handle}", split, seed, joint_type, direction, handle, ood)
                    )
                    k += 1
            del rep
    return out


def generate(out_dir: Path = OBJECTS_DIR) -> dict[str, Any]:
    """Draw and write the whole set; returns the manifest it wrote."""
    entries = []
    for split in ("train", "test"):
        folder = out_dir / split
        folder.mkdir(parents=True, exist_ok=True)
        for old in list(folder.glob("*.xml")) + list(folder.glob("*.json")):
            old.unlink()
    for item in plan():
        params = sample_object(
            item.name, item.split, item.seed, item.joint_type, item.opening_direction, item.handle_type, item.ood
        )
        xml, ann = build(params)
        folder = out_dir / item.split
        (folder / f"{item.name}.xml").write_text(xml, encoding="utf-8")
        write_json(folder / f"{item.name}.json", annotation_to_dict(ann, f"{item.name}.xml"))
        entries.append(
            {
                "name": item.name,
                "split": item.split,
                "seed": item.seed,
                "joint_type": item.joint_type,
                "opening_direction": item.opening_direction,
                "handle_type": item.handle_type,
                "mount": params.mount,
                "placement": ann.placement,
                "ood": list(item.ood),
                "annotation": f"{item.split}/{item.name}.json",
            }
        )
    manifest = {"format": MANIFEST_FORMAT, "generated_by": "openheart objects generate", "objects": entries}
    write_json(out_dir / MANIFEST_NAME, manifest)
    return manifest


_NUMBER_LIST = re.compile(r"\[\s*((?:-?[0-9.e+\-]+,\s*)*-?[0-9.e+\-]+)\s*\]")


def write_json(path: Path, obj: Any) -> None:
    """JSON with two-space indents and each list of numbers on one line."""
    text = json.dumps(obj, indent=2)
    text = _NUMBER_LIST.sub(lambda m: "[" + ", ".join(s.strip() for s in m.group(1).split(",")) + "]", text)
    path.write_text(text + "\n", encoding="utf-8")


if __name__ == "__main__":
    m = generate()
    print(f"wrote {len(m['objects'])} objects to {OBJECTS_DIR}")
