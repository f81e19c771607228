"""The Table 1 analog as a picture and as text: success per row with and without replanning, the
failure reasons, and the mean execution time of the successful trials."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from hds.figures import DPI, column_width_in, write_png
from hds.user_mappings import display_name

DEFAULT_DEC = "contact"


def _label(row: Mapping[str, Any]) -> str:
    name = row["name"] if row["kind"] == "demonstrated" else f"EPP {row['disposition']}"
    return name if row["dec"] == DEFAULT_DEC else f"{name} ({display_name(row['dec'])})"


def report(result: Mapping[str, Any]) -> str:
    """One line per row: path, successes/trials, mean time, failures and where they happened."""
    settings = result["settings"]
    lines = [
        f"spindle-table · dec {','.join(map(display_name, settings['dec']))} · "
        f"{settings['trials']} trials per row · "
        f"{settings['cells']} cells · seed {result['seed']}",
    ]
    for row in result["rows"]:
        time_s = "—" if row["mean_time_s"] is None else f"{row['mean_time_s']:.2f} s"
        failures = ", ".join(f"{k}: {v}" for k, v in row["failures"].items()) or "none"
        where = ", ".join(f"{k}: {v}" for k, v in row["failed_at"].items())
        lines.append(
            f"{_label(row):<30} replanning {'on ' if row['replanning'] else 'off'} "
            f"{row['successes']:>3}/{row['trials']:<3} {time_s:>8}  "
            f"path {'-'.join(map(str, row['path']))}  failures: {failures}"
            + (f" (at {where})" if where else "")
        )
    return "\n".join(lines)


def markdown_table(result: Mapping[str, Any]) -> str:
    """The rows as a Markdown table, for the docs: the outcome first, the state path last, as
    code (one line: the table scrolls sideways to it instead of wrapping it down the row)."""
    lines = [
        "| path | dec | replanning | successes | mean time (s) | failures | kind | state path |",
        "| --- | --- | --- | ---: | ---: | --- | --- | --- |",
    ]
    for row in result["rows"]:
        time_s = "—" if row["mean_time_s"] is None else f"{row['mean_time_s']:.2f}"
        failures = ", ".join(f"{k}: {v}" for k, v in row["failures"].items()) or "none"
        lines.append(
            f"| {_label(row)} | {display_name(row['dec'])} | "
            f"{'on' if row['replanning'] else 'off'} | "
            f"{row['successes']}/{row['trials']} | {time_s} | {failures} | {row['kind']} | "
            f"`{' → '.join(map(str, row['path']))}` |"
        )
    return "\n".join(lines) + "\n"


def plot(result: Mapping[str, Any], path: Path) -> None:
    """Success rate per row (replanning off and on side by side) and the failure reasons."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    rows = result["rows"]
    labels = list(dict.fromkeys(_label(row) for row in rows))
    modes = sorted({row["replanning"] for row in rows})
    figure, (rate, reasons) = plt.subplots(
        2,
        1,
        figsize=(column_width_in(DPI), 0.3 * len(labels) + 0.22 * len(rows) + 3.2),
        layout="constrained",
        height_ratios=(len(labels) + 1, len(rows) + 1),
    )
    y = np.arange(len(labels))
    height = 0.8 / len(modes)
    for k, mode in enumerate(modes):
        values = [0.0] * len(labels)
        for row in rows:
            if row["replanning"] == mode:
                values[labels.index(_label(row))] = 100 * row["successes"] / row["trials"]
        rate.barh(y + k * height, values, height, label=f"replanning {'on' if mode else 'off'}")
    rate.set_yticks(y + height * (len(modes) - 1) / 2, labels)
    rate.invert_yaxis()
    rate.set_xlim(0, 100)
    rate.set_xlabel("successful trials (%)")
    rate.set_title("Success per path")
    names = sorted({reason for row in rows for reason in row["failures"]})
    left = np.zeros(len(rows))
    row_labels = [f"{_label(r)} ({'replan' if r['replanning'] else 'no replan'})" for r in rows]
    for name in names:
        counts = np.array([row["failures"].get(name, 0) for row in rows], dtype=float)
        reasons.barh(np.arange(len(rows)), counts, left=left, label=name)
        left += counts
    reasons.set_yticks(np.arange(len(rows)), row_labels, fontsize=8)
    reasons.invert_yaxis()
    reasons.set_xlabel("failed trials")
    reasons.set_title("Failure reasons")
    handles, shown = rate.get_legend_handles_labels()
    more, reasons_shown = reasons.get_legend_handles_labels()
    figure.legend(
        [*handles, *more], [*shown, *reasons_shown], loc="outside lower center", ncols=3, fontsize=8
    )
    settings = result["settings"]
    figure.suptitle(
        f"spindle-table: dec {','.join(map(display_name, settings['dec']))}, "
        f"{settings['trials']} trials per row,\n"
        f"{settings['cells']} cells, seed {result['seed']}",
        fontsize=10,
    )
    write_png(figure, path, DPI)


