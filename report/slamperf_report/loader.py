"""Loading slamperf result directories, tolerating partial and foreign ones.

A directory is loaded with whatever it has; what is missing or unreadable is recorded in
`RunData.notes` (shown on the page) instead of failing the report. A directory that is not a
slamperf result at all is reported as skipped.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional


class NotAResultDir(Exception):
    """The directory holds none of the files slamperf run writes."""


@dataclass
class AlgorithmRun:
    alias: str
    summary: dict = field(default_factory=dict)   # its block of summary.json (may be empty)
    frames: Dict[str, List[str]] = field(default_factory=dict)  # frames.csv columns of its rows
    estimate: Optional["Trajectory"] = None       # <alias>.tum
    # <alias>.concurrent.csv: phase -> frame it began in -> seconds of work done on the plugin's
    # own threads (outside the timed window)
    concurrent: Dict[str, Dict[int, float]] = field(default_factory=dict)

    def column(self, name: str) -> List[float]:
        return [to_float(v) for v in self.frames.get(name, [])]

    @property
    def status(self) -> str:
        return self.summary.get("status", "unknown (no summary)")


@dataclass
class RunData:
    path: str
    run_id: str                                   # short, unique label of the directory
    manifest: dict = field(default_factory=dict)
    summary: dict = field(default_factory=dict)
    algorithms: Dict[str, AlgorithmRun] = field(default_factory=dict)
    frame_header: List[str] = field(default_factory=list)
    power: Optional["PowerTrace"] = None
    groundtruth: Optional["Trajectory"] = None
    notes: List[str] = field(default_factory=list)

    @property
    def dataset(self) -> str:
        ds = self.manifest.get("dataset", {}) or self.summary.get("dataset", {})
        return os.path.basename(str(ds.get("path", "unknown dataset")))

    @property
    def board(self) -> str:
        m = self.manifest.get("measurements", {}) or {}
        for block in m.values():
            if isinstance(block, dict) and block.get("board"):
                return str(block["board"])
        host = self.manifest.get("host", {})
        return str(host.get("board") or host.get("hostname") or "unknown host")

    @property
    def manifest_hash(self) -> str:
        path = os.path.join(self.path, "manifest.json")
        if not os.path.exists(path):
            return "no manifest"
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()[:12]

    def parameters(self, alias: str) -> dict:
        for a in self.manifest.get("algorithms", []):
            if a.get("alias") == alias:
                return a.get("parameters", {})
        return {}

    def plugin(self, alias: str) -> str:
        for a in self.manifest.get("algorithms", []):
            if a.get("alias") == alias:
                return a.get("plugin", alias)
        return self.algorithms[alias].summary.get("plugin", alias)


@dataclass
class Trajectory:
    t: List[float]                 # seconds
    xyz: List[List[float]]
    quat: List[List[float]]        # qx qy qz qw


@dataclass
class PowerTrace:
    t_ns: List[int]
    rails: Dict[str, List[float]]  # watts per rail, aligned with t_ns


def to_float(v) -> float:
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def read_tum(path: str) -> Trajectory:
    t, xyz, quat = [], [], []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            v = line.replace(",", " ").split()
            if len(v) != 8:
                raise ValueError(f"{path}: expected 8 values per line, got {len(v)}")
            n = [float(x) for x in v]
            t.append(n[0])
            xyz.append(n[1:4])
            quat.append(n[4:8])
    return Trajectory(t, xyz, quat)


def read_power_csv(path: str) -> PowerTrace:
    """power.csv in either long (time, rail, watts) or wide (time, one column per rail) form."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty")
    header = [h.strip() for h in rows[0]]
    lower = [h.lower() for h in header]
    tcol = next((i for i, h in enumerate(lower) if h in ("t_ns", "time_ns", "timestamp_ns", "mono_ns")), None)
    if tcol is None:
        tcol = next((i for i, h in enumerate(lower) if h.endswith("_ns")), 0)
    if "rail" in lower:
        # Long form, as slamperf run writes it: t_ns,rail,value,unit (W, or J for counters).
        rcol = lower.index("rail")
        wcol = next(i for i, h in enumerate(lower) if h in ("value", "power_w", "watts", "w", "value_w", "power"))
        ucol = lower.index("unit") if "unit" in lower else None
        series: Dict[str, Dict[int, float]] = {}
        units: Dict[str, str] = {}
        for r in rows[1:]:
            if len(r) <= max(tcol, rcol, wcol):
                continue
            series.setdefault(r[rcol], {})[int(float(r[tcol]))] = to_float(r[wcol])
            if ucol is not None and len(r) > ucol:
                units[r[rcol]] = r[ucol].strip()
        times = sorted({t for s in series.values() for t in s})
        rails = {}
        for name, s in series.items():
            if units.get(name, "W").upper() == "J":
                s = _counter_to_power(s)  # energy counter: power from its differences
            rails[name] = [s.get(t, math.nan) for t in times]
        return PowerTrace(times, rails)
    # Wide: every other numeric column whose name looks like a rail's power.
    cols = [i for i, h in enumerate(lower) if i != tcol and not h.endswith("_ns")
            and not h.startswith(("latency", "flag", "valid", "sample"))]
    times, rails = [], {header[i]: [] for i in cols}
    for r in rows[1:]:
        if len(r) != len(header):
            continue
        times.append(int(float(r[tcol])))
        for i in cols:
            rails[header[i]].append(to_float(r[i]))
    return PowerTrace(times, rails)


