"""cost_table: each condition's evaluations, reused share and run time, read from generations.csv."""

import pandas as pd

import synthetic
from helpers import TempDirCase, read_rows, run_tool
from morphodev_analysis import result_files as rf


class CostTable(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.suite = synthetic.write_suite(cls.tmp / "suite", conditions=["nodev", "growth_60"])
        # One run of growth_60 twice as slow, so that min, median and max differ.
        path = cls.suite / "growth_60" / rf.run_folder_name(3) / rf.GENERATIONS_FILE
        df = pd.read_csv(path)
        df["wall_s"] *= 2
        df.to_csv(path, index=False)
        cls.result = run_tool("analyze.py", cls.suite)
        cls.rows = read_rows(cls.suite / "analysis" / "cost_table.csv")

    def runs(self, condition):
        folder = self.suite / condition
        return [pd.read_csv(p) for p in sorted(folder.glob(f"run-*/{rf.GENERATIONS_FILE}"))]

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_evaluations_are_the_runs_last_running_counts(self):
        for c in ("nodev", "growth_60"):
            expected = sum(int(df["evaluations"].iloc[-1]) for df in self.runs(c))
            self.assertEqual(int(self.rows[c]["evaluations"]), expected)
            self.assertEqual(int(self.rows[c]["runs"]), len(self.runs(c)))

    def test_reused_share_is_reused_over_evaluations(self):
        runs = self.runs("nodev")
        reused = sum(int(df["reused_evaluations"].sum()) for df in runs)
        evaluations = sum(int(df["evaluations"].iloc[-1]) for df in runs)
        self.assertAlmostEqual(float(self.rows["nodev"]["reused_share"]), reused / evaluations,
                               places=5)

    def test_run_times_are_sums_of_generation_times(self):
        times = sorted(float(df["wall_s"].sum()) for df in self.runs("growth_60"))
        row = self.rows["growth_60"]
        self.assertAlmostEqual(float(row["run_time_min_s"]), times[0], places=4)
        self.assertAlmostEqual(float(row["run_time_max_s"]), times[-1], places=4)
        self.assertLess(float(row["run_time_min_s"]), float(row["run_time_max_s"]))
        self.assertAlmostEqual(float(row["core_hours"]), sum(times) / 3600, places=6)

    def test_the_markdown_has_a_total_row(self):
        md = (self.suite / "analysis" / "cost_table.md").read_text(encoding="utf-8")
        total = sum(int(r["evaluations"]) for r in self.rows.values())
        self.assertIn(f"| all | {sum(int(r['runs']) for r in self.rows.values())} | {total:,} |", md)


class WithoutCostColumns(TempDirCase):
    def test_no_cost_table_and_a_note(self):
        suite = synthetic.write_suite(self.tmp / "suite", conditions=["nodev", "growth_60"])
        for path in suite.glob(f"*/run-*/{rf.GENERATIONS_FILE}"):
            pd.read_csv(path).drop(columns=["wall_s"]).to_csv(path, index=False)
        result = run_tool("analyze.py", suite)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertFalse((suite / "analysis" / "cost_table.csv").exists())
        self.assertIn("no cost table", result.stderr)
