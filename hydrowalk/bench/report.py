"""``hydrowalk report``: docs/RESULTS.md and its figures from the bench JSON files.

Every number in the report comes from ``bench/results/performance.json`` and
``bench/results/envelope.json`` (the full sweep; ``envelope_quick.json`` when there is no
full sweep), whose cells of a sweep give way to those of a newer ``envelope_partial.json``
(``hydrowalk envelope --sweeps ...``); cells that failed stay in as failures.
"""

import json
from pathlib import Path

import numpy as np

from hydrowalk.errors import ConfigError

PAPER_CLAIMS = [
    ("Sagittal speed range, any water height", "0.2–0.8 m/s", "sagittal"),
    ("Sagittal speed range, water below the knee", "up to 1.0 m/s", "sagittal_knee"),
    ("Coronal speed range, any water height (at 0.6 m/s)", "−0.1 to 0.1 m/s", "coronal"),
    ("Coronal speed range, below the knee", "−0.2 to 0.2 m/s", "coronal_knee"),
    ("Liquid density", "up to 1.5× water", "density"),
    ("Liquid viscosity", "up to 3× water", "viscosity"),
    ("5 kg ball pushes", "up to 6 m/s", "push"),
    ("Real time with water at the hips", "≥ 27 fps (about real time)", "realtime"),
]
HEIGHT_CLAIM = ("Sagittal speed range in {h:g} m of water", "0.2–0.8 m/s")
"""The paper's speed range holds at every water height: one row per measured height."""
KNEE = 0.5
"""Water heights at or below this count as 'below the knee' (the Bip's knee is at about 0.5 m) [m]."""


def _passing_range(rows: list[dict], key: str, heights: list[float]) -> str:
    """Contiguous range of ``key`` values passing (all seeds) at every height in ``heights``."""
    if not rows:
        return "not measured"
    values = sorted({r[key] for r in rows})
    ok = [v for v in values if all(any(r[key] == v and r["height"] == h and r["passed_all"] for r in rows) for h in heights)]
    if not ok:
        return "none passed"
    return f"{min(ok):g} to {max(ok):g} m/s" + ("" if len(ok) == len(values) or _contiguous(values, ok) else " (with gaps)")


def _contiguous(values: list[float], ok: list[float]) -> bool:
    idx = [values.index(v) for v in ok]
    return idx == list(range(idx[0], idx[-1] + 1))


