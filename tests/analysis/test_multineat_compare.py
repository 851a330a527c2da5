"""tools/multineat_learner/compare.py: runs of MultiNEAT's learner beside morphodev's."""

import subprocess

import numpy as np
import pandas as pd

from helpers import PYTHON, TOOLS, TempDirCase

SCRIPT = TOOLS.parent / "multineat_learner" / "compare.py"
GENERATIONS = 160


def curve(rng, final):
    best = np.linspace(0.3, final, GENERATIONS)
    return pd.DataFrame({"generation": range(GENERATIONS), "best": best, "mean": 0.6 * best,
                         "median": 0.8 * best, "species": rng.integers(1, 4, GENERATIONS)})


class Compare(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        rng = np.random.default_rng(4)
        cls.finals = {"nodev": rng.uniform(1.0, 1.5, 6), "growth_60": rng.uniform(1.4, 2.0, 6)}
        for condition, finals in cls.finals.items():
            (cls.tmp / "mn" / condition).mkdir(parents=True)
            for k, final in enumerate(finals, 1):
                curve(rng, final).to_csv(cls.tmp / "mn" / condition / f"seed-{k:02d}.csv",
                                         index=False)
                run = cls.tmp / "md" / condition / f"run-{k:02d}"
                run.mkdir(parents=True)
                curve(rng, final + 0.5).to_csv(run / "generations.csv", index=False)
            pd.DataFrame({"run": range(1, 7), "final_best": finals + 0.5}).to_csv(
                cls.tmp / "md" / condition / "summary.csv", index=False)
        # A complete condition of morphodev's only: the paper's table needs 20 runs.
        (cls.tmp / "md" / "growth_80").mkdir()
        pd.DataFrame({"run": range(1, 21), "final_best": rng.uniform(1.0, 2.0, 20)}).to_csv(
            cls.tmp / "md" / "growth_80" / "summary.csv", index=False)
        cls.result = cls.compare(cls.tmp / "mn", cls.tmp / "md")

    @staticmethod
    def compare(*args):
        return subprocess.run([PYTHON, str(SCRIPT), *map(str, args)], capture_output=True,
                              text=True, timeout=300)

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_the_final_fitness_is_the_last_rows_best(self):
        nodev = np.sort(self.finals["nodev"])
        self.assertIn(f"MultiNEAT n 6, median {np.median(nodev):.3f}", self.result.stdout)
        self.assertIn(f"range {nodev[0]:.3f}-{nodev[-1]:.3f}", self.result.stdout)

    def test_multineat_runs_half_a_metre_lower_lose_every_comparison(self):
        self.assertIn("MultiNEAT against morphodev: U 0,", self.result.stdout)

    def test_population_shares_are_read_from_the_late_generations(self):
        self.assertIn("population median 0.80 and mean 0.60 of the best", self.result.stdout)

    def test_growth_60_against_nodev_within_multineat(self):
        self.assertIn("growth_60 against nodev, MultiNEAT: U", self.result.stdout)

    def test_nothing_to_compare_exits_1_and_bad_arguments_2(self):
        self.assertEqual(self.compare(self.tmp / "md", self.tmp / "md").returncode, 1)
        self.assertEqual(self.compare(self.tmp / "mn").returncode, 2)

    def test_the_papers_effect_sizes_are_set_against_multineats_nodev(self):
        self.assertIn("paper's effect sizes against MultiNEAT's nodev (1 conditions", self.result.stdout)