def _counter_to_power(samples: Dict[int, float]) -> Dict[int, float]:
    """Mean power between successive distinct readings of an energy counter (J)."""
    out: Dict[int, float] = {}
    pts = sorted(samples.items())
    last_t, last_e = None, None
    for t, e in pts:
        if last_e is not None and e != last_e and t > last_t:
            out[t] = (e - last_e) / ((t - last_t) * 1e-9) if e >= last_e else math.nan
            last_t, last_e = t, e
        elif last_e is None:
            last_t, last_e = t, e
    return out


def _short_id(path: str, used: set) -> str:
    base = os.path.basename(os.path.normpath(path)) or "run"
    name, k = base, 2
    while name in used:
        name, k = f"{base}-{k}", k + 1
    used.add(name)
    return name


def load_run(path: str, used_ids: set) -> RunData:
    files = {f for f in os.listdir(path)} if os.path.isdir(path) else set()
    if not ({"summary.json", "frames.csv", "manifest.json"} & files):
        raise NotAResultDir(f"{path}: not a slamperf result directory "
                            "(no summary.json, frames.csv or manifest.json)")
    run = RunData(path=path, run_id=_short_id(path, used_ids))
    for name in ("manifest.json", "summary.json"):
        p = os.path.join(path, name)
        if not os.path.exists(p):
            run.notes.append(f"{name} missing (crashed or interrupted run?): using what is there")
            continue
        try:
            with open(p) as f:
                data = json.load(f)
            setattr(run, name.split(".")[0], data)
        except (OSError, json.JSONDecodeError) as e:
            run.notes.append(f"{name} unreadable ({e}); ignored")
    for block in run.summary.get("algorithms", []):
        alias = block.get("alias")
        if alias:
            run.algorithms[alias] = AlgorithmRun(alias, summary=block)
    _load_frames(run)
    _load_keyed_frame_files(run)
    for alias, algo in run.algorithms.items():
        tum = os.path.join(path, f"{alias}.tum")
        if os.path.exists(tum):
            try:
                algo.estimate = read_tum(tum)
            except (OSError, ValueError) as e:
                run.notes.append(f"{alias}.tum unreadable ({e}); trajectory plots skipped")
    for name in ("groundtruth.tum", "gt.tum"):
        p = os.path.join(path, name)
        if os.path.exists(p):
            try:
                run.groundtruth = read_tum(p)
            except (OSError, ValueError) as e:
                run.notes.append(f"{name} unreadable ({e})")
            break
    p = os.path.join(path, "power.csv")
    if os.path.exists(p):
        try:
            run.power = read_power_csv(p)
        except (OSError, ValueError, StopIteration) as e:
            run.notes.append(f"power.csv unreadable ({e}); power plots skipped")
    return run