def heatmap(rows: list[dict], value: str, path: Path, title: str, fmt: str, vmax: float | None = None, xlabel: str = "target sagittal speed [m/s]") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    speeds = sorted({r["speed"] for r in rows})
    heights = sorted({r["height"] for r in rows})
    grid = np.full((len(heights), len(speeds)), np.nan)
    for r in rows:
        v = r.get(value)
        if v is not None:
            grid[heights.index(r["height"]), speeds.index(r["speed"])] = v
    fig, ax = plt.subplots(figsize=(1.0 + 0.55 * len(speeds), 1.0 + 0.5 * len(heights)), constrained_layout=True)
    im = ax.imshow(grid, origin="lower", aspect="auto", cmap="RdYlGn_r", vmin=0.0, vmax=vmax)
    ax.set_xticks(range(len(speeds)), [f"{s:g}" for s in speeds])
    ax.set_yticks(range(len(heights)), [f"{h:g}" for h in heights])
    ax.set_xlabel(xlabel)
    ax.set_ylabel("water height [m]")
    ax.set_title(title, fontsize=10)
    for i in range(len(heights)):
        for j in range(len(speeds)):
            if not np.isnan(grid[i, j]):
                ax.text(j, i, format(grid[i, j], fmt), ha="center", va="center", fontsize=7)
    fig.colorbar(im, ax=ax, shrink=0.8)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def push_curves(results: list[dict], path: Path, speed: float = 5.4) -> bool:
    """The paper's figure 4 (bottom) redone: sagittal speed minus target after a 5 kg ball,
    one panel per water height, one colour per direction the ball came from, a cross where a
    run fell."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    chosen = [r for r in results if r["cell"]["sweep"] == "push" and dict(map(tuple, r["cell"]["labels"])).get("push_speed") == speed and r.get("series")]
    if not chosen:
        return False
    heights = sorted({dict(map(tuple, r["cell"]["labels"]))["height"] for r in chosen})
    colours = {"front": "tab:blue", "back": "tab:orange", "left": "tab:green", "right": "tab:red"}
    fig, axes = plt.subplots(1, len(heights), figsize=(5.2 * len(heights), 3.6), sharey=True, constrained_layout=True, squeeze=False)
    for ax, h in zip(axes[0], heights, strict=True):
        fallen = {d: 0 for d in colours}
        runs = {d: 0 for d in colours}
        for r in chosen:
            labels = dict(map(tuple, r["cell"]["labels"]))
            if labels["height"] != h:
                continue
            pushes = r["metrics"].get("pushes") or [{}]
            t = np.asarray(r["series"]["time"]) - pushes[0].get("predicted_arrival", 0.0)
            dev = np.asarray(r["series"]["sagittal_speed"]) - r["metrics"]["target_sagittal_speed"]
            colour = colours[labels["direction"]]
            ax.plot(t, dev, lw=0.9, color=colour, alpha=0.8)
            runs[labels["direction"]] += 1
            if r["metrics"].get("status") != "ok":
                fallen[labels["direction"]] += 1
                ax.plot(t[-1], dev[-1], "x", color=colour, ms=7, mew=2)
        for d, colour in colours.items():
            if runs[d]:
                ax.plot([], [], color=colour, label=f"from {d}: {runs[d] - fallen[d]}/{runs[d]} stood")
        ax.axvline(0.0, color="k", lw=0.8)
        ax.axhspan(-0.05, 0.05, color="tab:green", alpha=0.15)
        ax.set_xlim(-2, 12)
        ax.set_xlabel("time after impact [s]")
        ax.set_title(f"{h:g} m of water", fontsize=10)
        ax.legend(fontsize=7, loc="lower right")
    axes[0][0].set_ylabel("sagittal speed − target [m/s]")
    fig.suptitle(f"5 kg ball at {speed:g} m/s, walking at 0.6 m/s (paper figure 4, bottom); × = fell, band = ±0.05 m/s", fontsize=10)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def random_map(results: list[dict], path: Path) -> list[dict]:
    """The randomized envelope as a map of its domain: each run at its water height and sagittal
    target, a dot where it passed and a cross where it failed, coloured by its liquid's drag factor
    (density / 1000 x viscosity), over the domain's outline (faster walks below the knee). Returns
    the points drawn (index, height, speed, drag factor, passed), in the order of ``results``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D

    from hydrowalk.bench.envelope import (
        MAX_DRAG_FACTOR,
        MAX_HEIGHT,
        RANDOM_SPEED_RANGE,
        SHALLOW_HEIGHT,
        SHALLOW_MAX_SPEED,
        random_run_passes,
    )

    points = []
    for r in results:
        labels = dict(map(tuple, r["cell"]["labels"]))
        drag = labels.get("density", 1000.0) / 1000.0 * labels.get("viscosity", 1.0)
        points.append(
            {"index": labels.get("index"), "height": labels["height"], "speed": labels["sagittal"], "drag_factor": drag, "passed": random_run_passes(r["metrics"])}
        )
    fig, ax = plt.subplots(figsize=(6.4, 4.2), constrained_layout=True)
    low, high = RANDOM_SPEED_RANGE
    ax.plot([0.0, SHALLOW_HEIGHT, SHALLOW_HEIGHT, MAX_HEIGHT, MAX_HEIGHT, 0.0, 0.0], [SHALLOW_MAX_SPEED, SHALLOW_MAX_SPEED, high, high, low, low, SHALLOW_MAX_SPEED], color="0.6", lw=1.0, ls="--")
    style = {"vmin": 1.0, "vmax": MAX_DRAG_FACTOR, "cmap": "viridis"}
    ok = [p for p in points if p["passed"]]
    bad = [p for p in points if not p["passed"]]
    sc = ax.scatter([p["height"] for p in ok], [p["speed"] for p in ok], c=[p["drag_factor"] for p in ok], marker="o", s=28, edgecolors="k", linewidths=0.4, **style)
    ax.scatter([p["height"] for p in bad], [p["speed"] for p in bad], c=[p["drag_factor"] for p in bad], marker="X", s=90, edgecolors="tab:red", linewidths=1.2, **style)
    for p in bad:
        ax.annotate(str(p["index"]), (p["height"], p["speed"]), textcoords="offset points", xytext=(5, 4), fontsize=7, color="tab:red")
    fig.colorbar(sc, ax=ax, label="drag factor (density/1000 × viscosity)")
    ax.legend(
        handles=[
            Line2D([], [], marker="o", ls="", color="0.5", markeredgecolor="k", label=f"passed ({len(ok)})"),
            Line2D([], [], marker="X", ls="", color="0.5", markeredgecolor="tab:red", ms=9, label=f"failed ({len(bad)}), run index"),
        ],
        fontsize=8, loc="upper right",
    )
    ax.set_xlim(-0.03, MAX_HEIGHT + 0.03)
    ax.set_xlabel("water height at the start [m]")
    ax.set_ylabel("sagittal target at the start [m/s]")
    ax.set_title("randomized envelope: each 60 s run at its start condition", fontsize=10)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return points


