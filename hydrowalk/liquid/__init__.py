"""Hydrodynamics for partially immersed multibody systems (paper section 4)."""
