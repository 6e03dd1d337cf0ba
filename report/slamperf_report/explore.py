"""Reports of `slamperf explore` campaigns: the front of each campaign in the inputs drawn over
its trials, against the plugin's defaults (trial 0) and against any random-search campaign
among the inputs, with the hypervolumes of all fronts measured under one normalisation."""

from __future__ import annotations

import csv
import html
import json
import os
from dataclasses import dataclass, field
from typing import List, Optional

from . import figures
from .figures import plt
from .output_dir import MARKER
from .pareto import pareto_front


@dataclass
class Campaign:
    path: str
    optimizer: str
    seed: int
    objectives: List[dict]
    rows: List[dict] = field(default_factory=list)   # trials.csv rows
    front: dict = field(default_factory=dict)        # front.json

    @property
    def label(self) -> str:
        return f"{os.path.basename(os.path.normpath(self.path))} ({self.optimizer}, seed {self.seed})"


def is_campaign(path: str) -> bool:
    return all(os.path.isfile(os.path.join(path, f)) for f in ("trials.csv", "front.json"))


def campaign_dirs(paths: List[str]) -> List[str]:
    """The campaigns among `paths`: each path itself, or the campaigns directly inside it."""
    found = []
    for p in paths:
        if is_campaign(p):
            found.append(p)
        elif os.path.isdir(p):
            found += [os.path.join(p, d) for d in sorted(os.listdir(p)) if is_campaign(os.path.join(p, d))]
    return found