def write_report(results_dir: Path, docs_dir: Path) -> Path:
    perf_path, env_path = results_dir / "performance.json", results_dir / "envelope.json"
    if not env_path.exists():
        env_path = results_dir / "envelope_quick.json"  # the full sweep's file wins when both are there
    if not perf_path.exists() and not env_path.exists():
        raise ConfigError(
            f"{results_dir}: none of performance.json, envelope.json, envelope_quick.json is there;"
            " run 'hydrowalk bench' and 'hydrowalk envelope' first, or pass --results FOLDER"
        )
    perf = json.loads(perf_path.read_text()) if perf_path.exists() else None
    env = json.loads(env_path.read_text()) if env_path.exists() else None
    fig_dir = docs_dir / "results"
    fig_dir.mkdir(parents=True, exist_ok=True)
    lines = ["# hydrowalk results against the paper (section 8.2)", ""]
    lines.append("Generated by `hydrowalk report` from `bench/results/*.json`; regenerate with")
    lines.append("`hydrowalk bench && hydrowalk envelope && hydrowalk report`. Failures stay in as failures.")
    lines.append("A cell passes when the character does not fall and |mean sagittal speed − target| ≤ 0.05 m/s (≤ 5 % above 1 m/s), over all seeds.")
    from hydrowalk.bench.envelope import APPROACH_RATE, APPROACH_SPEED, APPROACH_TIME, approach_time_of

    ramp_start = approach_time_of(env["results"]) if env and env.get("results") else None
    lines.append(
        f"Speed cells walk off at {APPROACH_SPEED:g} m/s and ramp to their targets at {APPROACH_RATE:g} m/s² from t = {ramp_start or APPROACH_TIME:g} s;"
        " speed errors are means over the second half of each run."
    )
    lines.append("")
    from hydrowalk.bench.envelope import summarize

    rows = summarize(env["results"])["rows"] if env and env.get("results") else (env["rows"] if env else [])
    partial = newer_partial_sweep(results_dir, env)
    if partial is not None:
        partial_rows = summarize(partial["results"])["rows"]
        replaced = {r["sweep"] for r in partial_rows}
        rows = [r for r in rows if r["sweep"] not in replaced] + partial_rows
    sag = [r for r in rows if r["sweep"] == "sagittal"]
    cor = [{**r, "speed": r["coronal"]} for r in rows if r["sweep"] == "coronal"]
    liquid = [r for r in rows if r["sweep"] == "liquid"]
    push = [r for r in rows if r["sweep"] == "push"]
    ramp = [r for r in rows if r["sweep"] == "ramp"]
    heights = sorted({r["height"] for r in sag})
    measured = {
        "sagittal": _passing_range(sag, "speed", heights),
        "sagittal_knee": _passing_range(sag, "speed", [h for h in heights if h <= KNEE]),
        "coronal": _passing_range(cor, "speed", sorted({r["height"] for r in cor})),
        "coronal_knee": _passing_range(cor, "speed", [h for h in sorted({r["height"] for r in cor}) if h <= KNEE]),
        "density": ", ".join(f"×{r['density']:g} at {r['height']:g} m: {'pass' if r['passed_all'] else 'FAIL'}" for r in liquid if r["viscosity"] == 1.0) or "not measured",
        "viscosity": ", ".join(f"×{r['viscosity']:g} at {r['height']:g} m: {'pass' if r['passed_all'] else 'FAIL'}" for r in liquid if r["density"] == 1.0) or "not measured",
        "push": _push_limit(push),
        "realtime": _realtime(perf),
    }
    lines += ["| claim | paper | hydrowalk (measured) |", "|---|---|---|"]
    lines += [f"| {name} | {paper} | {measured[key]} |" for name, paper, key in PAPER_CLAIMS[:2]]
    lines += [f"| {HEIGHT_CLAIM[0].format(h=h)} | {HEIGHT_CLAIM[1]} | {_passing_range(sag, 'speed', [h])} |" for h in heights]
    lines += [f"| {name} | {paper} | {measured[key]} |" for name, paper, key in PAPER_CLAIMS[2:]]
    lines.append("")
    if env:
        quick = " (quick subset)" if env.get("quick") else ""
        code = f", code at commit {env['commit']} (fingerprint {env.get('code_fingerprint')})" if env.get("commit") else ""
        lines.append(f"Envelope: diagram `{env['diagram']}`, {env['cells']} runs of {env['duration']:g} s, seeds {env['seeds']}, wall time {env['wall_time'] / 60:.1f} min{quick}{code}.")
        lines += list(env.get("notes", []))
        lines.append("")
    if partial is not None:
        sweeps = sorted(replaced)
        lines.append(
            f"The {' and '.join(sweeps)} {'sweep comes' if len(sweeps) == 1 else 'sweeps come'} from a newer sweep of {'it' if len(sweeps) == 1 else 'those'} alone"
            f" (`envelope_partial.json`: diagram `{partial['diagram']}`, {len(partial['results'])} runs of {partial['duration']:g} s,"
            f" wall time {partial['wall_time'] / 60:.1f} min, code at commit {partial.get('commit')} (fingerprint {partial.get('code_fingerprint')}));"
            " they replace the full sweep's cells of the same sweeps, in the claims above too."
        )
        lines.append("")
    if sag:
        heatmap(sag, "fall_rate", fig_dir / "fall_rate.png", "fall rate (sagittal sweep)", ".2f", 1.0)
        heatmap(sag, "sagittal_speed_error", fig_dir / "speed_error.png", "mean |speed error| [m/s] (a run that fell: until its fall)", ".2f", 0.2)
        lines += ["![fall rate](results/fall_rate.png) ![speed error](results/speed_error.png)", ""]
        lines += _grid_table(sag, "speed", "Sagittal sweep", "target [m/s]")
    if cor:
        heatmap(cor, "fall_rate", fig_dir / "coronal_fall_rate.png", "fall rate (coronal sweep at 0.6 m/s)", ".2f", 1.0, "target coronal speed [m/s]")
        lines += ["![coronal fall rate](results/coronal_fall_rate.png)", ""]
        lines += _grid_table(cor, "speed", "Coronal sweep at 0.6 m/s (passing needs both speed errors ≤ 0.05 m/s)", "coronal target [m/s]", coronal=True)
    if liquid:
        lines += ["## Liquid density and viscosity at 0.6 m/s", "", "| water [m] | density | viscosity | fall rate | speed error [m/s] | pass | statuses (fall times) |", "|---:|---:|---:|---:|---:|---|---|"]
        for r in sorted(liquid, key=lambda r: (r["height"], r["density"], r["viscosity"])):
            lines.append(f"| {r['height']:g} | ×{r['density']:g} | ×{r['viscosity']:g} | {r['fall_rate']:.2f} | {_num(r['sagittal_speed_error'])} | {'✓' if r['passed_all'] else '✗'} | {_statuses(r)} |")
        lines.append("")
    if push:
        lines += ["## 5 kg ball pushes at 0.6 m/s (impact at half time)", "", "| water [m] | ball speed [m/s] | from | fall rate | max speed deviation [m/s] | steps to recover (per seed) | pass |", "|---:|---:|---|---:|---:|---|---|"]
        for r in sorted(push, key=lambda r: (r["height"], r["push_speed"], r["direction"])):
            steps = ", ".join("—" if s is None else str(s) for s in (r.get("steps_to_recover") or []))
            lines.append(f"| {r['height']:g} | {r['push_speed']:g} | {r['direction']} | {r['fall_rate']:.2f} | {_num(r.get('max_speed_deviation_after_push'))} | {steps} | {'✓' if r['passed_all'] else '✗'} |")
        lines += ["", "Steps to recover: steps after the impact until one whose mean speed is back within 0.05 m/s of target; — = not recovered before the run ended or fell.", ""]
    if env and push_curves(env.get("results", []), fig_dir / "push_5.4.png"):
        lines += ["![push recovery](results/push_5.4.png)", ""]
    if ramp:
        lines += ["## Water-to-dry transition on the pool ramp (ablation)", "",
                  "Each paper block swapped back to its Coros 2010 baseline, per water height: [PAPER.md](PAPER.md) (ablation table). Here the whole stacks on the pool ramp:", "", "| diagram | fall rate | speed error [m/s] | recovery steps | statuses |", "|---|---:|---:|---:|---|"]
        for r in ramp:
            err = "—" if r["sagittal_speed_error"] is None else f"{r['sagittal_speed_error']:.3f}"
            lines.append(f"| {r['diagram']} | {r['fall_rate']:.2f} | {err} | {r['recovery_steps']:.1f} | {', '.join(r['statuses'])} |")
        lines.append("")
    lines += random_section(results_dir, fig_dir)
    if perf:
        from hydrowalk.bench.performance import markdown_table

        lines += ["## Performance (`hydrowalk bench`)", ""]
        if perf.get("commit"):
            lines += [f"Measured at commit {perf['commit']}.", ""]
        lines += [markdown_table(perf)]
    out = docs_dir / "RESULTS.md"
    out.write_text("\n".join(lines) + "\n")
    return out


