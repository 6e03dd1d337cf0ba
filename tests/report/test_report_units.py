"""Unit tests of the report package: loading partial/foreign result dirs, Pareto fronts,
best-per-column marking, trajectory alignment, and a full page from hand-made runs."""

import json
import math
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.environ.get("SLAMPERF_REPORT_DIR",
                                  os.path.join(os.path.dirname(__file__), "..", "..", "report")))

import numpy as np  # noqa: E402

from slamperf_report.loader import load_runs, read_power_csv  # noqa: E402
from slamperf_report.pareto import pareto_front  # noqa: E402
from slamperf_report.table import best_cells, build_rows  # noqa: E402
from slamperf_report.trajectory import aligned_errors, associate, umeyama_se3  # noqa: E402
from slamperf_report.loader import Trajectory  # noqa: E402
from slamperf_report.page import build  # noqa: E402
from slamperf_report.__main__ import main  # noqa: E402

HEADER = ("algorithm,frame,timestamp_ns,begin_ns,end_ns,duration_s,cpu_s,thread_cpu_s,"
          "heap_bytes,heap_peak_bytes,rss_bytes,gpu_bytes,status,"
          "tx,ty,tz,qx,qy,qz,qw")


def make_run(root, name, alias="algo", n=20, ms=10.0, with_summary=True, crash_row=False,
             power=False, rer_m=None, joined=False):
    """A result folder as `slamperf run` writes it: phases in <alias>.phases.csv and energy per
    frame in frame_energy.csv; with `joined`, both as frames.csv columns (schema_version 2)."""
    d = os.path.join(root, name)
    os.makedirs(d)
    header = HEADER
    if joined:
        header = header.replace("thread_cpu_s,", "thread_cpu_s,phase_tracking_s,")
        header += ",energy_total_j" if power else ""
    with open(os.path.join(d, "frames.csv"), "w") as f:
        f.write(header + "\n")
        for i in range(n):
            b = 1_000_000_000 + i * 33_000_000
            e = b + int(ms * 1e6)
            f.write(f"{alias},{i},{i * 33_000_000},{b},{e},{ms / 1e3},{ms / 1e3},{ms / 1e3},"
                    + (f"{ms / 2e3}," if joined else "")
                    + f"1000,2000,{50 << 20},0,ok,{i * 0.01},0,0,0,0,0,1"
                    + (f",{0.01 * ms}" if power and joined else "") + "\n")
        if crash_row:
            f.write(f"{alias},{n},123,45")  # cut mid-row by a crash
    if not joined:
        with open(os.path.join(d, f"{alias}.phases.csv"), "w") as f:
            f.write("frame,phase_tracking_s\n")
            for i in range(n):
                f.write(f"{i},{ms / 2e3}\n")
        if power:
            with open(os.path.join(d, "frame_energy.csv"), "w") as f:
                f.write("algorithm,frame,energy_A15_j,energy_total_j,energy_resolution_limited\n")
                for i in range(n):
                    f.write(f"{alias},{i},{0.008 * ms},{0.01 * ms},0\n")
    with open(os.path.join(d, f"{alias}.tum"), "w") as f:
        for i in range(n):
            f.write(f"{i * 0.033:.9f} {i * 0.01} 0 0 0 0 0 1\n")
    with open(os.path.join(d, "groundtruth.tum"), "w") as f:
        for i in range(n):
            f.write(f"{i * 0.033:.9f} {i * 0.01 + 0.001} 0 {0.002 * (i % 2)} 0 0 0 1\n")
    if with_summary:
        summary = {"schema_version": 1, "status": "ok",
                   "dataset": {"path": f"/data/{name}.spseq"},
                   "algorithms": [{"alias": alias, "plugin": "noop", "status": "ok",
                                   "frames": {"processed": n, "ok": n, "lost": 0},
                                   "frame_time_s": {"mean": ms / 1e3, "median": ms / 1e3,
                                                    "p95": ms / 1e3, "max": ms / 1e3},
                                   "fps": 1e3 / ms,
                                   "memory": {"heap_peak_bytes": 2000, "rss_peak_bytes": 50 << 20,
                                              "gpu_peak_bytes": 0},
                                   "ate": {"rmse": ms / 1000.0, "n": n}}]}
        if rer_m is not None:
            summary["algorithms"][0]["rer"] = {"mean": rer_m, "median": rer_m, "rmse": rer_m}
        if power:
            summary["algorithms"][0]["energy"] = {
                "scope_total": {"J_per_frame_median": 0.01 * ms, "W_mean": 1.0},
                "dynamic_J": 0.5}
        with open(os.path.join(d, "summary.json"), "w") as f:
            json.dump(summary, f)
        with open(os.path.join(d, "manifest.json"), "w") as f:
            json.dump({"dataset": {"path": f"/data/{name}.spseq"},
                       "algorithms": [{"alias": alias, "plugin": "noop",
                                       "parameters": {"speed": ms}}]}, f)
    if power:
        with open(os.path.join(d, "power.csv"), "w") as f:
            f.write("t_ns,A15,A7\n")
            for k in range(100):
                f.write(f"{1_000_000_000 + k * 7_000_000},{1.5 + 0.1 * (k % 3)},0.3\n")
    return d


