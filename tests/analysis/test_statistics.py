"""The comparison table: quartiles, p-values checked against independent computations, verdicts."""

import csv
import math
import unittest
from functools import lru_cache

import numpy as np
from scipy import stats as scipy_stats

import synthetic
from helpers import TempDirCase, run_tool
from morphodev_analysis import paper_2020, stats, tables


def exact_two_sided_p(a, b):
    """Exact two-sided Mann-Whitney p-value by counting rank arrangements (no ties)."""
    n, m = len(a), len(b)
    u = sum(1 for x in a for y in b if x > y)

    @lru_cache(maxsize=None)
    def count(n, m, k):  # arrangements of n a's and m b's in which the a's beat k pairs
        if k < 0:
            return 0
        if n == 0 or m == 0:
            return 1 if k == 0 else 0
        return count(n - 1, m, k - m) + count(n, m - 1, k)

    total = math.comb(n + m, n)
    low = sum(count(n, m, k) for k in range(0, u + 1)) / total
    high = sum(count(n, m, k) for k in range(u, n * m + 1)) / total
    return min(1.0, 2 * min(low, high))


def normal_two_sided_p(a, b):
    """Normal approximation with average ranks for ties, tie-corrected variance and continuity."""
    pooled = sorted(a + b)
    ranks = {}
    i = 0
    while i < len(pooled):
        j = i
        while j + 1 < len(pooled) and pooled[j + 1] == pooled[i]:
            j += 1
        ranks[pooled[i]] = (i + j) / 2 + 1
        i = j + 1
    n1, n2, n = len(a), len(b), len(a) + len(b)
    u1 = sum(ranks[x] for x in a) - n1 * (n1 + 1) / 2
    u = max(u1, n1 * n2 - u1)
    ties = sum(pooled.count(v) ** 3 - pooled.count(v) for v in set(pooled))
    sd = math.sqrt(n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1))))
    z = (u - n1 * n2 / 2 - 0.5) / sd
    return min(1.0, math.erfc(z / math.sqrt(2)))


class SuiteTable(TempDirCase):
    """One synthetic suite with known differences, analysed once."""

    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.finals = synthetic.suite_finals()
        synthetic.write_suite(cls.tmp / "suite")
        cls.result = run_tool("analyze.py", cls.tmp / "suite", "--out", cls.tmp / "out")
        with open(cls.tmp / "out" / "results_table.csv", encoding="utf-8") as f:
            cls.rows = {r["condition"]: r for r in csv.DictReader(f)}

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_every_condition_has_a_row(self):
        self.assertEqual(set(self.rows), set(self.finals))

    def test_median_and_quartiles_match_the_runs(self):
        for name, values in self.finals.items():
            q25, med, q75 = np.percentile(values, [25, 50, 75])
            row = self.rows[name]
            self.assertAlmostEqual(float(row["median"]), med, places=5, msg=name)
            self.assertAlmostEqual(float(row["q25"]), q25, places=5, msg=name)
            self.assertAlmostEqual(float(row["q75"]), q75, places=5, msg=name)
            self.assertEqual(int(row["n"]), len(values))

    def test_p_values_without_ties_match_the_exact_rank_sum_distribution(self):
        base = self.finals["nodev"]
        for name in ("growth_60", "mr_60", "growth_20"):
            expected = exact_two_sided_p(self.finals[name], base)
            self.assertAlmostEqual(float(self.rows[name]["p_value"]) / expected, 1.0, places=4,
                                   msg=name)

    def test_p_value_with_ties_matches_the_normal_approximation(self):
        expected = normal_two_sided_p(self.finals["mr_20"], self.finals["nodev"])
        self.assertAlmostEqual(float(self.rows["mr_20"]["p_value"]) / expected, 1.0, places=4)

    def test_verdicts_follow_the_known_differences(self):
        self.assertEqual(self.rows["nodev"]["verdict"], "baseline")
        self.assertEqual(self.rows["growth_60"]["verdict"], "better than NoDev")
        self.assertEqual(self.rows["mr_60"]["verdict"], "worse than NoDev")
        self.assertEqual(self.rows["growth_20"]["verdict"], "not significant")

    def test_markdown_table_is_written_and_printed(self):
        md = (self.tmp / "out" / "results_table.md").read_text(encoding="utf-8")
        self.assertIn("| condition | n | median (m) | q25 (m) | q75 (m) | U | p-value | "
                      "p (paper's test) | A [95 % interval] | verdict |", md)
        for label in ("NoDev", "Growth-20", "Growth-60", "MR-20", "MR-60"):
            self.assertIn(f"| {label} |", md)
            self.assertIn(f"| {label} |", self.result.stdout)
        self.assertIn("better than NoDev", md)

    def test_a_chosen_baseline_replaces_nodev(self):
        result = run_tool("analyze.py", self.tmp / "suite", "--baseline", "growth_60", "--out",
                          self.tmp / "out_growth")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(self.tmp / "out_growth" / "results_table.csv", encoding="utf-8") as f:
            rows = {r["condition"]: r for r in csv.DictReader(f)}
        self.assertEqual(rows["growth_60"]["verdict"], "baseline")
        self.assertEqual(rows["nodev"]["verdict"], "worse than Growth-60")
        expected = exact_two_sided_p(self.finals["nodev"], self.finals["growth_60"])
        self.assertAlmostEqual(float(rows["nodev"]["p_value"]) / expected, 1.0, places=4)


