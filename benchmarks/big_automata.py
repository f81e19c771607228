"""How big a task file hds reads: generated automata of up to 10^5 states and 10^6 transitions.

For each generated file this runs, as a user would, ``hds validate FILE`` and ``hds plan FILE``
in a fresh process and prints the wall time and the peak memory (resident set size) of each;
and, in the same run and the same way, the baseline of reading the file with PyYAML's fastest
loader and nothing else (``yaml.load(text, Loader=yaml.CSafeLoader)``: no positions, no
validation, no limits), with hds's time as a ratio of it.

Files: ``S states / T transitions`` (every state has one contact and a ring arc to the next, the
rest of its arcs random; 100 demonstrations of 1,000 steps, or fewer for small files, random
walks along the arcs) and a scene of 1,000 fixed parts (generated feature labels, validate
only).

Goals (issue 14): 10^5 states / 10^6 transitions validate and plan in ≤ 10 s and ≤ 2 GB each.

    python benchmarks/big_automata.py [--sizes 5000:45000 100000:1000000] [--seed 7]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml
from bench_header import machine_line


def automaton_file(states: int, transitions: int, rng: np.random.Generator) -> str:
    """A task file of ``states`` states and about ``transitions`` arcs."""
    out_degree = max(1, transitions // states)
    dof = rng.integers(0, 4, size=states)
    lines = ["hds: 1", f"name: big-{states}", "states:"]
    lines += [f"  - {{id: {i}, contacts: [[v{i}, e]], dof: {dof[i]}}}" for i in range(states)]
    lines.append("transitions:")
    successors: list[list[int]] = []
    for i in range(states):
        targets = {(i + 1) % states}
        targets.update(int(j) for j in rng.integers(0, states, size=out_degree - 1) if j != i)
        successors.append(sorted(targets))
        lines += [f"  - [{i}, {j}]" for j in successors[-1]]
    lines.append("demonstrations:")
    demonstrations, steps = (100, 1000) if states >= 10_000 else (20, 200)
    goal = 0
    for d in range(demonstrations):
        path = [0 if d == 0 else int(rng.integers(0, states))]
        for _ in range(steps):
            following = successors[path[-1]]
            path.append(following[int(rng.integers(0, len(following)))])
        goal = path[-1] if d == 0 else goal
        durations = ", ".join(f"{x:.2f}" for x in rng.uniform(0.2, 5.0, size=steps))
        lines += [
            f"  - name: d{d}",
            f"    path: [{', '.join(map(str, path))}]",
            f"    durations: [{durations}]",
        ]
    lines += ["start: 0", f"goal: {goal}"]
    return "\n".join(lines) + "\n"


def scene_file(parts: int) -> str:
    """A scene of ``parts`` fixed rectangles in a row, every label generated."""
    lines = ["hds: 1", f"name: scene-{parts}", "scene:", "  fixed:"]
    for i in range(parts):
        x = 0.05 * i
        corners = [(x, -0.02), (x + 0.04, -0.02), (x + 0.04, -0.01), (x, -0.01)]
        vertices = ", ".join(f"[{a:.3f}, {b:.3f}]" for a, b in corners)
        lines.append(f"    - {{name: p{i}, vertices: [{vertices}]}}")
    lines += [
        "  moving: {vertices: [[-0.01, 0], [0.01, 0], [0.01, 0.02], [-0.01, 0.02]]}",
        "  start: {pose: {x_m: 0.0, y_m: 0.05}}",
        "  goal: {pose: {x_m: 0.02, y_m: -0.01}}",  # resting on the first part
    ]
    return "\n".join(lines) + "\n"


def timed(command: list[str]) -> tuple[float, float]:
    """Wall seconds and peak resident MB of ``command`` in a fresh process (which must
    succeed)."""
    started = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(process.pid, 0)
    elapsed = time.perf_counter() - started
    assert process.stderr is not None
    problem = process.stderr.read().decode()
    process.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise SystemExit(f"{' '.join(command)} exited {code}:\n{problem}")
    return elapsed, usage.ru_maxrss / 1024


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", nargs="+", default=["5000:45000", "100000:1000000"])
    parser.add_argument("--scene-parts", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=7)
    args = parser.parse_args()
    print(machine_line())
    print(f"PyYAML {yaml.__version__} (libyaml: {yaml.__with_libyaml__}); seed {args.seed}")
    hds = [sys.executable, "-m", "hds"]
    baseline = "import sys, yaml; yaml.load(open(sys.argv[1]).read(), Loader=yaml.CSafeLoader)"
    print(
        f"{'file':>26} {'MB':>6} {'validate s':>11} {'MB peak':>8} {'plan s':>7} {'MB peak':>8} "
        f"{'yaml.load s':>12} {'validate/load':>14}"
    )
    rng = np.random.default_rng(args.seed)
    with tempfile.TemporaryDirectory() as folder:
        jobs: list[tuple[str, str, bool]] = []
        for size in args.sizes:
            states, transitions = (int(part) for part in size.split(":"))
            text = automaton_file(states, transitions, rng)
            name = f"{states:,} / {text.count(chr(10) + '  - ['):,}"
            jobs.append((name, text, True))
        jobs.append((f"scene of {args.scene_parts:,} parts", scene_file(args.scene_parts), False))
        for name, text, plans in jobs:
            path = Path(folder) / "task.yaml"
            path.write_text(text)
            validate_s, validate_mb = timed([*hds, "validate", str(path)])
            plan = timed([*hds, "plan", str(path), "-w", "time=1"]) if plans else None
            load_s, _ = timed([sys.executable, "-c", baseline, str(path)])
            plan_text = f"{plan[0]:>7.2f} {plan[1]:>8.0f}" if plan else f"{'—':>7} {'—':>8}"
            print(
                f"{name:>26} {len(text) / 1e6:>6.1f} {validate_s:>11.2f} {validate_mb:>8.0f} "
                f"{plan_text} {load_s:>12.2f} {validate_s / load_s:>13.2f}x"
            )


if __name__ == "__main__":
    main()
