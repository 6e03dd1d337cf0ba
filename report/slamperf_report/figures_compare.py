"""Figures across runs: distributions per algorithm (split by dataset and board) and
accuracy-vs-speed / accuracy-vs-energy scatter plots with the Pareto front."""

from __future__ import annotations

import math
from typing import Dict, List, Optional, Tuple

import matplotlib.pyplot as plt
import numpy as np

from .figures import Figure, save
from .loader import RunData
from .pareto import pareto_front
from .trajectory import aligned_errors


def _group_label(run: RunData, alias: str) -> str:
    return f"{alias}\n{run.dataset}\n{run.board}"


def _energy_per_frame(run: RunData, alias: str) -> np.ndarray:
    algo = run.algorithms[alias]
    cols = [h for h in run.frame_header if h.startswith("energy_") and h.endswith("_j")]
    scope = [c for c in cols if "total" in c or "scope" in c]
    for c in scope or cols[:1]:
        v = np.asarray(algo.column(c))
        v = v[np.isfinite(v)]
        if v.size:
            return v
    return np.array([])


def distributions(runs: List[RunData], out: str) -> Optional[Figure]:
    groups: List[Tuple[str, Dict[str, np.ndarray]]] = []
    for run in runs:
        for alias, algo in run.algorithms.items():
            d = {"frame time [ms]": np.asarray(algo.column("duration_s")) * 1e3,
                 "memory RSS [MB]": np.asarray(algo.column("rss_bytes")) / (1024 * 1024),
                 "energy per frame [J]": _energy_per_frame(run, alias)}
            if run.groundtruth is not None and algo.estimate is not None:
                alignment = ((algo.summary.get("ate") or {}).get("alignment") or {}).get("matrix")
                res = aligned_errors(algo.estimate, run.groundtruth, alignment)
                d["ATE [cm]"] = res[1] * 100 if res is not None else np.array([])
            else:
                d["ATE [cm]"] = np.array([])
            groups.append((_group_label(run, alias), d))
    if len(groups) < 1:
        return None
    metrics = ["frame time [ms]", "ATE [cm]", "energy per frame [J]", "memory RSS [MB]"]
    fig, axes = plt.subplots(2, 2, figsize=(max(10, 1.6 * len(groups) * 2), 8))
    for ax, m in zip(axes.flat, metrics):
        data = [(lbl, d[m][np.isfinite(d[m])]) for lbl, d in groups]
        data = [(lbl, v) for lbl, v in data if v.size]
        if not data:
            ax.text(0.5, 0.5, f"no {m.split(' [')[0]} data", ha="center", va="center",
                    transform=ax.transAxes)
            ax.set_title(m)
            ax.set_xticks([])
            continue
        pos = np.arange(1, len(data) + 1)
        vals = [v for _, v in data]
        many = [i for i, v in enumerate(vals) if v.size > 1 and np.ptp(v) > 0]
        if many:
            ax.violinplot([vals[i] for i in many], positions=pos[many], showmedians=True)
        ax.boxplot(vals, positions=pos, widths=0.15, showfliers=False)
        ax.set_xticks(pos)
        ax.set_xticklabels([lbl for lbl, _ in data], fontsize=7)
        ax.set_title(m)
    fig.tight_layout()
    return save(fig, out, "distributions", "Frame time, ATE, energy and memory per algorithm",
                "Violins (distribution over frames/poses) with box plots; one group per "
                "algorithm, dataset and board.")


def _scatter(rows: List[dict], xkey: str, xlabel: str, out: str, name: str, title: str) -> Optional[Figure]:
    pts = [(r[xkey], r["ate_rmse_cm"], f"{r['algorithm']} ({r['run']})") for r in rows
           if all(isinstance(v, (int, float)) and math.isfinite(v) for v in (r[xkey], r["ate_rmse_cm"]))]
    if not pts:
        return None
    fig, ax = plt.subplots(figsize=(7, 5))
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    ax.scatter(xs, ys, zorder=3)
    for x, y, lbl in pts:
        ax.annotate(lbl, (x, y), fontsize=7, xytext=(4, 4), textcoords="offset points")
    front = pareto_front([(x, y) for x, y, _ in pts])
    if front:
        ax.plot([xs[i] for i in front], [ys[i] for i in front], "r-", drawstyle="steps-post",
                lw=1.2, label="Pareto front", zorder=2)
        ax.scatter([xs[i] for i in front], [ys[i] for i in front], s=80, facecolors="none",
                   edgecolors="r", zorder=4)
        ax.legend()
    ax.set_xlabel(xlabel)
    ax.set_ylabel("ATE RMSE [cm]")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return save(fig, out, name, title, "Lower-left is better on both axes; circled points form "
                "the Pareto front.")


def scatter_speed(rows: List[dict], out: str) -> Optional[Figure]:
    return _scatter(rows, "median_ms", "median frame time [ms]", out, "pareto-speed",
                    "Accuracy vs speed")


def scatter_energy(rows: List[dict], out: str) -> Optional[Figure]:
    return _scatter(rows, "energy_j_median", "energy per frame, median [J]", out,
                    "pareto-energy", "Accuracy vs energy")
