"""Start-up time of the command line: ``hds --help``, ``hds validate`` and ``hds plan`` on a
small task file, against importing the libraries those commands need (NumPy, SciPy's sparse
graphs, pydantic, typer, rich, the YAML readers) in the same run.

Prints the median wall time of ``--runs`` fresh processes per command (interleaved, so a busy
machine slows all alike), and each command's time above the interpreter alone and above the
libraries' import. The goals: ``hds --help`` within 0.5 s; ``validate`` and ``plan`` within
0.3 s of importing their libraries.

    python benchmarks/startup.py [--runs 7]
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

from bench_header import machine_line

TOY = Path(__file__).resolve().parents[1] / "tests" / "data" / "valid" / "toy.yaml"
LIBRARIES = "import numpy, scipy.sparse.csgraph, pydantic, typer, rich.console, yaml, ruamel.yaml"


def commands() -> dict[str, list[str]]:
    hds = shutil.which("hds") or "hds"
    return {
        "python (interpreter)": [sys.executable, "-c", "pass"],
        "the libraries' import": [sys.executable, "-c", LIBRARIES],
        "hds --help": [hds, "--help"],
        "hds validate toy.yaml": [hds, "validate", str(TOY)],
        "hds plan toy.yaml": [hds, "plan", str(TOY)],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args()
    runs: dict[str, list[float]] = {name: [] for name in commands()}
    for _ in range(args.runs):
        for name, words in commands().items():
            started = time.perf_counter()
            subprocess.run(words, check=True, capture_output=True)
            runs[name].append(time.perf_counter() - started)
    medians = {name: statistics.median(times) for name, times in runs.items()}
    bare, libraries = medians["python (interpreter)"], medians["the libraries' import"]
    print(machine_line())
    print(f"median of {args.runs} fresh processes each")
    for name, seconds in medians.items():
        print(
            f"{name:>24}: {seconds:5.2f} s  (+{seconds - bare:4.2f} s over the interpreter, "
            f"{seconds - libraries:+5.2f} s against the libraries' import)"
        )


if __name__ == "__main__":
    main()