def summary_table(results: Mapping[str, Mapping[str, Any]]) -> str:
    """The paper's claims per run (``results`` by name) and DEC, replanning off and on, as a
    Markdown table: the EPP rows' successes, the demonstrated rows', the reliable EPP row
    against the best demonstrated one, and the fastest row among those that succeed."""
    lines = [
        "| run | dec | replanning | EPP rows (min–max) | EPP mean | demonstrated mean | "
        "reliable EPP vs best demonstrated | fastest row (mean time) |",
        "| --- | --- | --- | --- | ---: | ---: | --- | --- |",
    ]
    for name, result in results.items():
        rows = result["rows"]
        for dec in dict.fromkeys(row["dec"] for row in rows):
            for replanning in (False, True):
                own = [r for r in rows if r["dec"] == dec and r["replanning"] == replanning]
                if not own:
                    continue
                epp = [r for r in own if r["kind"] == "epp"]
                shown = [r for r in own if r["kind"] == "demonstrated"]
                rate = [r["successes"] / r["trials"] for r in epp]
                demonstrated = [r["successes"] / r["trials"] for r in shown]
                reliable = next((r for r in epp if r["disposition"] == "reliable"), None)
                best = max(shown, key=lambda r: r["successes"], default=None)
                versus = (
                    "—"
                    if reliable is None or best is None
                    else f"{reliable['successes']}/{reliable['trials']} vs "
                    f"{best['successes']}/{best['trials']} ({best['name']})"
                )
                quickest = _fastest([r for r in own if r["mean_time_s"] is not None])
                epp_range = (
                    f"{min(r['successes'] for r in epp)}–{max(r['successes'] for r in epp)}"
                    f"/{epp[0]['trials']}"
                    if epp
                    else "—"
                )
                lines.append(
                    f"| {name} | {display_name(dec)} | {'on' if replanning else 'off'} | "
                    f"{epp_range} | "
                    f"{_percent(rate)} | {_percent(demonstrated)} | {versus} | {quickest} |"
                )
    return "\n".join(lines) + "\n"


QUICKER_THAN_DEMONSTRATED = 0.25
"""The time disposition shows when its path is at least this much quicker than the best
demonstrated row: the bar set for the simulated cell (paper 1's robot ran its time path "at
least one third faster than any other")."""
RELIABLE_SUCCESSES = 19 / 20
"""The reliability disposition shows when its path succeeds at least this often (and as often
as any other row)."""


