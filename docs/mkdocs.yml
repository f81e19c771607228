site_name: hds
site_description: Programming robots by demonstration with hybrid dynamic systems
docs_dir: pages
site_dir: ../site
strict: true
theme:
  name: material
  font: false  # the system's fonts: nothing fetched from a CDN, the site reads offline
  features:
    - navigation.sections
    - navigation.top
    - navigation.footer
    - toc.follow
    - search.highlight
    - content.code.copy
  palette:
    - media: "(prefers-color-scheme: light)"
      scheme: default
      toggle:
        icon: material/brightness-7
        name: Dark mode
    - media: "(prefers-color-scheme: dark)"
      scheme: slate
      toggle:
        icon: material/brightness-4
        name: Light mode
extra_css:
  - stylesheets/extra.css
hooks:
  - hooks.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          options:
            show_source: false
            show_root_heading: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            docstring_style: sphinx
            filters: ["!^_"]
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - admonition
  - attr_list
  - md_in_html
  - pymdownx.highlight:
      anchor_linenums: true
  - pymdownx.inlinehilite
  - pymdownx.superfences
  - pymdownx.details
nav:
  - Home: index.md
  - Gallery: gallery.md
  - Tutorials:
      - Declare a task in YAML and plan it: tutorials/declare-and-plan.md
      - Peg-in-hole from demonstration with DMPs: tutorials/peg-in-hole-dmp.md
      - The spindle task from demonstration to execution: tutorials/spindle.md
      - Adding force control to a transition: tutorials/force-control.md
      - Your own planar task in YAML: tutorials/planar-task-in-yaml.md
      - "Refinement: let the robot's executions improve the plan": tutorials/refinement.md
      - Your own DEC on the spindle and on a generated task: tutorials/your-own-dec.md
  - How-to guides:
      - Run sweeps on many cores or a cluster: how-to/sweeps.md
      - Train a policy on a declared cell with Gymnasium: how-to/gymnasium.md
      - Learn from demonstrations recorded in ROS bags: how-to/ros-bags.md
      - Look at demonstrations and trials in Foxglove or rviz: how-to/foxglove.md
  - Explanation:
      - Concepts: concepts.md
      - Planar contact formations: planar.md
  - Reference:
      - Task language (YAML): reference/yaml.md
      - Command line: reference/cli.md
      - Python API:
          - Overview: reference/api/index.md
          - "The monitor: ψ and α": reference/api/monitor.md
          - "The planner: ξ": reference/api/planning.md
          - "The controller: φ": reference/api/control.md
          - The hybrid system and its plant: reference/api/runtime.md
          - Automaton and task files: reference/api/automaton.md
          - Task plugins: reference/api/plugins.md
          - The shipped cells from Python: reference/api/cells.md
          - Experiments and the runner: reference/api/experiments.md
          - Errors: reference/api/errors.md
      - Editor support: reference/editor.md
  - Results:
      - Peg-in-hole generalisation: results/peg-generalization.md
      - Spindle insertion (Table 1): results/spindle-table.md
      - Performance: performance.md
