"""Assembling the HTML page from the loaded runs, figures and table."""

from __future__ import annotations

import datetime
import json
import os
from typing import List

import jinja2

from . import __version__
from .figures_compare import distributions, scatter_energy, scatter_speed
from .figures_run import all_for_run
from .loader import RunData
from .table import COLUMNS, best_cells, build_rows, format_cell, write_csv


def _provenance_text(r: dict) -> str:
    p = r["provenance"]
    params = json.dumps(p["parameters"], sort_keys=True) if p["parameters"] else "defaults"
    return (f"{r['algorithm']} ({p['plugin']}) in run {r['run']}: dataset {p['dataset']}, "
            f"board {p['board']}, manifest {p['manifest']}, parameters {params}")


def build(runs: List[RunData], skipped, out_dir: str, target_fps: float = 30.0) -> str:
    os.makedirs(out_dir, exist_ok=True)
    rows = build_rows(runs)
    for r in rows:
        r["cells"] = {c.key: format_cell(c, r[c.key]) for c in COLUMNS}
        r["provenance_text"] = _provenance_text(r)
    write_csv(rows, os.path.join(out_dir, "comparison.csv"))

    sections = []
    for run in runs:
        notes = list(run.notes)
        if run.power is None:
            notes.append("No power data in this run (run with --power on a board with sensors, "
                         "or against a simulated sensor tree, to get power and energy figures).")
        if run.groundtruth is None:
            notes.append("No ground truth next to this run: trajectory figures skipped.")
        for algo in run.algorithms.values():
            if algo.status not in ("ok",):
                err = algo.summary.get("error") or "no summary entry"
                notes.append(f"{algo.alias}: status {algo.status} — {err}")
            for w in algo.summary.get("warnings") or []:
                if isinstance(w, dict) and w.get("message"):
                    notes.append(f"{algo.alias}: warning — {w['message']}")
        sections.append({"run": run, "notes": notes,
                         "figures": all_for_run(run, out_dir, target_fps)})

    compare_figures, compare_notes = [], []
    n_algos = sum(len(r.algorithms) for r in runs)
    if n_algos >= 2:
        for f in (distributions(runs, out_dir), scatter_speed(rows, out_dir),
                  scatter_energy(rows, out_dir)):
            if f is not None:
                compare_figures.append(f)
        if not any(f.name == "pareto-energy" for f in compare_figures):
            compare_notes.append("No power data: the accuracy-vs-energy plot needs runs with "
                                 "energy per frame.")
        datasets = {r.dataset for r in runs}
        if len(datasets) > 1:
            compare_notes.append("Runs on different datasets are mixed here: compare accuracy "
                                 "within a dataset (groups are split by dataset). Datasets: "
                                 + ", ".join(sorted(datasets)))

    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(os.path.join(os.path.dirname(__file__), "templates")),
        autoescape=True)
    html = env.get_template("report.html.j2").render(
        generated=datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        version=__version__, runs=runs, skipped=skipped, columns=COLUMNS, rows=rows,
        best=best_cells(rows), compare_figures=compare_figures, compare_notes=compare_notes,
        run_sections=sections)
    index = os.path.join(out_dir, "index.html")
    with open(index, "w") as f:
        f.write(html)
    return index
