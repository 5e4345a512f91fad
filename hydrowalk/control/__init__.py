"""Controller blocks: each a LeafSystem with its config dataclass beside it."""