def disposition_table(
    result: Mapping[str, Any],
    dispositions: Mapping[str, Mapping[str, float]],
    dec: str = DEFAULT_DEC,
) -> str:
    """Paper 1's Table 1 by disposition, for the DEC ``dec`` of ``result``: per replanning
    setting and EPP row, the weights that selected it (``dispositions``, the task file's), its
    path, successes and mean time, and whether the robot showed the disposition: the time path
    the
    quickest row that succeeds at least half the time and ``QUICKER_THAN_DEMONSTRATED`` quicker
    than the best demonstrated row, the reliability path as reliable as any row and at least
    ``RELIABLE_SUCCESSES``, the length and count paths the fewest transitions executed of the
    EPP rows (on average over their trials); a path that another disposition plans too shows
    nothing of its own."""
    lines = [
        "| disposition | weights | successes | mean time (s) | transitions executed | shown | "
        "path |",
        "| --- | --- | ---: | ---: | ---: | --- | --- |",
    ]
    for replanning in (False, True):
        own = [r for r in result["rows"] if r["dec"] == dec and r["replanning"] == replanning]
        for row in (r for r in own if r["kind"] == "epp"):
            name = str(row["disposition"])
            weights = ", ".join(f"{t} {w:g}" for t, w in dispositions.get(name, {}).items())
            time_s = "—" if row["mean_time_s"] is None else f"{row['mean_time_s']:.2f}"
            lines.append(
                f"| {_label(row)} · {'replanning' if replanning else 'no replanning'} | "
                f"{weights or 'all 1'} | {row['successes']}/{row['trials']} | {time_s} | "
                f"{_executed(row):.1f} | {_shown(row, own, dispositions.get(name, {}))} | "
                f"`{' → '.join(map(str, row['path']))}` |"
            )
    return "\n".join(lines) + "\n"


def _shown(
    row: Mapping[str, Any], rows: list[Mapping[str, Any]], weights: Mapping[str, float]
) -> str:
    """Whether ``row``'s disposition (the term ``weights`` stresses) shows among ``rows``."""
    epp = [r for r in rows if r["kind"] == "epp"]
    same = [str(r["disposition"]) for r in epp if r is not row and r["path"] == row["path"]]
    stressed = max(weights, key=lambda term: weights[term], default=None)
    if stressed is None:
        return "—"
    if same:
        return f"no: the path of {', '.join(same)} too"
    rate = row["successes"] / row["trials"]
    if stressed == "time":
        timed = [
            r for r in rows if r["mean_time_s"] is not None and r["successes"] >= r["trials"] / 2
        ]
        shown = [r for r in rows if r["kind"] == "demonstrated" and r["mean_time_s"] is not None]
        best = min((r["mean_time_s"] for r in shown), default=None)
        quickest = row in timed and row["mean_time_s"] == min(r["mean_time_s"] for r in timed)
        quicker = (
            best is not None
            and row["mean_time_s"] is not None
            and (row["mean_time_s"] <= (1 - QUICKER_THAN_DEMONSTRATED) * best)
        )
        return "yes" if quickest and quicker else "no"
    if stressed == "reliability":
        top = max(r["successes"] / r["trials"] for r in rows)
        return "yes" if rate >= top and rate >= RELIABLE_SUCCESSES else "no"
    fewest = min(_executed(r) for r in epp)
    return "yes" if _executed(row) == fewest else "no"


def _executed(row: Mapping[str, Any]) -> float:
    """The transitions a row's trials executed, on average."""
    paths = row.get("executed_paths") or [row["path"]]
    return sum(len(path) - 1 for path in paths) / len(paths)


def _fastest(timed: list[Mapping[str, Any]]) -> str:
    """The row with the lowest mean time (rows tied with it named too: the EPP rows of
    dispositions that plan one path), and that time."""
    if not timed:
        return "—"
    best = min(r["mean_time_s"] for r in timed)
    tied = [r for r in timed if r["mean_time_s"] == best]
    if len(tied) > 1 and all(r["kind"] == "epp" and r["dec"] == tied[0]["dec"] for r in tied):
        names = "/".join(str(r["disposition"]) for r in tied)
        label = _label({**tied[0], "disposition": names})
    else:
        label = ", ".join(_label(r) for r in tied)
    return f"{label} ({best:.2f} s)"


def _percent(rates: list[float]) -> str:
    return "—" if not rates else f"{100 * sum(rates) / len(rates):.0f} %"
