"""A `slamperf sweep` folder: its repeats aggregated (mean, std, min, max per figure) per
board x dataset x algorithm, a CSV of those, and one comparison across boards."""

from __future__ import annotations

import csv
import datetime
import html
import json
import math
import os
import statistics
from typing import Dict, List, Tuple

from . import __version__
from .figures import plt, save
from .loader import NotAResultDir, load_run
from .table import row_for

# (key of table.row_for, title, unit, format)
FIGURES = [
    ("fps", "FPS", "1/s", "{:.1f}"),
    ("median_ms", "Median frame", "ms", "{:.2f}"),
    ("ate_rmse_cm", "ATE RMSE", "cm", "{:.2f}"),
    ("rpe_trans_cm", "RPE trans RMSE", "cm", "{:.3f}"),
    ("energy_j_median", "Energy/frame (median)", "J", "{:.4g}"),
    ("power_w_mean", "Mean power", "W", "{:.3g}"),
    ("rss_peak_mb", "Peak RSS", "MB", "{:.1f}"),
]
STATS = ("mean", "std", "min", "max")


def is_sweep_dir(path: str) -> bool:
    return os.path.isfile(os.path.join(path, "sweep.json"))


def _aggregate(values: List[float]) -> Dict[str, float]:
    vals = [v for v in values if isinstance(v, (int, float)) and math.isfinite(v)]
    if not vals:
        return {s: math.nan for s in STATS}
    return {"mean": statistics.fmean(vals), "std": statistics.stdev(vals) if len(vals) > 1 else 0.0,
            "min": min(vals), "max": max(vals)}


def load_groups(sweep_dir: str) -> Tuple[List[dict], List[str]]:
    """One group per board x dataset x alias, in the plan's order; notes on missing repeats."""
    with open(os.path.join(sweep_dir, "sweep.json")) as f:
        record = json.load(f)
    groups: Dict[Tuple[str, str, str], dict] = {}
    notes, used = [], set()
    for job in record.get("jobs", []):
        key = (job["board"], job["dataset"], job["alias"])
        g = groups.setdefault(key, {"board": key[0], "profile": job.get("profile", ""), "dataset": key[1],
                                    "alias": key[2], "plugin": job.get("plugin", ""),
                                    "params": job.get("params", {}), "repeats": 0, "rows": []})
        g["repeats"] += 1
        path = os.path.join(sweep_dir, job["result_dir"])
        try:
            run = load_run(path, used)
        except (NotAResultDir, OSError, ValueError):
            notes.append(f"{job['id']}: no finished result (run `slamperf sweep --resume`)")
            continue
        if job["alias"] not in run.algorithms:
            notes.append(f"{job['id']}: the result has no algorithm {job['alias']}")
            continue
        g["rows"].append(row_for(run, job["alias"]))
    for g in groups.values():
        g["ok"] = sum(1 for r in g["rows"] if r["status"] == "ok")
        g["stats"] = {key: _aggregate([r[key] for r in g["rows"] if r["status"] == "ok"]) for key, *_ in FIGURES}
    return list(groups.values()), notes


def write_csv(groups: List[dict], path: str) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["board", "profile", "dataset", "algorithm", "plugin", "repeats", "ok"]
                   + [f"{key}_{s}" for key, *_ in FIGURES for s in STATS])
        for g in groups:
            w.writerow([g["board"], g["profile"], g["dataset"], g["alias"], g["plugin"], g["repeats"], g["ok"]]
                       + [g["stats"][key][s] for key, *_ in FIGURES for s in STATS])