class LoaderTest(unittest.TestCase):
    def test_crashed_run_keeps_complete_rows_and_says_what_is_missing(self):
        with tempfile.TemporaryDirectory() as root:
            d = make_run(root, "crashed", with_summary=False, crash_row=True)
            runs, skipped = load_runs([d])
            self.assertEqual(skipped, [])
            run = runs[0]
            self.assertEqual(len(run.algorithms["algo"].frames["frame"]), 20)
            text = " ".join(run.notes)
            self.assertIn("summary.json missing", text)
            self.assertIn("1 incomplete row", text)

    def test_energy_and_phases_files_join_the_frames(self):
        from slamperf_report.figures_compare import _energy_per_frame
        with tempfile.TemporaryDirectory() as root:
            (run,), _ = load_runs([make_run(root, "r", n=6, ms=10.0, power=True)])
            algo = run.algorithms["algo"]
            for column in ("phase_tracking_s", "energy_A15_j", "energy_total_j"):
                self.assertIn(column, run.frame_header)
            self.assertEqual(algo.column("phase_tracking_s"), [0.005] * 6)
            self.assertEqual(list(_energy_per_frame(run, "algo")), [0.1] * 6)

    def test_concurrent_phases_are_summed_by_frame_and_drawn(self):
        from slamperf_report.figures_run import frame_time
        with tempfile.TemporaryDirectory() as root:
            d = make_run(root, "r", n=6, ms=10.0)
            with open(os.path.join(d, "algo.concurrent.csv"), "w") as f:
                f.write("frame,phase,seconds\n2,mapping,0.02\n2,mapping,0.01\n5,mapping,0.04\n")
            (run,), _ = load_runs([d])
            self.assertEqual(run.algorithms["algo"].concurrent, {"mapping": {2: 0.03, 5: 0.04}})
            fig = frame_time(run, os.path.join(root, "out"), 30.0)
            self.assertIsNotNone(fig)
            self.assertIn("concurrent", fig.caption)

    def test_energy_and_phases_in_frames_csv_still_load(self):
        from slamperf_report.figures_compare import _energy_per_frame
        with tempfile.TemporaryDirectory() as root:
            (run,), _ = load_runs([make_run(root, "r", n=6, ms=10.0, power=True, joined=True)])
            self.assertEqual(run.algorithms["algo"].column("phase_tracking_s"), [0.005] * 6)
            self.assertEqual(list(_energy_per_frame(run, "algo")), [0.1] * 6)

    def test_foreign_directory_is_skipped_with_reason(self):
        with tempfile.TemporaryDirectory() as root:
            os.makedirs(os.path.join(root, "photos"))
            runs, skipped = load_runs([os.path.join(root, "photos"), os.path.join(root, "nope")])
            self.assertEqual(runs, [])
            self.assertEqual(len(skipped), 2)
            self.assertIn("not a slamperf result directory", skipped[0][1])

    def test_power_csv_long_and_wide(self):
        with tempfile.TemporaryDirectory() as root:
            long_p = os.path.join(root, "long.csv")
            with open(long_p, "w") as f:
                f.write("t_ns,rail,power_w\n10,A15,1.0\n10,A7,0.5\n20,A15,2.0\n20,A7,0.25\n")
            p = read_power_csv(long_p)
            self.assertEqual(p.t_ns, [10, 20])
            self.assertEqual(p.rails["A15"], [1.0, 2.0])
            runner_p = os.path.join(root, "runner.csv")
            with open(runner_p, "w") as f:
                f.write("t_ns,rail,value,unit\n0,A15,1.5,W\n0,PKG,10.0,J\n"
                        "1000000000,A15,1.5,W\n1000000000,PKG,12.0,J\n")
            p = read_power_csv(runner_p)
            self.assertEqual(p.rails["A15"], [1.5, 1.5])
            self.assertTrue(math.isnan(p.rails["PKG"][0]))
            self.assertAlmostEqual(p.rails["PKG"][1], 2.0)  # 2 J over 1 s
            wide_p = os.path.join(root, "wide.csv")
            with open(wide_p, "w") as f:
                f.write("t_ns,VDD_IN\n5,3.5\n9,3.25\n")
            p = read_power_csv(wide_p)
            self.assertEqual(p.rails["VDD_IN"], [3.5, 3.25])