def load(path: str) -> Campaign:
    with open(os.path.join(path, "front.json"), encoding="utf-8") as f:
        front = json.load(f)
    identity = {}
    try:
        with open(os.path.join(path, "explore.json"), encoding="utf-8") as f:
            identity = json.load(f).get("campaign", {})
    except (OSError, ValueError):
        pass
    with open(os.path.join(path, "trials.csv"), newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    return Campaign(path, identity.get("optimizer", "?"), identity.get("seed", 0), front["objectives"], rows, front)


def _minimised(c: Campaign, row: dict) -> Optional[List[float]]:
    try:
        return [(-1 if o["direction"] == "maximise" else 1) * float(row[o["name"]]) for o in c.objectives]
    except (KeyError, ValueError):
        return None


def hypervolume_2d(points: List[List[float]], ideal: List[float], nadir: List[float], margin: float = 1.1) -> float:
    """Exact 2-D hypervolume of minimised points normalised by ideal/nadir, up to `margin`."""
    span = [n - i if n > i else 1.0 for i, n in zip(ideal, nadir)]
    q = sorted(((p[0] - ideal[0]) / span[0], (p[1] - ideal[1]) / span[1]) for p in points)
    volume, best_y = 0.0, margin
    for x, y in q:
        if x < margin and y < best_y:
            volume += (margin - x) * (best_y - y)
            best_y = y
    return volume


def _feasible(c: Campaign) -> List[List[float]]:
    pts = [_minimised(c, r) for r in c.rows if r.get("status") == "ok"]
    return [p for p in pts if p is not None]


def front_figure(campaigns: List[Campaign], out: str) -> Optional[figures.Figure]:
    objs = campaigns[0].objectives
    if len(objs) < 2:
        return None
    fig, ax = plt.subplots(figsize=(7, 4.5))
    x, y = objs[0]["name"], objs[1]["name"]
    for i, c in enumerate(campaigns):
        pts = _feasible(c)
        colour = f"C{i}"
        if pts:
            sign = [(-1 if o["direction"] == "maximise" else 1) for o in objs[:2]]
            ax.scatter([sign[0] * p[0] for p in pts], [sign[1] * p[1] for p in pts], s=12, alpha=0.35, color=colour)
            front = [pts[k] for k in pareto_front([p[:2] for p in pts])]
            ax.step([sign[0] * p[0] for p in front], [sign[1] * p[1] for p in front], where="post", color=colour,
                    marker="o", label=f"{c.label}: front of {len(pts)} feasible")
        default = c.front.get("default") or {}
        values = default.get("values") or {}
        if i == 0 and values.get(x) is not None and values.get(y) is not None:
            ax.scatter([values[x]], [values[y]], marker="*", s=220, color="black", zorder=5, label="defaults (trial 0)")
    ax.set_xlabel(f"{x} ({objs[0]['unit']}, {objs[0]['direction']}d)")
    ax.set_ylabel(f"{y} ({objs[1]['unit']}, {objs[1]['direction']}d)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return figures.save(fig, out, "explore-front", "Pareto fronts",
                        "Every feasible trial (dots), each campaign's front (line) and the plugin's defaults (star).")


def _front_table(c: Campaign) -> str:
    names = [o["name"] for o in c.objectives]
    params = sorted({k for e in c.front.get("front", []) for k in e.get("params", {})})
    head = "".join(f"<th>{html.escape(n)}</th>" for n in ["trial"] + names + params)
    rows = []
    for e in c.front.get("front", []):
        cells = [str(e["trial"])] + [f"{e['values'].get(n):.6g}" if e["values"].get(n) is not None else "" for n in names]
        cells += [str(e["params"].get(p, "")) for p in params]
        rows.append("<tr>" + "".join(f"<td>{html.escape(v)}</td>" for v in cells) + "</tr>")
    return f"<table><tr>{head}</tr>{''.join(rows)}</table>"


def build(paths: List[str], out: str) -> str:
    """Writes <out>/index.html (and the figure) for the campaigns among `paths`."""
    campaigns = [load(p) for p in campaign_dirs(paths)]
    os.makedirs(out, exist_ok=True)
    fig = front_figure(campaigns, out)
    summary = []
    points = [p for c in campaigns for p in _feasible(c)]
    two_d = points and len(campaigns[0].objectives) == 2
    ideal = [min(p[k] for p in points) for k in range(2)] if two_d else None
    nadir = [max(p[k] for p in points) for k in range(2)] if two_d else None
    random_hv = None
    for c in campaigns:
        hv = hypervolume_2d(_feasible(c), ideal, nadir) if two_d else None
        if c.optimizer == "random" and hv is not None:
            random_hv = hv if random_hv is None else max(random_hv, hv)
        c.shared_hv = hv
    for c in campaigns:
        default = (c.front.get("default") or {}).get("values") or {}
        first = c.objectives[0]["name"]
        best = max((e["values"].get(first) or 0 for e in c.front.get("front", [])), default=None)
        speedup = (f"{best / default[first]:.2f}x the defaults' {first}"
                   if best and default.get(first) and c.objectives[0]["direction"] == "maximise" else "")
        ratio = (f", {c.shared_hv / random_hv:.2f}x random search's"
                 if random_hv and c.shared_hv is not None and c.optimizer != "random" else "")
        hv = f"hypervolume {c.shared_hv:.4f} (shared normalisation){ratio}" if c.shared_hv is not None else \
            f"hypervolume {c.front.get('hypervolume')}"
        summary.append(f"<h2>{html.escape(c.label)}</h2><p>{c.front.get('trials')} trials, "
                       f"{c.front.get('feasible')} feasible; {html.escape(hv)}; best front {html.escape(speedup)}</p>"
                       + _front_table(c))
    if not any(c.optimizer == "random" for c in campaigns):
        summary.append("<p>No random-search campaign among the inputs: run the same command with "
                       "<code>--optimizer random -o OTHER</code> and report both folders to compare.</p>")
    img = f'<img src="{fig.data_uri()}" alt="{html.escape(fig.title)}"><p>{html.escape(fig.caption)}</p>' if fig else ""
    page = (f"<!DOCTYPE html><html><head><meta charset='utf-8'>{MARKER}</head><body>"
            f"<h1>slamperf explore</h1>{img}{''.join(summary)}</body></html>")
    index = os.path.join(out, "index.html")
    with open(index, "w", encoding="utf-8") as f:
        f.write(page)
    return index