class Verdicts(TempDirCase):
    """The verdict rules themselves, on the module."""

    def test_direction_comes_from_the_medians(self):
        from morphodev_analysis import stats
        self.assertEqual(stats.verdict(0.01, 2.0, 1.0, 90, 10, 10, 0.05, "NoDev"),
                         "better than NoDev")
        self.assertEqual(stats.verdict(0.01, 0.5, 1.0, 90, 10, 10, 0.05, "NoDev"),
                         "worse than NoDev")
        self.assertEqual(stats.verdict(0.06, 2.0, 1.0, 90, 10, 10, 0.05, "NoDev"),
                         "not significant")

    def test_constant_samples_are_not_significant(self):
        from morphodev_analysis import stats
        _, p, _ = stats.mann_whitney([1.0, 1.0, 1.0], [1.0, 1.0])
        self.assertEqual(p, 1.0)


def samples_with_u(u, n=20):
    """Two samples of n distinct values whose Mann-Whitney U (of the first) is u."""
    b = [float(j) for j in range(n)]
    counts = [u // n + (1 if i < u % n else 0) for i in range(n)]
    a = [c - 0.5 + i * 1e-4 for i, c in enumerate(counts)]
    return a, b


class PaperTest(unittest.TestCase):
    """The paper's seven p-values are the normal approximation with continuity correction."""

    #: condition, U (n = 20 + 20) and the p-value the paper printed.
    PUBLISHED = [(name, u, p) for name, (u, p, _) in paper_2020.PUBLISHED.items() if u is not None]

    def test_seven_published_pairs(self):
        self.assertEqual(len(self.PUBLISHED), 7)
        for name, u, p in self.PUBLISHED:
            self.assertAlmostEqual(stats.normal_cc_p(u, 20, 20), p, places=5, msg=name)
            # Symmetric in U: the other sample's U gives the same p.
            self.assertAlmostEqual(stats.normal_cc_p(400 - u, 20, 20), p, places=5, msg=name)

    def test_agrees_with_scipy_on_samples_with_that_u(self):
        for name, u, p in self.PUBLISHED:
            a, b = samples_with_u(u)
            res = scipy_stats.mannwhitneyu(a, b, alternative="two-sided", method="asymptotic",
                                           use_continuity=True)
            self.assertEqual(res.statistic, u, msg=name)
            self.assertAlmostEqual(res.pvalue, p, places=5, msg=name)
            # The exact test gives other values (0.00143 for Growth-60): the paper did not use it.
            exact = scipy_stats.mannwhitneyu(a, b, alternative="two-sided", method="exact")
            self.assertNotAlmostEqual(exact.pvalue, p, places=5, msg=name)

    def test_the_table_reports_both(self):
        a, b = samples_with_u(85)
        table = stats.comparison_table([FakeExperiment("growth_60", a),
                                        FakeExperiment("nodev", b)], "nodev")
        row = table.set_index("condition").loc["growth_60"]
        self.assertEqual(row["test"], "exact")
        self.assertAlmostEqual(row["p_value"], 0.00143, places=5)
        self.assertAlmostEqual(row["p_normal_cc"], 0.00195, places=5)


class PaperComparisonTest(TempDirCase):
    """The paper's table beside morphodev's: U as the paper prints it, verdicts compared only
    on complete conditions."""

    def compare(self, growth, nodev):
        table = stats.comparison_table([FakeExperiment("nodev", nodev),
                                        FakeExperiment("growth_60", growth)], "nodev")
        return tables.write_paper_comparison(table, self.tmp)

    def test_a_reproduced_verdict_is_the_same(self):
        worse, better = samples_with_u(85)
        md, paths = self.compare(better, worse)
        self.assertIn("| Growth-60 | 85 | 0.00195 | better than NoDev | 0.7875 | 20 |", md)
        self.assertIn("| 85 | 0.00195 | 0.00143 | 0.79 [", md)
        self.assertIn("| better than NoDev | yes | yes |", md)
        self.assertEqual([p.name for p in paths], ["paper_comparison.md", "paper_comparison.csv"])
        self.assertTrue(all(p.is_file() for p in paths))

    def test_a_different_verdict_is_marked(self):
        worse, better = samples_with_u(85)
        md, _ = self.compare(worse, better)
        self.assertIn("| 85 | 0.00195 | 0.00143 | 0.21 [", md)
        self.assertIn("| worse than NoDev | **no** | **no** |", md)

    def test_an_incomplete_condition_is_not_judged(self):
        worse, better = samples_with_u(85)
        md, _ = self.compare(better[:10], worse)
        self.assertIn("| Growth-60 | 85 | 0.00195 | better than NoDev | 0.7875 | 10 |", md)
        row = next(line for line in md.splitlines() if line.startswith("| Growth-60 |"))
        self.assertTrue(row.endswith("| not significant | — | — |"), row)

    def test_every_condition_the_paper_reports_has_a_row(self):
        worse, better = samples_with_u(85)
        md, _ = self.compare(better, worse)
        self.assertIn("| MR-60 | 170 | 0.42488 | not significant | 0.425/0.575 | 0 | no results here |",
                      md)
        self.assertIn("| MR-20 | — | — | not significant | — | 0 | no results here |", md)
        self.assertEqual(md.count("| no results here |"), len(paper_2020.PUBLISHED) - 1)

    def test_without_a_nodev_baseline_there_is_no_paper_table(self):
        worse, better = samples_with_u(85)
        table = stats.comparison_table([FakeExperiment("growth_20", worse),
                                        FakeExperiment("growth_60", better)], "growth_20")
        self.assertEqual(tables.write_paper_comparison(table, self.tmp), (None, []))


class SuperiorityTest(unittest.TestCase):
    """The effect size beside each test: A = U / (n1 n2) and its bootstrap interval."""

    def test_a_is_u_over_the_pairs(self):
        a, b = samples_with_u(85)
        value, low, high = stats.superiority(a, b)
        self.assertAlmostEqual(value, 85 / 400)
        self.assertLess(low, value)
        self.assertGreater(high, value)

    def test_the_interval_narrows_with_more_runs(self):
        a, b = samples_with_u(85)
        _, low, high = stats.superiority(a, b)
        _, low4, high4 = stats.superiority(a * 4, b * 4)
        self.assertLess(high4 - low4, high - low)

    def test_the_same_data_give_the_same_interval(self):
        a, b = samples_with_u(140)
        self.assertEqual(stats.superiority(a, b), stats.superiority(a, b))

    def test_ties_count_half_and_constant_samples_have_no_spread(self):
        self.assertEqual(stats.superiority([1.0, 2.0], [2.0, 3.0])[0], 0.125)
        self.assertEqual(stats.superiority([1.0] * 5, [1.0] * 5), (0.5, 0.5, 0.5))

    def test_one_run_has_no_interval(self):
        value, low, high = stats.superiority([2.0], [1.0, 3.0])
        self.assertEqual(value, 0.5)
        self.assertTrue(np.isnan(low) and np.isnan(high))

    def test_the_paper_effect_follows_its_verdict(self):
        self.assertEqual(paper_2020.published_superiority("growth_60"), (1 - 85 / 400,))
        self.assertEqual(paper_2020.published_superiority("mr_60"), (170 / 400, 1 - 170 / 400))
        self.assertEqual(paper_2020.published_superiority("mr_20"), ())


class FakeExperiment:
    """The little of an experiment's results comparison_table reads."""

    def __init__(self, name, finals):
        self.name = name
        self._finals = finals

    def final_best(self):
        return self._finals


if __name__ == "__main__":
    unittest.main()
