"""Meshcat drawing helpers: water, plots."""
