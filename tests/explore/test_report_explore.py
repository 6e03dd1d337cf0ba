"""Unit tests of the report's explore page: finding campaigns, the shared-normalisation 2-D
hypervolume, and a page from a hand-made campaign folder."""

import csv
import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.environ.get("SLAMPERF_REPORT_DIR",
                                  os.path.join(os.path.dirname(__file__), "..", "..", "report")))

from slamperf_report import explore  # noqa: E402
from slamperf_report.__main__ import main  # noqa: E402


def make_campaign(path, optimizer, rows):
    os.makedirs(path)
    objectives = [{"name": "fps", "unit": "frames/s", "direction": "maximise"},
                  {"name": "ate", "unit": "m", "direction": "minimise"}]
    with open(os.path.join(path, "trials.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["trial", "status", "reason", "fps", "ate", "param.work", "run_dir"])
        for i, (status, fps, ate) in enumerate(rows):
            w.writerow([i, status, "", fps, ate, 100 * i, f"trials/{i:04d}"])
    front = {"objectives": objectives, "trials": len(rows), "feasible": len(rows), "hypervolume": 1.0,
             "default": {"trial": 0, "values": {"fps": rows[0][1], "ate": rows[0][2]}},
             "front": [{"trial": i, "values": {"fps": r[1], "ate": r[2]}, "params": {"work": str(100 * i)}}
                       for i, r in enumerate(rows) if r[0] == "ok"]}
    with open(os.path.join(path, "front.json"), "w") as f:
        json.dump(front, f)
    with open(os.path.join(path, "explore.json"), "w") as f:
        json.dump({"campaign": {"optimizer": optimizer, "seed": 1}}, f)


class ExploreReport(unittest.TestCase):
    def test_hypervolume_2d(self):
        # Normalised (0, 1) and (1, 0) up to 1.1: two strips of 1.1 x 0.1 overlapping 0.1 x 0.1.
        self.assertAlmostEqual(explore.hypervolume_2d([[0, 4], [2, 0]], [0, 0], [2, 4]), 0.21)
        self.assertAlmostEqual(explore.hypervolume_2d([[0, 4], [2, 0], [1, 2]], [0, 0], [2, 4]), 0.46)

    def test_page_against_defaults_and_random(self):
        with tempfile.TemporaryDirectory() as tmp:
            make_campaign(os.path.join(tmp, "c", "nsga2"), "nsga2",
                          [("ok", 100, 0.02), ("ok", 300, 0.05), ("infeasible", 900, 0.5)])
            make_campaign(os.path.join(tmp, "c", "random"), "random", [("ok", 100, 0.02), ("ok", 150, 0.04)])
            self.assertEqual(len(explore.campaign_dirs([os.path.join(tmp, "c")])), 2)
            out = os.path.join(tmp, "report")
            self.assertEqual(main([os.path.join(tmp, "c"), "-o", out]), 0)
            page = open(os.path.join(out, "index.html")).read()
            self.assertIn("x random search", page)
            self.assertIn("3.00x the defaults", page)
            self.assertTrue(os.path.isfile(os.path.join(out, "figures", "explore-front.png")))


if __name__ == "__main__":
    unittest.main()
