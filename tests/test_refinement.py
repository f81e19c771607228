"""Refined states (hds.refinement): bands of continuous channels with hysteresis, regions of
free space, the goal left unsplit, and refined formations as automaton states."""

from __future__ import annotations

import math

import pytest

from hds.contacts import ContactFormation
from hds.refinement import Refiner, state_id
from hds.spec import parse_task
from hds.spec.refinement import RefinementSpec

TOUCH = ContactFormation.of([("a", "1")])
GOAL = ContactFormation.of([("a", "1"), ("b", "1")])


def _compression(**fields: object) -> RefinementSpec:
    return RefinementSpec.model_validate({"channel": "compression", "bands_m": [0.015], **fields})


def _bands(refiner: Refiner, formation: ContactFormation, values: list[float]) -> list[str]:
    return [
        "·".join(refiner.refine(formation, {"compression": v, "theta": 0.0}).bands) for v in values
    ]


def test_compression_bands_have_hysteresis() -> None:
    refiner = Refiner([_compression()])  # boundary 15 mm, hysteresis 2 mm
    rising = [0.010, 0.0155, 0.0165, 0.0171, 0.0175]
    assert _bands(refiner, TOUCH, rising) == ["c0", "c0", "c0", "c1", "c1"]
    falling = [0.0145, 0.0135, 0.0129, 0.014]
    assert _bands(refiner, TOUCH, falling) == ["c1", "c1", "c0", "c0"]
    # without hysteresis the same values chatter across the boundary
    plain = Refiner([_compression(hysteresis_m=0.0)])
    assert _bands(plain, TOUCH, [0.0149, 0.0151, 0.0149, 0.0151]) == ["c0", "c1", "c0", "c1"]
    refiner.reset()
    assert _bands(refiner, TOUCH, [0.0155]) == ["c1"]  # a fresh start reads the value as it is


def test_theta_bands_split_contact_states_only_and_the_goal_never() -> None:
    spec = RefinementSpec.model_validate(
        {"channel": "theta", "bands_deg": [-10, 10], "states": "contact"}
    )
    refiner = Refiner([spec], unrefined=[GOAL])
    channels = {"theta": math.radians(20.0)}
    assert refiner.refine(TOUCH, channels).bands == ("t2",)
    assert refiner.refine(ContactFormation.free(), channels).bands == ()
    assert refiner.refine(GOAL, channels) == GOAL  # the goal is the goal in any band
    assert spec.band_labels() == ["t0", "t1", "t2"]


def test_regions_name_free_space() -> None:
    spec = RefinementSpec.model_validate(
        {
            "channel": "region",
            "regions": {"above": {"x_m": [-0.1, 0.1], "y_m": [0.05, 0.2]}},
            "margin_m": 0.01,
        }
    )
    refiner = Refiner([spec])
    free = ContactFormation.free()

    def band(y: float) -> str:
        return refiner.refine(free, {"position": (0.0, y)}).bands[0]

    assert [band(y) for y in (0.1, 0.045, 0.035, 0.045)] == [
        "above",
        "above",  # within the margin: still above
        "elsewhere",
        "elsewhere",  # entering needs the region itself
    ]
    assert refiner.refine(TOUCH, {"position": (0.0, 0.1)}).bands == ()  # free space only
    assert str(free.refined(["above"])) == "{}·above"


def test_overlapping_regions_keep_the_one_the_part_is_in() -> None:
    spec = RefinementSpec.model_validate(
        {
            "channel": "region",
            "regions": {
                "left": {"x_m": [-0.1, 0.02], "y_m": [0.0, 0.1]},
                "right": {"x_m": [-0.02, 0.1], "y_m": [0.0, 0.1]},
            },
            "margin_m": 0.01,
        }
    )
    refiner = Refiner([spec])
    free = ContactFormation.free()

    def bands(xs: list[float]) -> list[str]:
        refiner.reset()
        return [refiner.refine(free, {"position": (x, 0.05)}).bands[0] for x in xs]

    assert bands([0.0]) == ["left"]  # from outside, the first listed that holds it
    assert bands([-0.05, 0.0, 0.025, 0.035]) == ["left", "left", "left", "right"]
    assert bands([0.05, 0.0, -0.025, -0.035]) == ["right", "right", "right", "left"]


def test_refined_states_are_states_of_their_own() -> None:
    text = """
hds: 1
name: refined
refine:
  - {channel: compression, bands_m: [0.015]}
states:
  - {id: "1·c0", contacts: [], dof: 3, bands: [c0]}
  - {id: "2·c0", contacts: [[a, 1]], dof: 2, bands: [c0]}
  - {id: "2·c1", contacts: [[a, 1]], dof: 2, bands: [c1]}
  - {id: 3, contacts: [[a, 1], [b, 1]], dof: 1}
transitions: [["1·c0", "2·c0"], ["2·c0", "2·c1"], ["2·c1", 3]]
start: "1·c0"
goal: 3
"""
    spec = parse_task(text).spec
    formations = [state.formation for state in spec.states]
    assert len(set(formations)) == 4 and formations[1].unrefined == formations[2].unrefined
    assert str(formations[2]) == "{1-a}·c1"
    assert state_id(2, formations[2]) == "2·c1" and state_id(3, formations[3]) == 3
    with pytest.raises(ValueError, match="declares no 'refine:' section"):
        parse_task(text.replace("refine:\n  - {channel: compression, bands_m: [0.015]}\n", ""))


def test_hysteresis_must_fit_the_bands() -> None:
    with pytest.raises(ValueError, match="less than half the narrowest band"):
        _compression(bands_m=[0.01, 0.012], hysteresis_m=0.002)
    with pytest.raises(ValueError, match="reserved"):
        RefinementSpec.model_validate(
            {"channel": "region", "regions": {"c1": {"x_m": [0, 1], "y_m": [0, 1]}}}
        )
