"""Figures of one run: time per phase, power and energy, memory, trajectory error."""

from __future__ import annotations

import math
from typing import List, Optional

import matplotlib.pyplot as plt
import numpy as np

from .figures import Figure, save
from .loader import RunData
from .trajectory import aligned_errors

PHASE_PREFIX, PHASE_SUFFIX = "phase_", "_s"


def _phases(run: RunData) -> List[str]:
    return [h for h in run.frame_header if h.startswith(PHASE_PREFIX) and h.endswith(PHASE_SUFFIX)]


def frame_time(run: RunData, out: str, target_fps: float) -> Optional[Figure]:
    algos = [a for a in run.algorithms.values() if a.frames.get("duration_s")]
    if not algos:
        return None
    fig, axes = plt.subplots(len(algos), 1, figsize=(9, 2.6 * len(algos)), squeeze=False)
    phases = _phases(run)
    for ax, algo in zip(axes[:, 0], algos):
        frames = np.asarray(algo.column("frame"))
        total = np.asarray(algo.column("duration_s")) * 1e3
        stack, labels, rest = [], [], total.copy()
        for p in phases:
            v = np.nan_to_num(np.asarray(algo.column(p)) * 1e3)
            if np.any(v > 0):
                stack.append(v)
                labels.append(p[len(PHASE_PREFIX):-len(PHASE_SUFFIX)])
                rest = rest - v
        stack.append(np.clip(rest, 0, None))
        labels.append("other (outside phases)")
        ax.stackplot(frames, *stack, labels=labels, step="mid", alpha=0.85)
        # Work on the plugin's own threads is outside the timed window: a line, not a layer.
        for phase, per_frame in sorted(algo.concurrent.items()):
            v = np.asarray([per_frame.get(int(f), 0.0) for f in frames]) * 1e3
            ax.plot(frames, v, ls=":", lw=1.2, drawstyle="steps-mid",
                    label=f"{phase} (concurrent, by frame begun)")
        ax.axhline(1e3 / target_fps, color="red", ls="--", lw=1, label=f"{target_fps:g} fps target")
        ax.set_title(f"{algo.alias}: time per frame by phase")
        ax.set_xlabel("frame")
        ax.set_ylabel("ms")
        ax.legend(loc="upper right", fontsize=7, ncol=2)
    fig.tight_layout()
    return save(fig, out, f"time-{run.run_id}", "Time per frame, stacked by phase",
                "Timed window = process_once + update_outputs; dashed line: frame-rate target; "
                "dotted: concurrent phases, work on the plugin's own threads by the frame it began in.")


def memory(run: RunData, out: str) -> Optional[Figure]:
    algos = [a for a in run.algorithms.values() if a.frames.get("rss_bytes")]
    if not algos:
        return None
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.2))
    for key, ax, title in (("heap_bytes", axes[0], "heap (algorithm)"),
                           ("rss_bytes", axes[1], "process RSS"),
                           ("gpu_bytes", axes[2], "GPU memory")):
        for algo in algos:
            v = np.asarray(algo.column(key)) / (1024 * 1024)
            if v.size and np.any(np.isfinite(v)):
                ax.plot(np.asarray(algo.column("frame")), v, label=algo.alias)
        ax.set_title(title)
        ax.set_xlabel("frame")
        ax.set_ylabel("MB")
        if ax.lines:
            ax.legend(fontsize=7)
        else:
            ax.text(0.5, 0.5, "not reported", ha="center", va="center", transform=ax.transAxes)
    fig.tight_layout()
    return save(fig, out, f"memory-{run.run_id}", "Memory over the sequence",
                "Heap attributed to the algorithm (runner excluded), process RSS, GPU memory.")