def newer_partial_sweep(results_dir: Path, full: dict | None) -> dict | None:
    """``envelope_partial.json`` (a sweep of some of the grid's sweeps) when it holds runs and is
    newer than the full sweep ``full``: made by the code as it is while the full sweep was not, or
    at a later commit. None otherwise."""
    from hydrowalk.bench.envelope import code_fingerprint

    path = results_dir / "envelope_partial.json"
    if not path.exists():
        return None
    partial = json.loads(path.read_text())
    if not partial.get("results"):
        return None
    if full is None or not full.get("results"):
        return partial
    current = code_fingerprint()
    if partial.get("code_fingerprint") == current != full.get("code_fingerprint"):
        return partial
    return partial if _commit_time(partial.get("commit")) > _commit_time(full.get("commit")) else None


def _commit_time(commit: str | None) -> int:
    """Commit time [s since the epoch] of ``commit`` in the checkout the package runs from; 0 when
    unknown (no git, or a commit not in this history)."""
    import subprocess

    if not commit:
        return 0
    root = Path(__file__).resolve().parents[2]
    try:
        out = subprocess.run(
            ["git", "-C", str(root), "log", "-1", "--format=%ct", commit.removesuffix("+changes"), "--"],
            capture_output=True, text=True, check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return 0
    return int(out) if out.isdigit() else 0


def random_section(results_dir: Path, fig_dir: Path | None = None) -> list[str]:
    """The randomized envelope's summary (judged again from its runs' metrics), or nothing
    without one: of the ``envelope_random_*.json`` in the folder, a whole sweep before a
    selection of its runs (``..._runs_...``), one made by the code as it is (the same code
    fingerprint) before older ones, then the one of the newest commit, the most runs and the
    lower rng seed. With ``fig_dir``, its map (``random_map``) goes to ``fig_dir/random_envelope.png``."""
    from hydrowalk.bench.envelope import code_fingerprint, summarize_random

    current = code_fingerprint()
    docs = []
    for path in sorted(results_dir.glob("envelope_random_*.json")):
        doc = json.loads(path.read_text())
        if doc.get("results"):
            key = ("_runs_" not in path.name, doc.get("code_fingerprint") == current, _commit_time(doc.get("commit")), len(doc["results"]), -doc.get("rng_seed", 0))
            docs.append((key, doc))
    if not docs:
        return []
    doc = max(docs, key=lambda entry: entry[0])[1]
    r = summarize_random(doc["results"])
    low, high = r["pass_rate_95"]
    lines = ["## Randomized envelope (`hydrowalk envelope --random`)", ""]
    lines.append(
        f"{r['passed']} of {r['runs']} runs passed ({100 * r['pass_rate']:.1f} %, Wilson 95 % interval {100 * low:.1f}–{100 * high:.1f} %):"
        f" diagram `{doc['diagram']}`, rng seed {doc['rng_seed']}, {doc['duration']:g} s each,"
        f" {sum(x.get('cell_wall_time', 0.0) for x in doc['results']) / 60:.1f} min of run wall time (this summary's own {doc['wall_time'] / 60:.1f} min: cached runs cost none),"
        f" code at commit {doc.get('commit')} (fingerprint {doc.get('code_fingerprint')}). Domain, events and pass rule: [ROBUSTNESS.md](ROBUSTNESS.md)."
    )
    lines += ["", "| event | runs | passed |", "|---|---:|---:|"]
    lines += [f"| {kind} | {v['runs']} | {v['passed']} |" for kind, v in r["by_event"].items()]
    if r["failures"]:
        lines += ["", "| cause | runs | run index: end time [s] (event) |", "|---|---:|---|"]
        for f in r["failures"]:
            ends = ", ".join(f"{x['index']}: {_num(x['time'], '.1f')} ({x['event']})" for x in f["runs"])
            lines.append(f"| {f['cause']} | {f['count']} | {ends} |")
    lines.append("")
    if fig_dir is not None:
        random_map(doc["results"], fig_dir / "random_envelope.png")
        lines += ["![randomized envelope](results/random_envelope.png)", ""]
    return lines


def _num(v: float | None, fmt: str = ".3f") -> str:
    return "—" if v is None else format(v, fmt)


def _statuses(row: dict) -> str:
    return ", ".join(s if t is None else f"{s} {t:.1f} s" for s, t in zip(row["statuses"], row["fall_times"], strict=True))


def _grid_table(rows: list[dict], key: str, title: str, header: str, coronal: bool = False) -> list[str]:
    """Condition × water height: seeds passed / run, and the mean speed error."""
    values = sorted({r[key] for r in rows})
    heights = sorted({r["height"] for r in rows})
    by = {(r[key], r["height"]): r for r in rows}
    out = [f"### {title}", "", "Each cell: seeds passed / run, mean sagittal" + (" / coronal" if coronal else "") + " speed error [m/s].", ""]
    out += [f"| water [m] \\ {header} | " + " | ".join(f"{v:g}" for v in values) + " |", "|---" * (len(values) + 1) + "|"]
    for h in heights:
        cells = []
        for v in values:
            r = by.get((v, h))
            if r is None:
                cells.append("")
                continue
            passed = r.get("seeds_passed", r["runs"] if r["passed_all"] else 0)
            err = _num(r["sagittal_speed_error"], ".2f") + (f" / {_num(r['coronal_speed_error'], '.2f')}" if coronal else "")
            cells.append(f"{'✓' if r['passed_all'] else '✗'} {passed}/{r['runs']}, {err}")
        out.append(f"| {h:g} | " + " | ".join(cells) + " |")
    return [*out, ""]


def _push_limit(rows: list[dict]) -> str:
    """Per water height: the ball speeds that no seed fell to, per direction the ball came from."""
    if not rows:
        return "not measured"
    parts = []
    for h in sorted({r["height"] for r in rows}):
        here = [r for r in rows if r["height"] == h]
        by_direction = []
        for d in sorted({r["direction"] for r in here}):
            stood = sorted(r["push_speed"] for r in here if r["direction"] == d and r["fall_rate"] == 0)
            by_direction.append(f"{d} " + ("/".join(f"{v:g}" for v in stood) if stood else "none"))
        parts.append(f"{h:g} m, no fall at (m/s): " + ", ".join(by_direction))
    return "; ".join(parts)


def _realtime(perf: dict | None) -> str:
    if not perf:
        return "not measured"
    rows = [r for r in perf["rows"] if r["config"] == "full" and r["water_height"] == 1.0]
    if not rows:
        return "full stack not measured"
    return ", ".join(f"{r['real_time_factor']:.2f}× real time at dt {r['time_step']:g}" for r in rows)
