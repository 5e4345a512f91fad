"""hydrowalk: physics-based walking of a humanoid partially immersed in liquid, on Drake."""

__version__ = "0.2.0"
