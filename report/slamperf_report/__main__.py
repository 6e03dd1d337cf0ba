"""python3 -m slamperf_report <run-dir> [<run-dir> ...] -o <report-dir>"""

from __future__ import annotations

import argparse
import sys

from . import explore, output_dir, sweep
from .loader import load_runs, read_tum
from .page import build


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="slamperf report",
                                 description="HTML report with figures comparing slamperf runs")
    ap.add_argument("runs", nargs="+", help="result directories of slamperf run")
    ap.add_argument("-o", "--output", required=True, help="report directory to write")
    ap.add_argument("--target-fps", type=float, default=30.0,
                    help="frame-rate target line in the time figures (default 30)")
    ap.add_argument("--gt", action="append", default=[], metavar="RUN_DIR=FILE",
                    help="ground truth (TUM) for a run without groundtruth.tum")
    ap.add_argument("--overwrite", action="store_true",
                    help="replace the report directory when it holds an earlier report")
    args = ap.parse_intermixed_args(argv)  # --gt may follow a run directory
    try:
        replacing = output_dir.check(args.output, args.overwrite, args.runs)
    except output_dir.OutputDirError as e:
        print(f"slamperf report: error: {e}", file=sys.stderr)
        return 2
    if len(args.runs) == 1 and sweep.is_sweep_dir(args.runs[0]):  # a `slamperf sweep` folder
        output_dir.replace(args.output)
        print(sweep.build(args.runs[0], args.output))
        return 0
    if explore.campaign_dirs(args.runs):
        output_dir.replace(args.output)
        print(explore.build(args.runs, args.output))
        return 0
    runs, skipped = load_runs(args.runs)
    gt_files = dict(g.split("=", 1) for g in args.gt if "=" in g)
    for run in runs:
        if run.groundtruth is None and run.path in gt_files:
            try:
                run.groundtruth = read_tum(gt_files[run.path])
            except (OSError, ValueError) as e:
                run.notes.append(f"ground truth {gt_files[run.path]} unreadable ({e})")
    for path, reason in skipped:
        print(f"slamperf report: skipped {reason}", file=sys.stderr)
    if not runs:
        print("slamperf report: error: no slamperf result directory among the inputs",
              file=sys.stderr)
        return 1
    for run in runs:
        for note in run.notes:
            print(f"slamperf report: {run.run_id}: {note}", file=sys.stderr)
    if replacing:
        print(f"slamperf report: replacing the earlier report in {args.output} (--overwrite)",
              file=sys.stderr)
    try:
        output_dir.replace(args.output)
    except OSError as e:
        print(f"slamperf report: error: cannot replace {args.output}: {e}", file=sys.stderr)
        return 1
    index = build(runs, skipped, args.output, args.target_fps)
    print(index)
    return 0


if __name__ == "__main__":
    sys.exit(main())
