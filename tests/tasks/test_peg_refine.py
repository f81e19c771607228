"""The DMP learns from the force DEC (issue 13 part 2): executions as demonstrations at their
holes, the locally weighted refit, and ``hds refine peg_in_hole`` round by round."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from hds_tasks.peg_in_hole.experiment import (
    ORIGINAL_HOLE_XY_M,
    PegGeneralizationSettings,
    plan_trials,
)
from hds_tasks.peg_in_hole.recording import JointStateLog
from hds_tasks.peg_in_hole.refine import PegRefineSettings
from hds_tasks.peg_in_hole.scene import PegScene
from pydantic import ValidationError
from typer.testing import CliRunner

from hds.cli import app

FAR = (120.0, 225.0)


def _hole(radius_mm: float, angle_deg: float) -> list[float]:
    angle = np.radians(angle_deg)
    offset = radius_mm / 1000 * np.array([np.cos(angle), np.sin(angle)])
    return (np.array(ORIGINAL_HOLE_XY_M) + offset).tolist()


def test_an_execution_changes_the_trajectory_at_its_hole_only(
    scene: PegScene, demo: JointStateLog
) -> None:
    """A log learned at the far hole (here the teacher's motion with a bulge of the shoulder on
    the way) reshapes the DMP there; the holes near the original keep paper 2's DMP."""
    settings = PegGeneralizationSettings(radii_mm=(30.0, 120.0), angles_deg=(45.0, 225.0))
    bulge = np.zeros_like(demo.position)
    bulge[:, 1] = 0.2 * np.sin(np.pi * demo.time_s / demo.time_s[-1])
    executed = replace(
        demo,
        position=demo.position + bulge,
        metadata={**demo.metadata, "hole_xy_m": _hole(*FAR)},
    )
    before, info = plan_trials(settings, scene, [demo])
    after, refined = plan_trials(settings, scene, [demo], [executed])
    assert (info["executions"], refined["executions"]) == (0, 1)
    change = {
        (b.radius_mm, b.angle_deg): float(np.max(np.abs(b.joints[-1] - a.joints[-1])))
        + float(np.max(np.abs(b.joints[len(b.joints) // 2] - a.joints[len(a.joints) // 2])))
        for b, a in zip(before, after, strict=True)
    }
    assert change[FAR] > 0.05  # radians: another movement
    assert change[(0.0, 0.0)] < 1e-6 and change[(30.0, 45.0)] < 1e-6


def test_executions_must_name_their_hole_and_need_joint_space(
    demo: JointStateLog, tmp_path: Path
) -> None:
    nameless = {k: v for k, v in demo.metadata.items() if k != "hole_xy_m"}
    replace(demo, metadata=nameless).save(tmp_path / "round-1" / "nameless")
    result = CliRunner().invoke(
        app,
        [
            "experiment",
            "peg-generalization",
            "--executions",
            str(tmp_path / "round-1"),
            "--radii-mm",
            "30",
            "--angles-deg",
            "0",
        ],
    )
    assert result.exit_code == 2, result.output
    assert "nameless.npz: an execution needs 'hole_xy_m'" in result.output
    with pytest.raises(ValidationError, match="executions are learned in joint space"):
        PegGeneralizationSettings(variant="cartesian", executions=(str(tmp_path),))


@pytest.mark.parametrize(
    ("words", "message"),
    [
        (["--dec", "force"], "--dec: for refining a plan"),
        (["--evaluate-noise-mm", "-1"], "hole noise is finite and non-negative"),
        (["--rounds-typo", "2"], "did you mean --rounds?"),
    ],
)
def test_bad_refinement_options_are_named(words: list[str], message: str) -> None:
    result = CliRunner().invoke(app, ["refine", "peg_in_hole", *words])
    assert result.exit_code == 2 and message in result.output, result.output


def test_hds_refine_peg_in_hole_learns_the_force_dec_s_insertion(tmp_path: Path) -> None:
    """At 120 mm / 225° the pure DMP stops protectively on seed 0 (and on seed 1, measured);
    the force DEC inserts from the same approach; learned, the refit DMP inserts there on its
    own, on both seeds."""
    out = tmp_path / "executions"
    words = [
        "refine",
        "peg_in_hole",
        "--rounds",
        "1",
        "--radii-mm",
        "120",
        "--angles-deg",
        "225",
        "--evaluate-noise-mm",
        "0",
        "--out",
        str(out),
        "--workers",
        "2",
        "--json",
        "--plot",
        str(tmp_path / "rounds.png"),
    ]
    result = CliRunner().invoke(app, words)
    assert result.exit_code == 0, result.output
    rounds = json.loads(result.stdout)["rounds"]
    assert [r["success_rate"] for r in rounds] == [{"120": 0.0}, {"120": 1.0}]
    assert [r["evaluation"][0]["success_rate"] for r in rounds] == [{"120": 0.0}, {"120": 1.0}]
    assert [r["evaluation"][0]["seed"] for r in rounds] == [1, 1]
    assert (rounds[0]["attempted"], rounds[0]["inserted"]) == (1, 1)
    assert [r["demonstrations"] for r in rounds] == [5, 6]
    assert rounds[1]["demonstrations_added"] == 1
    learned = JointStateLog.load(out / "round-1" / "hole-r120-a225-trial-0.npz")
    assert learned.metadata["origin"] == "execution"
    assert np.linalg.norm(np.subtract(learned.metadata["hole_xy_m"], _hole(*FAR))) < 1.5e-3
    assert (tmp_path / "rounds.png").stat().st_size > 10_000
    again = CliRunner().invoke(app, words)
    assert again.exit_code == 2 and "round-1 exists" in again.output, again.output


def test_hds_refine_lists_a_skill_s_settings() -> None:
    result = CliRunner().invoke(app, ["refine", "peg_in_hole", "--settings"])
    assert result.exit_code == 0 and result.stdout.startswith("peg-refinement:")
    assert "--evaluate-seed" in result.stdout and "--library-bandwidth-mm" in result.stdout


def test_refinement_settings_are_the_experiment_s_and_its_own() -> None:
    settings = PegRefineSettings.model_validate({"rounds": "2", "evaluate_noise_mm": "0, 2"})
    assert (settings.rounds, settings.evaluate_noise_mm, settings.dec) == (2, (0.0, 2.0), "dmp")