class ParetoTest(unittest.TestCase):
    def test_front(self):
        pts = [(1, 5), (2, 2), (3, 1), (3, 3), (4, 4), (float("nan"), 0)]
        self.assertEqual(pareto_front(pts), [0, 1, 2])

    def test_duplicates_are_both_on_the_front(self):
        self.assertEqual(pareto_front([(1, 1), (1, 1), (2, 2)]), [0, 1])


class TrajectoryTest(unittest.TestCase):
    def test_umeyama_recovers_rigid_transform(self):
        rng = np.random.default_rng(3)
        x = rng.normal(size=(3, 50))
        a = 0.7
        r = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
        y = r @ x + np.array([[1.0], [2.0], [-0.5]])
        T = umeyama_se3(x, y)
        np.testing.assert_allclose(T[:3, :3], r, atol=1e-12)
        np.testing.assert_allclose(T[:3, 3], [1, 2, -0.5], atol=1e-12)

    def test_association_respects_max_diff(self):
        est = Trajectory([0.0, 1.0, 2.0], [[0, 0, 0]] * 3, [[0, 0, 0, 1]] * 3)
        gt = Trajectory([0.005, 1.02, 1.995], [[0, 0, 0]] * 3, [[0, 0, 0, 1]] * 3)
        ie, ig = associate(est, gt, 0.01)
        self.assertEqual(list(ie), [0, 2])
        self.assertEqual(list(ig), [0, 2])

    def test_errors_use_the_given_alignment(self):
        n = 10
        est = Trajectory([float(i) for i in range(n)], [[i, 0, 0] for i in range(n)], [[0, 0, 0, 1]] * n)
        gt = Trajectory([float(i) for i in range(n)], [[i + 1, 0, 0] for i in range(n)], [[0, 0, 0, 1]] * n)
        shift = [1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
        _, err, _, _ = aligned_errors(est, gt, shift)
        np.testing.assert_allclose(err, 0, atol=1e-12)
        _, err, _, _ = aligned_errors(est, gt, None)  # own SE(3) fit finds the shift too
        np.testing.assert_allclose(err, 0, atol=1e-9)


class PageTest(unittest.TestCase):
    def test_best_cells_and_page(self):
        with tempfile.TemporaryDirectory() as root:
            fast = make_run(root, "fast", alias="fast", ms=5.0, power=True, rer_m=0.0123)
            slow = make_run(root, "slow", alias="slow", ms=20.0)
            runs, skipped = load_runs([fast, slow])
            rows = build_rows(runs)
            best = best_cells(rows)
            self.assertIn((0, "fps"), best)
            self.assertIn((0, "ate_rmse_cm"), best)
            self.assertNotIn((1, "fps"), best)
            out = os.path.join(root, "report")
            index = build(runs, skipped, out)
            with open(index) as f:
                html = f.read()
            self.assertIn("No power data in this run", html)     # the slow run
            self.assertIn('data-key="fps">200.0<', html)         # 1000 / 5 ms
            for name in ("time-fast", "memory-fast", "power-fast", "trajectory-fast",
                         "distributions", "pareto-speed"):
                self.assertTrue(os.path.exists(os.path.join(out, "figures", name + ".png")), name)
                self.assertTrue(os.path.exists(os.path.join(out, "figures", name + ".svg")), name)
            self.assertIn('data-key="rer_mean_cm">1.23<', html)  # 0.0123 m; the slow run has none
            with open(os.path.join(out, "comparison.csv")) as f:
                csv_text = f.read()
            self.assertIn("rer_mean_cm", csv_text.splitlines()[0])
            self.assertIn("fast", csv_text)
            self.assertIn('"{""speed"": 5.0}"', csv_text)


class OutputDirTest(unittest.TestCase):
    """The report folder: refused when not empty, replaced whole with --overwrite, but only
    when it holds an earlier report."""

    def run_main(self, *args):
        import contextlib
        import io
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            rc = main(list(args))
        return rc, err.getvalue()

    def test_an_earlier_report_is_refused_then_replaced_whole(self):
        with tempfile.TemporaryDirectory() as root:
            run = make_run(root, "run-a")
            out = os.path.join(root, "report")
            self.assertEqual(self.run_main(run, "-o", out)[0], 0)
            with open(os.path.join(out, "stale.png"), "w") as f:
                f.write("from an earlier report")
            rc, err = self.run_main(run, "-o", out)
            self.assertEqual(rc, 2)
            self.assertIn(f"output directory '{out}' is not empty; pass --overwrite", err)
            self.assertTrue(os.path.exists(os.path.join(out, "stale.png")))
            rc, err = self.run_main(run, "-o", out, "--overwrite")
            self.assertEqual(rc, 0, err)
            self.assertFalse(os.path.exists(os.path.join(out, "stale.png")))
            self.assertTrue(os.path.exists(os.path.join(out, "index.html")))

    def test_a_folder_the_report_did_not_write_is_never_replaced(self):
        with tempfile.TemporaryDirectory() as root:
            run = make_run(root, "run-a")
            rc, err = self.run_main(run, "-o", run, "--overwrite")  # a typo: the run itself
            self.assertEqual(rc, 2)
            self.assertIn("not replacing it, even with --overwrite", err)
            self.assertTrue(os.path.exists(os.path.join(run, "frames.csv")))
            rc, err = self.run_main(run, "-o", "")
            self.assertEqual(rc, 2)
            self.assertIn("-o ''", err)

    def test_warnings_of_an_algorithm_are_noted(self):
        with tempfile.TemporaryDirectory() as root:
            run = make_run(root, "run-a")
            with open(os.path.join(run, "summary.json")) as f:
                summary = json.load(f)
            summary["algorithms"][0]["warnings"] = [
                {"code": "most_frames_lost", "message": "19 of 20 frames lost"}]
            with open(os.path.join(run, "summary.json"), "w") as f:
                json.dump(summary, f)
            out = os.path.join(root, "report")
            self.assertEqual(self.run_main(run, "-o", out)[0], 0)
            with open(os.path.join(out, "index.html")) as f:
                self.assertIn("algo: warning — 19 of 20 frames lost", f.read())


if __name__ == "__main__":
    unittest.main()
