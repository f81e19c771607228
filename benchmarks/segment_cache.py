"""Reading a task's recorded demonstrations with and without the segmentation cache.

Prints, in one run on this machine, the median wall time of segmenting the spindle's five
demonstration logs (:func:`hds.plugins.resolve_logs`, what every ``hds`` command on a task file
with logs does first) with the cache off, and read back from a warm cache, and their ratio.

    python benchmarks/segment_cache.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

from bench_header import machine_line

from hds.plugins import resolve_logs
from hds.spec import read_task

SPINDLE = Path(__file__).resolve().parents[1] / "tasks" / "hds_tasks" / "spindle" / "spindle.yaml"


def seconds(repeats: int) -> float:
    """The median wall time of resolving the spindle's logs under the current cache setting."""
    spec = read_task(SPINDLE)
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        resolve_logs(spec, SPINDLE.parent)
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        os.environ["HDS_CACHE_DIR"] = "off"
        cold = seconds(args.repeats)
        os.environ["HDS_CACHE_DIR"] = folder
        seconds(1)  # fill the cache
        warm = seconds(args.repeats)
    print(machine_line())
    print(f"spindle, 5 logs, median of {args.repeats}")
    print(f"   segmented (cache off): {cold:6.3f} s")
    print(f"  read back (warm cache): {warm:6.3f} s")
    print(f"ratio: {cold / warm:.0f}x")


if __name__ == "__main__":
    main()
