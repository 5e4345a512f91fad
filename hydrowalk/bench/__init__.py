"""Benchmarks: performance and capability, written to JSON (not tests)."""
