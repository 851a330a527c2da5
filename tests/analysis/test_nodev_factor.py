"""nodev_factor: the factor on NoDev's final fitness that brings morphodev's effect sizes closest
to the paper's."""

import csv

import numpy as np

import synthetic
from helpers import TempDirCase, assert_image, run_tool
from morphodev_analysis import nodev_factor, stats


class FitFactor(TempDirCase):
    nodev = np.linspace(1.0, 2.0, 20)

    def test_recovers_the_factor_that_makes_a_condition_level_with_nodev(self):
        runs = {"growth_60": 0.9 * self.nodev}
        factor, rms = nodev_factor.fit_factor(self.nodev, runs, {"growth_60": (0.5,)})
        self.assertAlmostEqual(factor, 0.9)
        self.assertAlmostEqual(rms, 0.0)

    def test_an_unknown_direction_takes_the_closer_value(self):
        runs = {"growth_20": 0.9 * self.nodev}
        one, _ = nodev_factor.fit_factor(self.nodev, runs, {"growth_20": (0.5,)})
        both, _ = nodev_factor.fit_factor(self.nodev, runs, {"growth_20": (0.1, 0.5)})
        self.assertEqual(one, both)


class VerdictsAtFactor(TempDirCase):
    nodev = np.linspace(1.0, 2.0, 20)

    def test_a_condition_below_nodev_by_the_factor_is_level_with_nodev_at_it(self):
        finals = {"nodev": self.nodev, "mr_100": 0.7 * self.nodev}
        row = nodev_factor.verdicts_at_factor(finals, 0.7).iloc[0]
        self.assertEqual(row["verdict"], "worse than NoDev")
        self.assertLess(row["p"], 0.05)
        self.assertEqual(row["verdict_scaled"], "not significant")
        self.assertAlmostEqual(row["p_scaled"], 1.0)
        self.assertEqual(row["paper_verdict"], "not significant")
        self.assertFalse(row["fitted"])

    def test_conditions_with_fewer_runs_than_the_papers_are_left_out(self):
        finals = {"nodev": self.nodev, "growth_60": self.nodev[:10], "mr_60": self.nodev}
        table = nodev_factor.verdicts_at_factor(finals, 1.0)
        self.assertEqual(list(table["condition"]), ["mr_60"])
        self.assertTrue(table.iloc[0]["fitted"])


class Chance(TempDirCase):
    nodev = np.linspace(1.0, 2.0, 20)
    runs = {"growth_60": np.linspace(1.0, 2.0, 20)}

    def chance(self, target, factor, nodev=None):
        nodev = self.nodev if nodev is None else nodev
        _, rms = nodev_factor.fit_factor(nodev, self.runs, {"growth_60": target}, [1.0])
        return nodev_factor.chance(nodev, self.runs, {"growth_60": target}, factor, rms,
                                   np.random.default_rng(1), studies=300)

    def test_a_fit_that_needs_no_factor_is_common_by_chance(self):
        result = self.chance((0.5,), 1.0)
        self.assertGreater(result["chance_p_factor"], 0.2)
        self.assertGreater(result["chance_p_rms"], 0.2)
        self.assertLess(result["chance_low"], 1.0)
        self.assertGreater(result["chance_high"], 1.0)

    def test_a_far_target_is_rare_by_chance(self):
        factor, _ = nodev_factor.fit_factor(self.nodev, self.runs, {"growth_60": (0.95,)})
        self.assertLess(factor, 0.8)
        result = self.chance((0.95,), factor)
        self.assertLess(result["chance_p_factor"], 0.01)
        self.assertLess(result["chance_p_rms"], 0.01)

    def test_the_best_nodev_run_is_compared_with_the_papers_best_individual(self):
        self.assertEqual(self.chance((0.5,), 1.0, nodev=self.nodev + 1.0)["chance_p_best"], 0.0)
        self.assertEqual(self.chance((0.5,), 1.0, nodev=self.nodev - 0.5)["chance_p_best"], 1.0)


