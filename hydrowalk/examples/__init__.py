"""Models that hydrowalk did not build, in its liquid: example files (``*.yaml``), their models and runner."""
