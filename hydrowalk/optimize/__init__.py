"""Offline CMA-ES optimization (paper section 6): parallel, checkpointed, resumable."""
