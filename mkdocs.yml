site_name: forceguard
site_description: Safety-assessed position/force controllers for industrial manipulators
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  _hooks/
  generated/

theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy

hooks:
  - docs/_hooks/generate.py

markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: [docs]
      check_paths: true

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            extensions:
              - docs/_hooks/rst_roles.py:RstRoles
            docstring_style: google
            heading_level: 3
            show_root_heading: true
            show_root_full_path: false
            show_source: false
            show_signature_annotations: true
            separate_signature: true
            merge_init_into_class: true
            members_order: source
            filters: ["!^_"]
            show_if_no_docstring: true

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Guide:
      - Robot models: robots.md
      - Control schemes: schemes.md
      - The paper's experiments: experiments.md
      - Tasks: tasks.md
      - Monitors and the guard: monitors.md
      - Fault injection: faults.md
      - Safety records: records.md
      - Fault-tree analysis: fta.md
      - PL verification: pl.md
      - Hazard-trace tests: trace.md
      - The safety report: report.md
  - Reference:
      - CLI: cli.md
      - controllers: api/controllers.md
      - monitors: api/monitors.md
      - sim: api/sim.md
      - safety: api/safety.md
  - Architecture: architecture.md
  - Performance: performance.md
  - Changelog: changelog.md