def _load_frames(run: RunData) -> None:
    p = os.path.join(run.path, "frames.csv")
    if not os.path.exists(p):
        run.notes.append("frames.csv missing: per-frame figures skipped")
        return
    with open(p, newline="") as f:
        reader = csv.reader(f)
        try:
            header = next(reader)
        except StopIteration:
            run.notes.append("frames.csv is empty")
            return
        run.frame_header = header
        bad = 0
        for row in reader:
            if len(row) != len(header):
                bad += 1          # a row cut by a crash: skip it, keep the rest
                continue
            alias = row[0]
            algo = run.algorithms.setdefault(alias, AlgorithmRun(alias))
            for name, value in zip(header, row):
                algo.frames.setdefault(name, []).append(value)
        if bad:
            run.notes.append(f"frames.csv: {bad} incomplete row(s) skipped (interrupted run)")


# Per-frame files beside frames.csv, keyed by algorithm and frame: energy per frame (--power),
# board GPU memory (Tegra nvmap). Their columns join each algorithm's frames.csv columns.
KEYED_FRAME_FILES = ("frame_energy.csv", "gpu_nvmap.csv")


def _join_columns(run: RunData, algo: AlgorithmRun, header: List[str], rows, name: str) -> None:
    """Adds the columns of `rows` (keyed by their `frame` cell) to `algo`'s frames."""
    position = {f: i for i, f in enumerate(algo.frames.get("frame", []))}
    key = header.index("frame")
    for c, column in enumerate(header):
        if column in ("algorithm", "frame"):
            continue
        values = algo.frames.setdefault(column, [""] * len(position))
        for row in rows:
            i = position.get(row[key])
            if i is not None:
                values[i] = row[c]
        if column not in run.frame_header:
            run.frame_header.append(column)
    if rows and not position:
        run.notes.append(f"{name}: no frames.csv rows of {algo.alias} to join")


def _read_csv(path: str):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        return header, [row for row in reader if len(row) == len(header)]


def _load_keyed_frame_files(run: RunData) -> None:
    """Joins <alias>.phases.csv and the files of KEYED_FRAME_FILES into the algorithms' frames."""
    for alias, algo in run.algorithms.items():
        name = f"{alias}.phases.csv"
        p = os.path.join(run.path, name)
        if os.path.exists(p):
            try:
                header, rows = _read_csv(p)
                _join_columns(run, algo, header, rows, name)
            except (OSError, ValueError, StopIteration) as e:
                run.notes.append(f"{name} unreadable ({e}); phase figures skipped")
        name = f"{alias}.concurrent.csv"
        p = os.path.join(run.path, name)
        if os.path.exists(p):
            try:
                header, rows = _read_csv(p)
                col = {h: header.index(h) for h in ("frame", "phase", "seconds")}
                for row in rows:
                    per_frame = algo.concurrent.setdefault(row[col["phase"]], {})
                    frame = int(row[col["frame"]])
                    per_frame[frame] = per_frame.get(frame, 0.0) + float(row[col["seconds"]])
            except (OSError, ValueError, StopIteration) as e:
                run.notes.append(f"{name} unreadable ({e}); concurrent phases not shown")
    for name in KEYED_FRAME_FILES:
        p = os.path.join(run.path, name)
        if not os.path.exists(p):
            continue
        try:
            header, rows = _read_csv(p)
            by_alias: Dict[str, list] = {}
            for row in rows:
                by_alias.setdefault(row[header.index("algorithm")], []).append(row)
            for alias, mine in by_alias.items():
                if alias in run.algorithms:
                    _join_columns(run, run.algorithms[alias], header, mine, name)
        except (OSError, ValueError, StopIteration) as e:
            run.notes.append(f"{name} unreadable ({e}); its per-frame figures skipped")


def load_runs(paths: List[str]):
    """Returns (runs, skipped) where skipped is a list of (path, reason)."""
    runs, skipped, used = [], [], set()
    for p in paths:
        try:
            runs.append(load_run(p, used))
        except NotAResultDir as e:
            skipped.append((p, str(e)))
        except OSError as e:
            skipped.append((p, f"{p}: {e.strerror}"))
    return runs, skipped
