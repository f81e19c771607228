"""hds.planning.diagnose: states whose exits depend on a channel at entry, and the bands that
would split them."""

from __future__ import annotations

from hds.planning.diagnose import Entry, merged_boundaries, suggest_bands


def test_a_channel_that_decides_the_exit_is_found() -> None:
    entries = [
        Entry(9, 10, {"compression": q, "theta": t})
        for q, t in [(0.025, 5.0), (0.028, 3.0), (0.030, 12.0)]
    ] + [Entry(9, 4, {"compression": q, "theta": t}) for q, t in [(0.004, 8.0), (0.009, 2.0)]]
    entries += [Entry(5, 6, {"compression": 0.01}), Entry(5, 6, {"compression": 0.02})]
    suggestions = suggest_bands(entries)
    assert [(s.state, s.channel) for s in suggestions] == [(9, "compression")]
    (found,) = suggestions
    assert found.boundary == 0.017  # the middle of the empty gap 9 … 25 mm
    assert found.below == {4: 2} and found.above == {10: 3}
    assert found.spread == (0.004, 0.030)
    # theta does not separate: exit 10 is taken both below and above exit 4's entries


def test_a_gap_narrower_than_the_hysteresis_is_not_suggested() -> None:
    entries = [Entry(1, 2, {"theta": 10.0}), Entry(1, 3, {"theta": 12.0})]
    assert suggest_bands(entries) == []  # 2° < 4°
    assert suggest_bands(entries, {"theta": 1.0})[0].boundary == 11.0


def test_close_boundaries_merge() -> None:
    entries = [Entry(1, 2, {"theta": 10.0}), Entry(1, 3, {"theta": 30.0})]
    entries += [Entry(4, 5, {"theta": 12.0}), Entry(4, 6, {"theta": 28.0})]
    entries += [Entry(7, 8, {"theta": 60.0}), Entry(7, 9, {"theta": 80.0})]
    assert merged_boundaries(suggest_bands(entries)) == {"theta": [20.0, 70.0]}
