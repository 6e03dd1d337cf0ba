#!/usr/bin/env python3
"""sparse-orb against the dense RGB-D methods, whole plugins on one sequence in one run.

Runs `slamperf run` with sparse-orb (mapping thread), sparse-orb inline (threads=1),
sparse-orb-opencl, kfusion-cpp and opencv-rgbd on the same RGB-D sequence, --rounds times,
and prints each one's compute-only fps (median of the rounds), ATE RMSE and lost frames (of the
first round), then the ratios the plugin is held to: fps against opencv-rgbd, ATE against
opencv-rgbd and kfusion-cpp, and sparse-orb-opencl's time per frame against sparse-orb's.

Without --input it generates the default 640x480 room (300 frames, one 170-degree sweep) with
Kinect noise (`slamperf generate --noise kinect`), where all five track every frame; give a
TUM RGB-D or ICL-NUIM directory, a converted EuRoC sequence or any .spseq with --input to
measure on real data.

  sparse_orb_slam_bench.py [--slamperf BIN] [--input PATH] [--frames N] [--rounds R] [--out DIR]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ALGORITHMS = [  # (plugin, alias, parameters)
    ("sparse-orb", "sparse-orb", []),
    ("sparse-orb", "sparse-orb-inline", ["sparse-orb-inline.threads=1"]),
    ("sparse-orb-opencl", "sparse-orb-opencl", []),
    ("kfusion-cpp", "kfusion-cpp", []),
    ("opencv-rgbd", "opencv-rgbd", []),
]


def fail(message):
    print(f"sparse_orb_slam_bench: {message}", file=sys.stderr)
    sys.exit(2)


def default_slamperf():
    here = os.path.dirname(os.path.abspath(__file__))
    return os.path.join(here, "..", "..", "build", "host", "bin", "slamperf")


def run(command):
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return done.returncode, done.stdout + done.stderr


def last_line(text):
    lines = text.strip().splitlines()
    return lines[-1] if lines else ""


def ratio(a, b):
    return a / b if a is not None and b not in (None, 0) else None


def show(value, fmt):
    return fmt % value if value is not None else "-"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--slamperf", default=default_slamperf(), help="the runner (default: build/host/bin/slamperf)")
    ap.add_argument("--input", help="sequence to run on (default: a generated 640x480 room with Kinect noise)")
    ap.add_argument("--frames", type=int, help="frames to generate (default 300) or to process of --input (default all)")
    ap.add_argument("--rounds", type=int, default=3, help="runs of the whole set; fps is the median (default 3)")
    ap.add_argument("--out", help="keep the sequence and the results here (default: a temporary folder)")
    args = ap.parse_args()
    if args.frames is not None and args.frames < 2:
        fail(f"--frames must be at least 2 (got {args.frames})")
    if args.rounds < 1:
        fail(f"--rounds must be at least 1 (got {args.rounds})")
    if not os.access(args.slamperf, os.X_OK):
        fail(f"--slamperf: {args.slamperf} is not an executable (build the host preset first)")
    if args.input and not os.path.exists(args.input):
        fail(f"--input: {args.input} does not exist")

    if args.out:
        os.makedirs(args.out, exist_ok=True)
        measure(args, args.out)
    else:
        with tempfile.TemporaryDirectory(prefix="sparse-orb-slam-bench-") as out:
            measure(args, out)


def measure(args, out):
    sequence = args.input
    if not sequence:
        sequence = os.path.join(out, "room.spseq")
        if os.path.exists(sequence):
            os.remove(sequence)
        rc, text = run([args.slamperf, "generate", "-o", sequence, "--frames", str(args.frames or 300),
                        "--gt-points", "0", "--noise", "kinect"])
        if rc != 0:
            fail(f"slamperf generate failed (exit {rc}): {last_line(text)}")

    fps = {alias: [] for _, alias, _ in ALGORITHMS}
    first = {}
    for r in range(args.rounds):
        results = os.path.join(out, f"round{r}")
        command = [args.slamperf, "run", "-i", sequence, "-o", results, "--overwrite", "--frame-timeout", "600"]
        if args.frames is not None:
            command += ["--frames", str(args.frames)]
        for plugin, alias, params in ALGORITHMS:
            command += ["-a", f"{plugin}={alias}"]
            for p in params:
                command += ["-p", p]
        rc, text = run(command)
        summary_path = os.path.join(results, "summary.json")
        if not os.path.exists(summary_path):
            fail(f"slamperf run wrote no {summary_path} (exit {rc}): {last_line(text)}")
        with open(summary_path) as f:
            summary = json.load(f)
        for a in summary["algorithms"]:
            alias = a["alias"]
            if a.get("status") == "ok" and a.get("fps"):
                fps[alias].append(a["fps"])
            first.setdefault(alias, a)

    load = os.getloadavg()
    frame_count = args.frames or (300 if not args.input else "all")
    print(f"sparse_orb_slam_bench: {sequence}, {frame_count} frames, {args.rounds} round(s), "
          f"{os.cpu_count()} CPUs, load {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}, "
          f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
    print(f"{'algorithm':<20} {'sensors':<10} {'status':<8} {'ok':>4} {'lost':>4} {'ATE mm':>8} {'fps':>8}")
    median_fps, ate_mm = {}, {}
    for _, alias, _ in ALGORITHMS:
        a = first.get(alias)
        if a is None:
            print(f"{alias:<20} (not in the summary)")
            continue
        frames = a.get("frames") or {}
        ate = (a.get("ate") or {}).get("rmse")
        ate_mm[alias] = ate * 1e3 if isinstance(ate, (int, float)) else None
        median_fps[alias] = statistics.median(fps[alias]) if fps[alias] else None
        sensor_set = a.get("sensor_set") or "-"
        if isinstance(sensor_set, list):
            sensor_set = ",".join(sensor_set)
        status = a.get("status") or "-"
        print(f"{alias:<20} {str(sensor_set):<10} {status:<8} {frames.get('ok', 0):>4} {frames.get('lost', 0):>4} "
              f"{show(ate_mm[alias], '%8.2f'):>8} {show(median_fps[alias], '%8.1f'):>8}")
        if status != "ok" and a.get("error"):
            print(f"{'':<20} {a['error']}")

    print("ratios (goal in brackets):")
    print(f"  fps, sparse-orb / opencv-rgbd:           {show(ratio(median_fps.get('sparse-orb'), median_fps.get('opencv-rgbd')), '%.2f')}  (>= 2)")
    print(f"  fps, sparse-orb-inline / opencv-rgbd:    {show(ratio(median_fps.get('sparse-orb-inline'), median_fps.get('opencv-rgbd')), '%.2f')}")
    print(f"  ATE, opencv-rgbd / sparse-orb:           {show(ratio(ate_mm.get('opencv-rgbd'), ate_mm.get('sparse-orb')), '%.2f')}  (>= 2 on real TUM RGB-D)")
    print(f"  ATE, kfusion-cpp / sparse-orb:           {show(ratio(ate_mm.get('kfusion-cpp'), ate_mm.get('sparse-orb')), '%.2f')}  (>= 2 on real TUM RGB-D)")
    print(f"  time per frame, sparse-orb-opencl / sparse-orb: "
          f"{show(ratio(median_fps.get('sparse-orb'), median_fps.get('sparse-orb-opencl')), '%.2f')}  (<= 1.5)")
    missing = [alias for alias in ("sparse-orb", "opencv-rgbd") if median_fps.get(alias) is None]
    if missing:
        fail(f"no measurement for {', '.join(missing)} (see the table above)")


if __name__ == "__main__":
    main()
