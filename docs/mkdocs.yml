site_name: hds
site_description: Programming robots by demonstration with hybrid dynamic systems
docs_dir: pages
site_dir: ../site
strict: true
theme:
  name: readthedocs
hooks:
  - hooks.py
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
  - admonition
nav:
  - Home: index.md
  - Concepts: concepts.md
  - Planar contact formations: planar.md
  - Tutorials:
      - Declare a task in YAML and plan it: tutorials/declare-and-plan.md
      - Peg-in-hole from demonstration with DMPs: tutorials/peg-in-hole-dmp.md
      - The spindle task from demonstration to execution: tutorials/spindle.md
      - Adding force control to a transition: tutorials/force-control.md
      - Your own planar task in YAML: tutorials/planar-task-in-yaml.md
      - "Refinement: let the robot's executions improve the plan": tutorials/refinement.md
  - How-to guides:
      - Run sweeps on many cores or a cluster: how-to/sweeps.md
      - Train a policy on a declared cell with Gymnasium: how-to/gymnasium.md
      - Learn from demonstrations recorded in ROS bags: how-to/ros-bags.md
      - Look at demonstrations and trials in Foxglove or rviz: how-to/foxglove.md
  - Results:
      - Peg-in-hole generalisation: results/peg-generalization.md
      - Spindle insertion (Table 1): results/spindle-table.md
  - Reference:
      - Task language (YAML): reference/yaml.md
      - Command line: reference/cli.md
      - Editor support: reference/editor.md
  - Performance: performance.md
