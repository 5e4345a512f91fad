"""tools/friction_estimate.py's per-step figures on hand-made samples: each against its definition."""

import numpy as np
import pytest

from tests.tools_loader import load_tool

estimate = load_tool("friction_estimate")


def test_per_step_bins_the_predicted_and_measured_friction_over_the_load_and_correlates_the_loaded_samples():
    n = 40
    phase = np.concatenate([np.linspace(0.0, 0.79, n)] * 2)
    load = np.concatenate([np.full(n, 400.0), np.linspace(600.0, 20.0, n)])
    meas = np.concatenate([np.linspace(0.0, 200.0, n), np.full(n, 100.0)])
    pred = 2.0 * meas + 5.0  # perfectly correlated in step 0
    pred[n:] = np.linspace(0.0, 50.0, n)  # step 1: measured constant, no correlation defined
    samples = {
        "time": np.arange(2 * n) * 0.01,
        "stance": np.repeat([0.0, 1.0], n),
        "phase": phase,
        "step": np.repeat([3.0, 4.0], n),
        "load": load,
        "pred": pred,
        "meas": meas,
    }
    rows = estimate.per_step(samples, bins=4)
    assert [r["step"] for r in rows] == [3, 4]
    assert rows[0]["corr"] == pytest.approx(1.0)
    first = rows[0]["bins"][0]  # phase 0-0.2: the samples whose phase lies in [0, 0.2)
    m = phase[:n] < 0.2
    assert first["phase"] == 0.0
    assert first["meas"] == pytest.approx(round(meas[:n][m].mean(), 1))
    assert first["pred_ratio"] == pytest.approx(round(pred[:n][m].mean() / 400.0, 3))
    last = rows[1]["bins"][3]
    m = phase[n:] >= 0.6
    assert last["load"] == pytest.approx(round(load[n:][m].mean(), 1))
    assert last["meas_ratio"] == pytest.approx(round(100.0 / load[n:][m].mean(), 3))
    # Step 1's measured friction does not vary: no correlation.
    assert rows[1]["corr"] is None
