"""analyze --engines: the same conditions on several physics backends side by side, each with
its own verdicts, and each condition compared between the backends."""

import csv
import unittest

from scipy import stats as scipy_stats

import synthetic
from helpers import TempDirCase, run_tool

NODEV = synthetic.BASE_FINAL
BETTER = [x + 0.5 for x in synthetic.BASE_FINAL]
SAME = [x + 0.003 for x in synthetic.BASE_FINAL]


class Engines(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        for engine, growth in (("ode", BETTER), ("simbody", SAME)):
            synthetic.write_experiment(cls.tmp / engine / "nodev", "nodev", NODEV,
                                       physics=f"physics.{engine}")
            synthetic.write_experiment(cls.tmp / engine / "growth_60", "growth_60", growth,
                                       development="development.growth", grow_until=10,
                                       physics=f"physics.{engine}")
        cls.result = run_tool("analyze.py", cls.tmp / "ode", "--engines", cls.tmp / "simbody",
                              "--out", cls.tmp / "out")
        with open(cls.tmp / "out" / "engines_table.csv", encoding="utf-8") as f:
            cls.rows = {r["condition"]: r for r in csv.DictReader(f)}

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_each_backend_has_its_own_verdict(self):
        growth = self.rows["growth_60"]
        self.assertEqual(growth["physics.ode verdict"], "better than NoDev")
        self.assertEqual(growth["physics.simbody verdict"], "not significant")
        self.assertEqual(self.rows["nodev"]["physics.simbody verdict"], "baseline")
        self.assertAlmostEqual(float(growth["physics.simbody median"]),
                               sorted(SAME)[4] / 2 + sorted(SAME)[5] / 2, places=5)

    def test_backends_are_compared_condition_by_condition(self):
        expected = scipy_stats.mannwhitneyu(SAME, BETTER, alternative="two-sided", method="exact")
        growth = self.rows["growth_60"]
        self.assertEqual(float(growth["physics.simbody vs physics.ode U"]), expected.statistic)
        self.assertAlmostEqual(float(growth["physics.simbody vs physics.ode p"]), expected.pvalue,
                               places=6)

    def test_markdown_table_is_printed(self):
        self.assertIn("| condition | physics.ode: n | median [q25, q75] (m) | verdict | "
                      "physics.simbody: n |", self.result.stdout)
        self.assertIn("| Growth-60 | 10 |", self.result.stdout)
        self.assertTrue((self.tmp / "out" / "engines_table.md").is_file())

    def test_the_same_backend_twice_is_bad_input(self):
        result = run_tool("analyze.py", self.tmp / "ode", "--engines", self.tmp / "ode",
                          "--out", self.tmp / "out2")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--engines", result.stderr)
        self.assertIn("expected results of different physics backends; got physics.ode, "
                      "physics.ode", result.stderr)

    def test_a_folder_without_these_conditions_is_bad_input(self):
        synthetic.write_experiment(self.tmp / "other" / "mr_20", "mr_20", NODEV,
                                   physics="physics.mujoco")
        result = run_tool("analyze.py", self.tmp / "ode", "--engines", self.tmp / "other",
                          "--out", self.tmp / "out3")
        self.assertEqual(result.returncode, 2)
        self.assertIn("expected results of the conditions", result.stderr)


if __name__ == "__main__":
    unittest.main()
