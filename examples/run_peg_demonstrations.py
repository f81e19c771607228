"""Record the five scripted peg-in-hole demonstrations and plot them (paper 2, Figures 3 and 4).

Writes ``peg-demos/*.npz`` (joint-state logs) and ``peg-demonstrations.png`` in the current
folder. Needs the ``hds-tasks`` plugin (``pip install -e ./tasks``).
"""

from pathlib import Path

from hds_tasks.peg_in_hole.plots import plot_demonstrations
from hds_tasks.peg_in_hole.scene import PegScene
from hds_tasks.peg_in_hole.teacher import STRATEGIES, teach


def main() -> None:
    scene = PegScene()
    try:
        logs = [teach(scene, name, seed=index) for index, name in enumerate(STRATEGIES)]
        tips = [scene.arm.forward(scene.tip, log.position)[0] for log in logs]
    finally:
        scene.close()
    for log in logs:
        log.save(Path("peg-demos") / log.metadata["strategy"])
    plot_demonstrations(logs, tips, Path("peg-demonstrations.png"))
    for log in logs:
        print(f"{log.metadata['strategy']}: {len(log.time_s)} samples, {log.duration_s:.1f} s")


if __name__ == "__main__":
    main()
