site_name: tsc_goda
site_description: Offline traffic-signal control in SUMO with goal-conditioned diffusion data augmentation (GODA)
docs_dir: docs
strict: true
theme:
  name: material
  font: false  # no web fonts fetched: the site reads offline
  features:
    - navigation.sections
    - content.code.copy
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Pipeline and run folders: pipeline.md
  - Scenarios and your own network: scenarios.md
  - Environment: environment.md
  - Controllers: controllers.md
  - Datasets: datasets.md
  - Metrics: metrics.md
  - GODA: goda.md
  - Learners: learners.md
  - Experiments: experiments.md
  - Results: results/README.md
  - Reproducibility: reproducibility.md
  - Benchmarks: benchmarks.md
  - Python API: api.md
  - Changelog: changelog.md
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: ["."]
          options:
            show_source: false
            show_root_heading: true
            members_order: source
            docstring_style: null
hooks:
  - docs/hooks.py
validation:
  nav:
    omitted_files: info
  links:
    not_found: warn
    anchors: warn
    unrecognized_links: warn
