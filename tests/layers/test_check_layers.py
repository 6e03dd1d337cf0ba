"""The layer check itself: each kind of violation on a small tree, and a clean tree passing."""
import os
import tempfile
import unittest

import check_layers


class LayerCheckTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.src = self.tmp.name
        self.write("runner/common/error.h", "#pragma once\n")
        self.write("runner/run/measurement.h", '#include "common/error.h"\n')
        self.write("power/sensor/rail_sensor.h", '#include "common/error.h"\n#include <vector>\n')
        self.write("include/slamperf/plugin.h", "")
        self.write("algorithms/demo/core/demo.h", '#include <slamperf/plugin.h>\n')
        self.write("algorithms/demo/demo.cpp", '#include "demo.h"\n')
        # Both include forms resolve, whichever the tree uses today; the strict case empties it.
        self.saved_legacy = list(check_layers.LEGACY_INCLUDE_ROOTS)
        check_layers.LEGACY_INCLUDE_ROOTS[:] = ["runner", "power", "boards", "tests"]

    def tearDown(self):
        check_layers.LEGACY_INCLUDE_ROOTS[:] = self.saved_legacy
        self.tmp.cleanup()

    def write(self, rel, text):
        path = os.path.join(self.src, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)

    def problems(self):
        return check_layers.check(self.src)

    def test_clean_tree_passes(self):
        self.assertEqual(self.problems(), [])

    def test_upward_include_fails(self):
        self.write("power/sampler/sampler.cpp", '#include "run/measurement.h"\n')
        [p] = self.problems()
        self.assertIn("power/sampler/sampler.cpp:1: power layer includes runner/run/measurement.h", p)

    def test_upward_include_with_top_folder_fails(self):
        self.write("power/sampler/sampler.cpp", '#include "runner/run/measurement.h"\n')
        self.assertEqual(len(self.problems()), 1)

    def test_unplaced_folder_fails(self):
        self.write("power/newsensor/x.cpp", "")
        [p] = self.problems()
        self.assertIn("folder power/newsensor has no layer", p)

    def test_plugin_may_include_the_plugins_common_code(self):
        self.write("algorithms/common/opencl/cl_runtime.h", "")
        self.write("algorithms/demo/cpu/backend.cpp", '#include "algorithms/common/opencl/cl_runtime.h"\n')
        self.assertEqual(self.problems(), [])

    def test_plugins_common_code_sees_only_the_sdk(self):
        self.write("algorithms/common/opencl/cl_runtime.h", '#include "common/error.h"\n')
        [p] = self.problems()
        self.assertIn("plugins' common code includes runner/common/error.h", p)

    def test_plugin_sees_only_itself_and_sdk(self):
        self.write("algorithms/demo/cpu/backend.cpp", '#include "common/error.h"\n#include "demo.h"\n')
        [p] = self.problems()
        self.assertIn("plugin includes runner/common/error.h", p)

    def test_product_code_cannot_include_tests(self):
        self.write("tests/support/helper.h", "")
        self.write("runner/run/x.cpp", '#include "support/helper.h"\n')
        [p] = self.problems()
        self.assertIn("includes test code", p)

    def test_missing_quoted_include_fails(self):
        self.write("runner/run/x.cpp", '#include "run/nothing.h"\n')
        [p] = self.problems()
        self.assertIn("not in the tree", p)

    def test_ambiguous_include_fails(self):
        self.write("runner/sensor/x.h", "")
        self.write("power/sensor/x.h", "")
        self.write("runner/run/y.cpp", '#include "sensor/x.h"\n')
        problems = self.problems()
        self.assertTrue(any("could be any of" in p for p in problems), problems)

    def test_bare_include_fails_once_legacy_roots_are_gone(self):
        self.write("runner/run/x.cpp", '#include "runner/common/error.h"\n')
        self.write("runner/run/y.cpp", '#include "measurement.h"\n')
        check_layers.LEGACY_INCLUDE_ROOTS[:] = []
        problems = self.problems()
        self.assertTrue(all("must name its top folder" in p for p in problems), problems)
        # measurement.h's and rail_sensor.h's "common/error.h", y.cpp's own-folder include
        self.assertEqual(len(problems), 3, problems)


if __name__ == "__main__":
    unittest.main()
