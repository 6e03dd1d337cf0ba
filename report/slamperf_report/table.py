"""The comparison table: one row per (run, algorithm), best value per column marked."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from typing import List, Optional

from .loader import RunData


@dataclass
class Column:
    key: str
    title: str
    unit: str
    better: Optional[str]   # "min", "max" or None (not ranked)
    fmt: str = "{:.3g}"


COLUMNS = [
    Column("run", "Run", "", None, "{}"),
    Column("dataset", "Dataset", "", None, "{}"),
    Column("board", "Board", "", None, "{}"),
    Column("algorithm", "Algorithm", "", None, "{}"),
    Column("status", "Status", "", None, "{}"),
    Column("frames_ok", "Frames ok", "", "max", "{:.0f}"),
    Column("frames_lost", "Lost", "", "min", "{:.0f}"),
    Column("fps", "FPS", "1/s", "max", "{:.1f}"),
    Column("median_ms", "Median frame", "ms", "min", "{:.2f}"),
    Column("p95_ms", "p95 frame", "ms", "min", "{:.2f}"),
    Column("ate_rmse_cm", "ATE RMSE", "cm", "min", "{:.2f}"),
    Column("rpe_trans_cm", "RPE trans RMSE", "cm", "min", "{:.3f}"),
    Column("rer_mean_cm", "RER mean", "cm", "min", "{:.2f}"),
    Column("heap_peak_mb", "Peak heap", "MB", "min", "{:.1f}"),
    Column("rss_peak_mb", "Peak RSS", "MB", "min", "{:.1f}"),
    Column("gpu_peak_mb", "GPU mem", "MB", "min", "{:.1f}"),
    Column("energy_j_median", "Energy/frame (median)", "J", "min", "{:.4g}"),
    Column("power_w_mean", "Mean power", "W", "min", "{:.3g}"),
    Column("dynamic_j", "Dynamic energy", "J", "min", "{:.4g}"),
]


def _get(d: dict, *keys, default=math.nan):
    for k in keys:
        if not isinstance(d, dict) or k not in d or d[k] is None:
            return default
        d = d[k]
    return d


def row_for(run: RunData, alias: str) -> dict:
    s = run.algorithms[alias].summary
    mb = 1.0 / (1024 * 1024)
    energy = s.get("energy") or {}
    scope = energy.get("scope_total") or {}
    frames = s.get("frames", {}) or {}
    return {
        "run": run.run_id, "dataset": run.dataset, "board": run.board, "algorithm": alias,
        "plugin": run.plugin(alias), "status": run.algorithms[alias].status,
        "frames_ok": _get(frames, "ok"), "frames_lost": _get(frames, "lost"),
        "fps": _get(s, "fps"),
        "median_ms": _get(s, "frame_time_s", "median") * 1e3,
        "p95_ms": _get(s, "frame_time_s", "p95") * 1e3,
        "ate_rmse_cm": _get(s, "ate", "ape", "rmse") * 100 if "ape" in (s.get("ate") or {})
        else _get(s, "ate", "rmse") * 100,
        "rpe_trans_cm": _get(s, "rpe", "rpe", "trans", "rmse") * 100 if "rpe" in (s.get("rpe") or {})
        else _get(s, "rpe", "trans", "rmse") * 100,
        "rer_mean_cm": _get(s, "rer", "mean") * 100,
        "heap_peak_mb": _get(s, "memory", "heap_peak_bytes") * mb,
        "rss_peak_mb": _get(s, "memory", "rss_peak_bytes") * mb,
        "gpu_peak_mb": _get(s, "memory", "gpu_peak_bytes") * mb,
        "energy_j_median": _get(scope, "J_per_frame_median"),
        "power_w_mean": _get(scope, "W_mean"),
        "dynamic_j": _get(energy, "dynamic_J"),
        "provenance": {
            "manifest": run.manifest_hash, "board": run.board, "dataset": run.dataset,
            "path": run.path, "plugin": run.plugin(alias), "parameters": run.parameters(alias),
        },
    }


def build_rows(runs: List[RunData]) -> List[dict]:
    return [row_for(run, alias) for run in runs for alias in run.algorithms]


def best_cells(rows: List[dict]) -> set:
    """(row index, column key) of the best finite value of every ranked column."""
    best = set()
    for c in COLUMNS:
        if not c.better:
            continue
        vals = [(i, r[c.key]) for i, r in enumerate(rows)
                if isinstance(r[c.key], (int, float)) and math.isfinite(r[c.key])]
        if len(vals) < 2 or len({v for _, v in vals}) < 2:
            continue  # nothing to rank when every value is the same
        target = (min if c.better == "min" else max)(v for _, v in vals)
        best.update((i, c.key) for i, v in vals if v == target)
    return best


def format_cell(c: Column, value) -> str:
    if isinstance(value, float) and not math.isfinite(value):
        return "–"
    try:
        return c.fmt.format(value)
    except (ValueError, TypeError):
        return str(value)


def write_csv(rows: List[dict], path: str) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([c.key + (f"_{c.unit}" if c.unit and not c.key.endswith(c.unit.lower()) else "")
                    for c in COLUMNS] + ["plugin", "manifest_sha256_12", "parameters"])
        for r in rows:
            w.writerow([("" if isinstance(r[c.key], float) and not math.isfinite(r[c.key])
                         else r[c.key]) for c in COLUMNS]
                       + [r["plugin"], r["provenance"]["manifest"],
                          json.dumps(r["provenance"]["parameters"], sort_keys=True)])
