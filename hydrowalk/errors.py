"""The one exception type for bad input: the CLI prints its message as one line."""


class ConfigError(ValueError):
    """Bad user input: a YAML file, a key or a command-line value.

    The message must say where (file and key), what was found and what is allowed,
    on one line, e.g. ``environments/pool.yaml: liquid.density: -3 must be >= 0``.
    """
