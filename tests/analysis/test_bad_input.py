"""Bad input: a clear message on stderr naming the file, and exit code 2."""

import synthetic
from helpers import TempDirCase, run_tool


class BadInput(TempDirCase):
    def check(self, args, *expected):
        result = run_tool("analyze.py", *args)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        for text in expected:
            self.assertIn(text, result.stderr)
        self.assertNotIn("Traceback", result.stderr)

    def test_missing_folder(self):
        self.check([self.tmp / "nowhere"], str(self.tmp / "nowhere"), "no such folder")

    def test_folder_without_results(self):
        (self.tmp / "empty" / "sub").mkdir(parents=True)
        self.check([self.tmp / "empty"], "no results")

    def test_summary_without_a_column(self):
        folder = self.tmp / "nocol"
        folder.mkdir()
        (folder / "summary.csv").write_text("run,seed,best_ever\n1,2,0.5\n")
        self.check([folder], "summary.csv", "column final_best")

    def test_summary_with_a_word_instead_of_a_number(self):
        folder = self.tmp / "word"
        folder.mkdir()
        (folder / "summary.csv").write_text("run,seed,final_best\n1,2,0.5\n2,3,lots\n")
        self.check([folder], "summary.csv", "line 3", "lots")

    def test_broken_experiment_json(self):
        folder = synthetic.write_experiment(self.tmp / "broken", "nodev", [1.0, 2.0])
        (folder / "experiment.json").write_text("{ not json")
        self.check([folder], "experiment.json", "not valid JSON")

    def test_unknown_baseline(self):
        synthetic.write_suite(self.tmp / "suite", conditions=["nodev", "growth_60"],
                              robustness=False)
        self.check([self.tmp / "suite", "--baseline", "growth_80"], "--baseline", "growth_80")

    def test_no_requested_condition_has_results(self):
        synthetic.write_suite(self.tmp / "suite2", conditions=["nodev"], robustness=False)
        self.check([self.tmp / "suite2", "--conditions", "mr_20,mr_40"], "--conditions")

    def test_robustness_without_the_normalised_column(self):
        suite = synthetic.write_suite(self.tmp / "suite3", conditions=["nodev"], robustness=False)
        (suite / "robustness.csv").write_text("condition,run,perturbation,amount,fitness\n")
        self.check([suite], "robustness.csv", "column normalised")

    def test_experiment_without_finished_runs(self):
        folder = self.tmp / "unfinished"
        folder.mkdir()
        (folder / "summary.csv").write_text("run,seed,final_best,best_ever,generation_of_best_ever\n")
        self.check([folder], "summary.csv", "no finished runs")

    def test_usage_error(self):
        self.check(["--no-such-option"])


if __name__ == "__main__":
    import unittest
    unittest.main()
