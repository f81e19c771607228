"""The Table 1 analog as a picture and as text: success per row with and without replanning, the
failure reasons, and the mean execution time of the successful trials."""

from __future__ import annotations

import io
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from hds.io import write_atomic


def _label(row: Mapping[str, Any]) -> str:
    name = row["name"] if row["kind"] == "demonstrated" else f"EPP {row['disposition']}"
    return name if row["dec"] == "replay" else f"{name} (force)"


def report(result: Mapping[str, Any]) -> str:
    """One line per row: path, successes/trials, mean time, failures and where they happened."""
    settings = result["settings"]
    lines = [
        f"spindle-table · dec {settings['dec']} · {settings['trials']} trials per row · "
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
    """The rows as a Markdown table, for the docs."""
    lines = [
        "| path | kind | dec | replanning | state path | successes | mean time (s) | failures |",
        "| --- | --- | --- | --- | --- | ---: | ---: | --- |",
    ]
    for row in result["rows"]:
        time_s = "—" if row["mean_time_s"] is None else f"{row['mean_time_s']:.2f}"
        failures = ", ".join(f"{k}: {v}" for k, v in row["failures"].items()) or "none"
        lines.append(
            f"| {_label(row)} | {row['kind']} | {row['dec']} | "
            f"{'on' if row['replanning'] else 'off'} | "
            f"{'-'.join(map(str, row['path']))} | {row['successes']}/{row['trials']} | "
            f"{time_s} | {failures} |"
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
    figure, (rate, reasons) = plt.subplots(1, 2, figsize=(14, 0.5 * len(labels) + 2.5))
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
    rate.legend(loc="lower right")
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
    if names:
        reasons.legend(loc="lower right", fontsize=8)
    settings = result["settings"]
    figure.suptitle(
        f"spindle-table: dec {settings['dec']}, {settings['trials']} trials per row, "
        f"{settings['cells']} cells, seed {result['seed']}"
    )
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110)
    plt.close(figure)
    write_atomic(path, buffer.getvalue())
