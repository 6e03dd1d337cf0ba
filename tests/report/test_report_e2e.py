"""End to end, as a person would: generate two sequences, benchmark two algorithms on each
(one run with a simulated ODROID-XU3 power sensor tree), build the report, open it in
headless Chromium, and check that every figure loaded, no console error was logged, and the
table holds the numbers of summary.json."""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest

BIN = os.environ["SLAMPERF_BINARY_DIR"]
SRC = os.environ["SLAMPERF_SOURCE_DIR"]
SLAMPERF = os.path.join(BIN, "bin", "slamperf")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
ENV = dict(os.environ, SLAMPERF_PLUGIN_PATH=os.path.join(BIN, "plugins"),
           OPENCV_OPENCL_DEVICE="disabled")


def sh(*args, **kw):
    r = subprocess.run(list(args), capture_output=True, text=True, env=ENV, timeout=900, **kw)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(args)} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
    return r


def chromium(*args):
    return subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                           "--disable-background-networking", "--enable-logging=stderr", "--v=0",
                           *args], capture_output=True, text=True, timeout=120)


@unittest.skipUnless(CHROMIUM, "chromium not installed (scripts/install-deps.sh installs it)")
class ReportEndToEnd(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="slamperf-report-e2e-")
        t = cls.tmp
        algos = ["-a", "opencv-rgbd", "-a", "kfusion-cpp",
                 "-p", "kfusion-cpp.volume-resolution=128,128,128",
                 "-p", "kfusion-cpp.compute-size-ratio=2"]
        for name, extra in (("room", []), ("noisy", ["--noise", "kinect", "--seed", "2"])):
            sh(SLAMPERF, "generate", "-o", f"{t}/{name}.spseq", "--frames", "40",
               "--size", "320x240", "--gt-points", "20000", *extra)
        # The first run measures power on a simulated XU3 whose values follow the CPU load.
        shutil.copytree(os.path.join(SRC, "boards", "fixtures", "odroid-xu3-mainline"), f"{t}/xu3")
        sim = subprocess.Popen([SLAMPERF, "boards", "simulate", "--board", "odroid-xu3",
                                "--root", f"{t}/xu3", "--duration", "0"], env=ENV,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        try:
            sh(SLAMPERF, "run", "-i", f"{t}/room.spseq", *algos, "--board", "odroid-xu3",
               "--power", "--idle-baseline", "1", "--sysfs-root", f"{t}/xu3", "-o", f"{t}/run-power")
        finally:
            sim.send_signal(signal.SIGTERM)
            sim.wait(timeout=30)
        sh(SLAMPERF, "run", "-i", f"{t}/noisy.spseq", *algos, "-o", f"{t}/run-noisy")
        cls.report = sh(SLAMPERF, "report", f"{t}/run-power", f"{t}/run-noisy", "-o", f"{t}/report")
        cls.index = os.path.join(t, "report", "index.html")

    @classmethod
    def tearDownClass(cls):
        if not os.environ.get("SLAMPERF_KEEP_TEST_TMP"):
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_figure_loads_without_console_errors(self):
        r = chromium("--virtual-time-budget=10000", "--dump-dom", "file://" + self.index)
        self.assertEqual(r.returncode, 0, r.stderr)
        m = re.search(r'data-images="(\d+)" data-broken-images="(\d+)"', r.stdout)
        self.assertIsNotNone(m, "the page's load-time self-check did not run")
        images, broken = int(m.group(1)), int(m.group(2))
        self.assertGreaterEqual(images, 8)   # 4 per run + at least 3 across runs
        self.assertEqual(broken, 0)
        console_errors = [l for l in r.stderr.splitlines()
                          if "CONSOLE" in l and ("Error" in l or "ERROR" in l)]
        self.assertEqual(console_errors, [])
        # The power run has its power figure, the other one says plainly that it has none.
        self.assertIn("power-run-power", r.stdout)
        self.assertIn("No power data in this run", r.stdout)
        self.assertIn("Accuracy vs energy", r.stdout)

    def test_table_holds_the_numbers_of_summary_json(self):
        with open(self.index) as f:
            html = f.read()
        for run in ("run-power", "run-noisy"):
            with open(os.path.join(self.tmp, run, "summary.json")) as f:
                summary = json.load(f)
            for a in summary["algorithms"]:
                row = re.search(r'<tr data-run="%s" data-algorithm="%s".*?</tr>'
                                % (re.escape(run), re.escape(a["alias"])), html, re.S)
                self.assertIsNotNone(row, (run, a["alias"]))
                cells = dict(re.findall(r'data-key="([a-z_0-9]+)">([^<]*)<', row.group(0)))
                self.assertEqual(cells["status"], a["status"])
                self.assertEqual(cells["fps"], f"{a['fps']:.1f}")
                self.assertEqual(cells["ate_rmse_cm"], f"{a['ate']['rmse'] * 100:.2f}")
                self.assertEqual(cells["frames_ok"], f"{a['frames']['ok']:.0f}")
                # kfusion returns its map; the sequences have a ground-truth cloud.
                if a["plugin"] == "kfusion-cpp":
                    self.assertEqual(cells["rer_mean_cm"], f"{a['rer']['mean'] * 100:.2f}")
                if run == "run-power":
                    self.assertEqual(cells["energy_j_median"],
                                     f"{a['energy']['scope_total']['J_per_frame_median']:.4g}")

    def test_figures_exist_as_png_and_svg_and_table_as_csv(self):
        figs = os.path.join(self.tmp, "report", "figures")
        for stem in ("time-run-power", "memory-run-power", "power-run-power",
                     "trajectory-run-power", "trajectory-run-noisy", "distributions",
                     "pareto-speed", "pareto-energy"):
            for ext in ("png", "svg"):
                path = os.path.join(figs, f"{stem}.{ext}")
                self.assertTrue(os.path.getsize(path) > 1000, path)
        with open(os.path.join(self.tmp, "report", "comparison.csv")) as f:
            self.assertEqual(len(f.read().strip().splitlines()), 1 + 4)

    def test_screenshot(self):
        shot = os.path.join(self.tmp, "report.png")
        r = chromium("--window-size=1400,2200", "--virtual-time-budget=10000",
                     "--screenshot=" + shot, "file://" + self.index)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertGreater(os.path.getsize(shot), 50_000)
        keep = os.environ.get("SLAMPERF_REPORT_SCREENSHOT")
        if keep:
            shutil.copy(shot, keep)

    def test_bad_inputs_are_reported_not_fatal(self):
        crashed = os.path.join(self.tmp, "crashed")
        shutil.copytree(os.path.join(self.tmp, "run-noisy"), crashed)
        os.remove(os.path.join(crashed, "summary.json"))
        with open(os.path.join(crashed, "frames.csv"), "a") as f:
            f.write("opencv-rgbd,99,12")  # a row cut by a crash
        foreign = os.path.join(self.tmp, "photos")
        os.makedirs(foreign)
        r = sh(SLAMPERF, "report", crashed, foreign, "-o", os.path.join(self.tmp, "report2"))
        self.assertIn("skipped", r.stderr)
        self.assertIn("not a slamperf result directory", r.stderr)
        with open(os.path.join(self.tmp, "report2", "index.html")) as f:
            html = f.read()
        self.assertIn("summary.json missing", html)
        self.assertIn("incomplete row", html)
        r = subprocess.run([SLAMPERF, "report", foreign, "-o", os.path.join(self.tmp, "r3")],
                           capture_output=True, text=True, env=ENV)
        self.assertEqual(r.returncode, 1)
        self.assertIn("no slamperf result directory", r.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
