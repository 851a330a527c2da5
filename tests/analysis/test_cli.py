"""`morphodev analyze`: runs the analysis script and passes its exit code through."""

import os
import subprocess
import unittest

import synthetic
from helpers import TempDirCase, assert_image

EXE = os.environ.get("MORPHODEV_EXE", "")


def morphodev(*args):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, timeout=600)


@unittest.skipUnless(EXE, "MORPHODEV_EXE not set to the morphodev program")
class AnalyzeCommand(TempDirCase):
    def setUp(self):
        self.assertTrue(os.path.isfile(EXE), f"{EXE} not built")

    def test_analyses_a_suite(self):
        suite = synthetic.write_suite(self.tmp / "suite", conditions=["nodev", "growth_60"])
        result = morphodev("analyze", suite, "--out", self.tmp / "out", "--baseline", "nodev",
                           "--conditions", "nodev,growth_60", "--curves", "growth_60")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("better than NoDev", result.stdout)
        assert_image(self, self.tmp / "out" / "fitness_curves.png")
        assert_image(self, self.tmp / "out" / "robustness.pdf")

    def test_passes_engines_on(self):
        for engine in ("ode", "simbody"):
            for name in ("nodev", "growth_60"):
                synthetic.write_experiment(self.tmp / engine / name, name, synthetic.BASE_FINAL,
                                           physics=f"physics.{engine}")
        result = morphodev("analyze", self.tmp / "ode", "--engines", self.tmp / "simbody",
                           "--out", self.tmp / "engines_out")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("physics.simbody vs physics.ode: U", result.stdout)
        self.assertTrue((self.tmp / "engines_out" / "engines_table.csv").is_file())

    def test_bad_input_exits_with_2(self):
        result = morphodev("analyze", self.tmp / "nowhere")
        self.assertEqual(result.returncode, 2)
        self.assertIn("no such folder", result.stderr)

    def test_missing_folder_argument_is_a_usage_error(self):
        result = morphodev("analyze")
        self.assertEqual(result.returncode, 2)


if __name__ == "__main__":
    unittest.main()
