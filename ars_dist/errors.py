"""The one error kind the command line reports as the user's: one line on stderr, exit code 2.

Every layer's own input error derives from it (a config key, a run file, a checkpoint, an env factory,
an unreachable cluster, a folder another process writes), so the CLI catches one type, not a list."""


class BadInput(ValueError):
    """An input that cannot run (a path, a flag, a value), named in the message."""
