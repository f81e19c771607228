"""Reading a task's recorded demonstrations with and without the cache.

Prints, in one run on this machine, the median wall time of segmenting the spindle's five
demonstration logs (:func:`hds.plugins.resolve_logs`, what every ``hds`` command on a task file
with logs does first) with the cache off, and read back from a warm cache, and their ratio; then
the median wall time of the whole command ``hds run spindle --trials 1`` (one simulated trial,
about 6 s of simulated time, run in the command's own process) the first time (an empty cache:
the logs segmented and the DECs' skills prepared) and the second time (both read back).

    python benchmarks/segment_cache.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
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


def command_seconds(cache: str) -> float:
    """The wall time of ``hds run spindle --trials 1`` with the cache in ``cache``."""
    hds = Path(sys.executable).with_name("hds")
    started = time.perf_counter()
    subprocess.run(
        [str(hds), "run", "spindle", "--trials", "1", "-q"],
        check=True,
        capture_output=True,
        env={**os.environ, "HDS_CACHE_DIR": cache},
    )
    return time.perf_counter() - started


def first_and_second(repeats: int) -> tuple[float, float]:
    """Median wall times of the command on an empty cache and run again on the same cache."""
    first, second = [], []
    for _ in range(repeats):
        with tempfile.TemporaryDirectory() as folder:
            first.append(command_seconds(folder))
            second.append(command_seconds(folder))
    return statistics.median(first), statistics.median(second)


def print_first_and_second(repeats: int) -> None:
    """Time and print the command's first and second run (:func:`first_and_second`)."""
    first, second = first_and_second(repeats)
    print(f"hds run spindle --trials 1, median of {repeats}")
    print(f"   first run (empty cache): {first:6.2f} s")
    print(f"  second run (warm cache):  {second:6.2f} s")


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
    print_first_and_second(args.repeats)


if __name__ == "__main__":
    main()
