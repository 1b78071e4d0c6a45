# The documentation site: `mkdocs build --strict` (run by .ci/run) or `mkdocs serve`.
site_name: replicate
site_description: Replication of the SPR simulations of Kapadia & Kudrolli
docs_dir: docs
site_dir: results/site
theme:
  name: material
nav:
  - Home: index.md
  - Using the workflow: usage.md
  - Design: design.md
  - The model and its choices: model.md
  - Running on a cluster: cluster.md
  - Performance: performance.md
  - Development: development.md
  - Changelog: changelog.md
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
markdown_extensions:
  - tables
  - toc:
      permalink: true
