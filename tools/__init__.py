"""Tools of this repository, not of a user's run: the README and docs table generator with the paper's
reference numbers (`python -m tools.results_tables`) and the publishing of a finished sweep into results/
(`python -m tools.publish`). The installed package does not need them."""
