site_name: ars-dist
site_description: Parallel, distributed Augmented Random Search for eco-driving a mixed electric platoon in SUMO
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features: [navigation.sections, content.code.copy]
markdown_extensions: [tables, admonition, toc]
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - Getting started:
      - The quickstart and a run's files: quickstart.md
      - Command line: cli.md
      - Configuration: configuration.md
  - The paper:
      - The scenario, the MDP and what differs: mdp.md
      - ARS and the residual policy: ars.md
      - Seeds and statistics: statistics.md
      - Reproducing the paper: reproducing-the-paper.md
      - Deep-RL baselines: deep-rl-baselines.md
  - Beyond the paper:
      - Corridors and your own network: scenarios.md
      - From OpenStreetMap: osm.md
      - Fleets and contexts: fleets-and-contexts.md
      - ARS on any environment: gymnasium.md
  - Operations:
      - Performance: performance.md
      - Reliability: reliability.md
      - From a laptop to a cluster: cluster.md
      - Architecture: architecture.md
