"""The run plot: speed against target, feet against the water surface, liquid forces."""

import io
from pathlib import Path

import numpy as np

from hydrowalk.metrics import FOOT_REST_HEIGHT, character_frame_velocity
from hydrowalk.outputs import write_atomic
from hydrowalk.scenario import Scenario
from hydrowalk.targets import commanded_target, target_at


def plot_run(logs: dict[str, np.ndarray], scenario: Scenario, metrics: dict, path: Path | str) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = logs.get("time", np.zeros(0))
    has_liquid = "buoyancy_force" in logs or "drag_force" in logs
    rows = 3 if has_liquid else 2
    fig, axes = plt.subplots(rows, 1, figsize=(9, 2.6 * rows + 0.6), sharex=True, constrained_layout=True)
    title = f"{metrics.get('diagram', '')} in {metrics.get('environment', '')} — status {metrics.get('status')}"
    if metrics.get("fall_time") is not None:
        title += f" at {metrics['fall_time']:.2f} s ({metrics.get('reason', '')})"
    fig.suptitle(title, fontsize=11)

    ax = axes[0]
    if len(t):
        sag, cor = character_frame_velocity(logs["com_velocity"], logs["heading"])
        targets = np.array([target_at(commanded_target(scenario), x) for x in t])
        ax.plot(t, sag, color="tab:blue", lw=1.2, label="COM sagittal speed")
        ax.plot(t, targets[:, 0], color="tab:blue", lw=1.5, ls="--", label="target sagittal")
        ax.plot(t, cor, color="tab:orange", lw=1.0, alpha=0.8, label="COM coronal speed")
        ax.plot(t, targets[:, 1], color="tab:orange", lw=1.2, ls="--", label="target coronal")
    ax.set_ylabel("speed [m/s]")
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    ax.grid(alpha=0.3)

    ax = axes[1]
    if len(t):
        feet = logs["feet"]
        ax.plot(t, feet[:, 0, 2] - FOOT_REST_HEIGHT, color="tab:green", lw=1.2, label="left foot lift")
        ax.plot(t, feet[:, 1, 2] - FOOT_REST_HEIGHT, color="tab:red", lw=1.2, label="right foot lift")
        if "surface_height_at_root" in logs:
            ax.plot(t, logs["surface_height_at_root"][:, 0], color="tab:cyan", lw=2.0, label="water surface under pelvis")
        ax.plot(t, logs["pelvis"][:, 2], color="0.4", lw=1.0, ls=":", label="pelvis height")
    ax.set_ylabel("height [m]")
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    ax.grid(alpha=0.3)

    if has_liquid:
        ax = axes[2]
        if "buoyancy_force" in logs:
            b = logs["buoyancy_force"].reshape(len(t), -1, 3)
            ax.plot(t, b[:, :, 2].sum(axis=1), color="tab:cyan", lw=1.2, label="buoyancy (vertical) [N]")
        if "drag_force" in logs:
            d = logs["drag_force"].reshape(len(t), -1, 3)
            ax.plot(t, np.linalg.norm(d.sum(axis=1), axis=1), color="tab:purple", lw=1.2, label="|total drag| [N]")
        ax.set_ylabel("liquid force [N]")
        ax.legend(loc="upper right", fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    image = io.BytesIO()
    fig.savefig(image, dpi=110, format=path.suffix.lstrip(".").lower() or "png")
    write_atomic(path, image.getvalue())
    plt.close(fig)
    return path