class FromResults(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        rng = np.random.default_rng(3)
        nodev = rng.uniform(1.0, 1.6, 20)
        cls.finals = {"nodev": nodev, "growth_60": rng.uniform(1.1, 1.9, 20),
                      "growth_80": rng.uniform(1.0, 1.8, 20), "mr_60": rng.uniform(0.9, 1.5, 20),
                      "mr_80": rng.uniform(0.8, 1.4, 20)}
        for name, finals in cls.finals.items():
            dev = "development.none" if name == "nodev" else "development.growth"
            synthetic.write_experiment(cls.tmp / "suite" / name, name, list(finals),
                                       generations=5, development=dev)
        cls.result = run_tool("analyze.py", cls.tmp / "suite")
        with open(cls.tmp / "suite" / "analysis" / "nodev_factor.csv", encoding="utf-8") as f:
            cls.rows = list(csv.DictReader(f))
        with open(cls.tmp / "suite" / "analysis" / "nodev_factor_verdicts.csv",
                  encoding="utf-8") as f:
            cls.verdicts = list(csv.DictReader(f))

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_scaled_effect_sizes_use_the_reported_factor(self):
        self.assertEqual([r["condition"] for r in self.rows], ["growth_60", "growth_80", "mr_60"])
        for r in self.rows:
            x = np.round(self.finals[r["condition"]], 6)  # as summary.csv holds them
            nodev = np.round(self.finals["nodev"], 6)
            self.assertAlmostEqual(float(r["A"]), float(stats.pairwise_superiority(x, nodev)), 6)
            self.assertAlmostEqual(float(r["A_scaled"]), float(
                stats.pairwise_superiority(x, float(r["factor"]) * nodev)), 6)

    def test_the_factor_lies_in_its_interval_and_fits_better_than_none(self):
        r = self.rows[0]
        self.assertLessEqual(float(r["low"]), float(r["factor"]))
        self.assertLessEqual(float(r["factor"]), float(r["high"]))
        self.assertLessEqual(float(r["rms"]), float(r["rms_unscaled"]))

    def test_the_chance_figures_are_shares_and_an_interval(self):
        r = self.rows[0]
        for key in ("chance_p_factor", "chance_p_rms", "chance_p_best"):
            self.assertTrue(0.0 <= float(r[key]) <= 1.0, key)
        self.assertLess(float(r["chance_low"]), float(r["chance_high"]))

    def test_verdicts_cover_every_complete_condition_and_mark_the_fitted_ones(self):
        self.assertEqual([(r["condition"], r["fitted"]) for r in self.verdicts],
                         [("growth_60", "True"), ("growth_80", "True"), ("mr_60", "True"),
                          ("mr_80", "False")])

    def test_verdicts_use_the_papers_test_against_the_scaled_nodev(self):
        factor = float(self.rows[0]["factor"])
        nodev = np.round(self.finals["nodev"], 6)
        for r in self.verdicts:
            x = np.round(self.finals[r["condition"]], 6)
            u, _, _ = stats.mann_whitney(x, factor * nodev)
            self.assertAlmostEqual(float(r["p_scaled"]), stats.normal_cc_p(u, 20, 20), 5)
            u, _, _ = stats.mann_whitney(x, nodev)
            self.assertAlmostEqual(float(r["p"]), stats.normal_cc_p(u, 20, 20), 5)

    def test_the_figure_is_drawn(self):
        assert_image(self, self.tmp / "suite" / "analysis" / "nodev_factor.png")
        assert_image(self, self.tmp / "suite" / "analysis" / "nodev_factor.pdf")

    def test_fewer_runs_than_the_papers_give_no_fit(self):
        suite = synthetic.write_suite(self.tmp / "small", conditions=["nodev", "growth_60",
                                                                       "mr_60"])
        result = run_tool("analyze.py", suite)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertFalse((suite / "analysis" / "nodev_factor.csv").exists())
        self.assertFalse((suite / "analysis" / "nodev_factor.png").exists())
