"""Settings of the CMA-ES search, shared by the search loop and the problems that configure it."""

import dataclasses


@dataclasses.dataclass
class CmaSettings:
    """CMA-ES settings."""

    sigma0: float = 0.05
    """Initial step size, in the units of the (scaled) parameters."""
    popsize: int = 0
    """Population size; 0 = CMA-ES's default 4 + floor(3 ln N)."""
    max_generations: int = 40
    """Generations per restart."""
    restarts: int = 0
    """IPOP restarts after the first run stops, each doubling the population."""
    seed: int = 1
    """Seed of CMA-ES's sampling; same seed, same run."""
    stop_after: int = 0
    """Stop this invocation once this many generations are done in total (0 = run to the end). The
    checkpoint stays resumable: ``--resume`` with a larger value (or 0) continues the same run."""
    tolfun: float = 1e-9
    """Stop a restart when the fitness range over recent generations is below this."""
    score_start: bool = True
    """Evaluate the start vector once before the first generation and count it as a candidate, so
    the best-so-far (and the reference written) is never worse than the start. Default true."""