def comparison_figure(groups: List[dict], out_dir: str):
    """FPS (and energy per frame where measured) of every algorithm on every board, mean with
    the min-max range of its repeats, one panel per dataset."""
    datasets = sorted({g["dataset"] for g in groups})
    boards = list(dict.fromkeys(g["board"] for g in groups))
    aliases = list(dict.fromkeys(g["alias"] for g in groups))
    metrics = [m for m in ("fps", "energy_j_median")
               if any(math.isfinite(g["stats"][m]["mean"]) for g in groups)]
    if not metrics:
        return None
    fig, axes = plt.subplots(len(metrics), len(datasets), squeeze=False,
                             figsize=(max(4.0, 1.2 * len(boards) * len(aliases)) * len(datasets), 3.2 * len(metrics)))
    width = 0.8 / max(1, len(aliases))
    for row, metric in enumerate(metrics):
        title, unit = next((t, u) for k, t, u, _ in FIGURES if k == metric)
        for col, ds in enumerate(datasets):
            ax = axes[row][col]
            for i, alias in enumerate(aliases):
                xs, ys, lo, hi = [], [], [], []
                for b, board in enumerate(boards):
                    g = next((g for g in groups if (g["board"], g["dataset"], g["alias"]) == (board, ds, alias)), None)
                    if g is None or not math.isfinite(g["stats"][metric]["mean"]):
                        continue
                    s = g["stats"][metric]
                    xs.append(b + (i - (len(aliases) - 1) / 2) * width)
                    ys.append(s["mean"])
                    lo.append(s["mean"] - s["min"])
                    hi.append(s["max"] - s["mean"])
                ax.bar(xs, ys, width, yerr=[lo, hi], capsize=3, label=alias)
            ax.set_xticks(range(len(boards)))
            ax.set_xticklabels(boards)
            ax.set_ylabel(f"{title} ({unit})")
            ax.set_title(ds)
            ax.legend(fontsize="small")
    return save(fig, out_dir, "sweep-boards", "Across boards",
                "Mean of the repeats, bars from their minimum to their maximum.")


def _cell(value: float, fmt: str) -> str:
    return "–" if not math.isfinite(value) else fmt.format(value)


def build(sweep_dir: str, out_dir: str) -> str:
    os.makedirs(out_dir, exist_ok=True)
    groups, notes = load_groups(sweep_dir)
    write_csv(groups, os.path.join(out_dir, "sweep.csv"))
    figure = comparison_figure(groups, out_dir)
    head = "".join(f"<th>{html.escape(t)} ({u})<br><small>mean ± std [min, max]</small></th>" for _, t, u, _ in FIGURES)
    rows = []
    for g in groups:
        cells = []
        for key, _, _, fmt in FIGURES:
            s = g["stats"][key]
            cells.append("<td>–</td>" if not math.isfinite(s["mean"]) else
                         f"<td>{_cell(s['mean'], fmt)} ± {_cell(s['std'], fmt)} "
                         f"[{_cell(s['min'], fmt)}, {_cell(s['max'], fmt)}]</td>")
        rows.append(f"<tr><td>{html.escape(g['board'])}<br><small>{html.escape(g['profile'])}</small></td>"
                    f"<td>{html.escape(g['dataset'])}</td><td>{html.escape(g['alias'])}<br><small>"
                    f"{html.escape(g['plugin'])} {html.escape(json.dumps(g['params']))}</small></td>"
                    f"<td>{g['ok']}/{g['repeats']}</td>{''.join(cells)}</tr>")
    page = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>slamperf sweep report</title>",
            "<style>body{font-family:sans-serif}table{border-collapse:collapse}td,th{border:1px solid #ccc;"
            "padding:3px 6px;font-size:90%}</style></head><body>",
            f"<h1>Sweep {html.escape(os.path.abspath(sweep_dir))}</h1>",
            f"<p>Generated {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M UTC} by slamperf report "
            f"{html.escape(__version__)}; repeats that finished ok are aggregated; table as CSV: "
            "<a href='sweep.csv'>sweep.csv</a>.</p>",
            f"<table id='sweep'><tr><th>Board</th><th>Dataset</th><th>Algorithm</th><th>ok/repeats</th>{head}</tr>",
            "".join(rows), "</table>"]
    if figure is not None:
        page.append(f"<h2>{html.escape(figure.title)}</h2><img src='{figure.data_uri()}' alt='{figure.name}'>"
                    f"<p>{html.escape(figure.caption)}</p>")
    if notes:
        page.append("<h2>Notes</h2><ul>" + "".join(f"<li>{html.escape(n)}</li>" for n in notes) + "</ul>")
    page.append("</body></html>")
    index = os.path.join(out_dir, "index.html")
    with open(index, "w") as f:
        f.write("\n".join(page))
    return index