def power(run: RunData, out: str) -> Optional[Figure]:
    if run.power is None or not run.power.t_ns:
        return None
    t0 = run.power.t_ns[0]
    t = (np.asarray(run.power.t_ns) - t0) / 1e9
    energy_cols = [h for h in run.frame_header if h.startswith("energy_") and h.endswith("_j")]
    fig, axes = plt.subplots(2 if energy_cols else 1, 1, figsize=(10, 6 if energy_cols else 3.2),
                             squeeze=False)
    ax = axes[0, 0]
    for rail, w in run.power.rails.items():
        ax.plot(t, w, lw=0.8, label=rail)
    for algo in run.algorithms.values():
        b = np.asarray(algo.column("begin_ns"))
        e = np.asarray(algo.column("end_ns"))
        if b.size == 0:
            continue
        if b.size <= 400:  # individual frames stay visible up to a few hundred
            for bb, ee in zip(b, e):
                ax.axvspan((bb - t0) / 1e9, (ee - t0) / 1e9, color="grey", alpha=0.15, lw=0)
        else:
            ax.axvspan((b[0] - t0) / 1e9, (e[-1] - t0) / 1e9, color="grey", alpha=0.15, lw=0)
        ax.text((b[0] - t0) / 1e9, ax.get_ylim()[1], algo.alias, fontsize=7, va="top")
    ax.set_title("Power per rail (frames shaded)")
    ax.set_xlabel("s since first sample")
    ax.set_ylabel("W")
    ax.legend(fontsize=7, ncol=3)
    if energy_cols:
        ax = axes[1, 0]
        for algo in run.algorithms.values():
            for col in energy_cols:
                v = np.asarray(algo.column(col))
                if v.size and np.any(np.isfinite(v)):
                    ax.plot(np.asarray(algo.column("frame")), v, lw=0.8,
                            label=f"{algo.alias}: {col[len('energy_'):-2]}")
        ax.set_title("Energy per frame per rail")
        ax.set_xlabel("frame")
        ax.set_ylabel("J")
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return save(fig, out, f"power-{run.run_id}", "Power and energy per frame",
                "Raw sensor samples (power.csv) with each frame's timed window shaded; energy "
                "per frame integrated over the window.")


def trajectory(run: RunData, out: str) -> Optional[Figure]:
    if run.groundtruth is None:
        return None
    curves = []
    for algo in run.algorithms.values():
        if algo.estimate is None:
            continue
        alignment = ((algo.summary.get("ate") or {}).get("alignment") or {}).get("matrix")
        res = aligned_errors(algo.estimate, run.groundtruth, alignment)
        if res is not None:
            curves.append((algo.alias, res))
    if not curves:
        return None
    gt = np.asarray(run.groundtruth.xyz).T
    span = gt.max(axis=1) - gt.min(axis=1)
    order = list(np.argsort(-span))  # axes by extent: top view = two largest
    names = "xyz"
    fig = plt.figure(figsize=(12, 7))
    ax_err = fig.add_subplot(2, 1, 1)
    t_first = min(r[0][0] for _, r in curves)
    for alias, (t, err, _, _) in curves:
        ax_err.plot(t - t_first, err * 100, label=alias)
    ax_err.set_title("Absolute trajectory error over time (aligned as in summary.json)")
    ax_err.set_xlabel("s")
    ax_err.set_ylabel("cm")
    ax_err.legend(fontsize=7)
    for k, (a, b, label) in enumerate(((order[0], order[1], "top view"),
                                       (order[0], order[2], "side view"))):
        ax = fig.add_subplot(2, 2, 3 + k)
        ax.plot(gt[a], gt[b], "k-", lw=1.5, label="ground truth")
        for alias, (_, _, pa, _) in curves:
            ax.plot(pa[a], pa[b], lw=1, label=alias)
        ax.set_title(label)
        ax.set_xlabel(f"{names[a]} [m]")
        ax.set_ylabel(f"{names[b]} [m]")
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(fontsize=7)
    fig.tight_layout()
    return save(fig, out, f"trajectory-{run.run_id}", "Trajectory error and top/side views")


def all_for_run(run: RunData, out: str, target_fps: float) -> List[Figure]:
    figs = [frame_time(run, out, target_fps), memory(run, out), power(run, out),
            trajectory(run, out)]
    return [f for f in figs if f is not None]
