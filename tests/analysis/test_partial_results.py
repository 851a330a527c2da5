"""Single experiments, partial suites and suites without a baseline are analysed, not crashed on."""

import json

import synthetic
from helpers import TempDirCase, assert_image, read_rows, run_tool


class SingleExperiment(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        synthetic.write_experiment(cls.tmp / "exp", "growth_60", synthetic.BASE_FINAL,
                                   development="development.growth", grow_until=10)
        cls.result = run_tool("analyze.py", cls.tmp / "exp")

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_one_row_without_a_test(self):
        rows = read_rows(self.tmp / "exp" / "analysis" / "results_table.csv")
        self.assertEqual(list(rows), ["growth_60"])
        self.assertEqual(rows["growth_60"]["p_value"], "")

    def test_curves_and_boxplot_are_written(self):
        for stem in ("fitness_curves", "best_run_curves", "final_fitness_selected"):
            assert_image(self, self.tmp / "exp" / "analysis" / f"{stem}.png")
            assert_image(self, self.tmp / "exp" / "analysis" / f"{stem}.pdf")

    def test_missing_robustness_is_said(self):
        self.assertIn("no robustness.csv", self.result.stderr)


class PartialSuite(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        suite = synthetic.write_suite(cls.tmp / "suite", conditions=["nodev", "growth_60"])
        (suite / "mr_60").mkdir()
        (suite / "mr_60" / "experiment.json").write_text(json.dumps({"name": "mr_60"}))
        synthetic.write_experiment(suite / "growth_20", "growth_20", synthetic.BASE_FINAL[:4],
                                   write_summary=False)
        cls.result = run_tool("analyze.py", suite)
        cls.rows = read_rows(suite / "analysis" / "results_table.csv")

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_a_family_figure_needs_two_conditions_of_the_family(self):
        out = self.tmp / "suite" / "analysis"
        assert_image(self, out / "fitness_curves_growth.png")  # growth_20 and growth_60
        self.assertFalse((out / "fitness_curves_mr.png").exists())  # mr_60 has no runs

    def test_unfinished_condition_is_said_and_skipped(self):
        self.assertIn("mr_60: no results yet", self.result.stderr)
        self.assertNotIn("mr_60", self.rows)

    def test_absent_study_conditions_are_listed(self):
        self.assertIn("study conditions without results", self.result.stderr)
        self.assertIn("Growth-120", self.result.stderr)

    def test_condition_without_summary_uses_its_generations(self):
        self.assertIn("growth_20: no summary.csv", self.result.stderr)
        self.assertEqual(int(self.rows["growth_20"]["n"]), 4)

    def test_finished_conditions_are_tested(self):
        self.assertEqual(self.rows["growth_60"]["verdict"], "better than NoDev")

    def test_requested_conditions_that_are_absent_are_said(self):
        result = run_tool("analyze.py", self.tmp / "suite", "--conditions", "nodev,mr_120",
                          "--out", self.tmp / "some")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("mr_120: condition not found", result.stderr)
        self.assertEqual(list(read_rows(self.tmp / "some" / "results_table.csv")), ["nodev"])


class RunsInProgress(TempDirCase):
    def test_empty_summary_falls_back_to_the_curves(self):
        folder = synthetic.write_experiment(self.tmp / "exp", "nodev", [0.5, 0.7])
        (folder / "summary.csv").write_text("run,seed,final_best,best_ever,"
                                            "generation_of_best_ever\n")
        result = run_tool("analyze.py", folder)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("summary.csv lists no finished run", result.stderr)
        rows = read_rows(folder / "analysis" / "results_table.csv")
        self.assertAlmostEqual(float(rows["nodev"]["median"]), 0.6, places=5)


class SuiteWithoutBaseline(TempDirCase):
    def test_no_tests_and_a_note(self):
        synthetic.write_suite(self.tmp / "suite", conditions=["growth_60", "mr_60"],
                              robustness=False)
        result = run_tool("analyze.py", self.tmp / "suite")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("no baseline", result.stderr)
        rows = read_rows(self.tmp / "suite" / "analysis" / "results_table.csv")
        self.assertEqual({r["verdict"] for r in rows.values()}, {""})


if __name__ == "__main__":
    import unittest
    unittest.main()
