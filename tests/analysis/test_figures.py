"""Every figure of a full synthetic suite is written; colours and labels are fixed per condition."""

import csv

import numpy as np

import synthetic
from helpers import TempDirCase, assert_image, run_tool

FIGURES = ["fitness_curves", "best_run_curves", "final_fitness_selected", "final_fitness_all",
           "robustness", "species_sizes", "fitness_curves_growth", "fitness_curves_mr"]


class SuiteFigures(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        synthetic.write_suite(cls.tmp / "suite")
        cls.result = run_tool("analyze.py", cls.tmp / "suite")
        cls.out = cls.tmp / "suite" / "analysis"

    def test_exit_code_is_zero(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_every_figure_is_written_as_png_and_pdf(self):
        for stem in FIGURES:
            for ext in ("png", "pdf"):
                assert_image(self, self.out / f"{stem}.{ext}")

    def test_best_runs_networks_are_drawn(self):
        for name in ("nodev", "growth_60", "mr_20"):  # the default curve conditions
            assert_image(self, self.out / f"{name}_best_network.png")
            assert_image(self, self.out / f"{name}_best_network.pdf")

    def test_robustness_table_medians_match_the_csv(self):
        groups = {}
        with open(self.tmp / "suite" / "robustness.csv", encoding="utf-8") as f:
            for r in csv.DictReader(f):
                key = (r["condition"], r["perturbation"], float(r["amount"]))
                groups.setdefault(key, []).append(float(r["normalised"]))
        with open(self.out / "robustness_table.csv", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), len(groups))
        for r in rows:
            values = groups[(r["condition"], r["perturbation"], float(r["amount"]))]
            self.assertAlmostEqual(float(r["median"]), float(np.median(values)), places=5)
            self.assertEqual(int(r["n"]), len(values))

    def test_the_authors_runs_are_drawn_over_nodev_growth_60_and_mr_60(self):
        assert_image(self, self.out / "authors_runs.png")
        assert_image(self, self.out / "authors_runs.pdf")

    def test_a_missing_authors_data_folder_is_bad_input(self):
        result = run_tool("analyze.py", self.tmp / "suite", "--authors-data", self.tmp / "none",
                          "--out", self.tmp / "no_authors")
        self.assertEqual(result.returncode, 2)
        self.assertIn("none: --authors-data: expected a folder", result.stderr)

    def test_the_log_names_the_command(self):
        log = (self.out / "analysis_log.txt").read_text(encoding="utf-8")
        self.assertIn("command: morphodev analyze", log)

    def test_chosen_curve_conditions_are_used(self):
        result = run_tool("analyze.py", self.tmp / "suite", "--curves", "nodev,MR-60", "--out",
                          self.tmp / "curves")
        self.assertEqual(result.returncode, 0, result.stderr)
        for stem in FIGURES:
            assert_image(self, self.tmp / "curves" / f"{stem}.png")


class Style(TempDirCase):
    def test_a_condition_keeps_its_colour_whatever_the_others(self):
        from morphodev_analysis import style
        a = style.colours(["nodev", "growth_60", "mr_60"])
        b = style.colours(["growth_60", "mr_20", "mr_60", "custom"])
        self.assertEqual(a["growth_60"], b["growth_60"])
        self.assertEqual(a["mr_60"], b["mr_60"])

    def test_conditions_have_distinct_colours(self):
        from morphodev_analysis import style
        names = (["nodev"] + [f"growth_{n}" for n in range(20, 121, 20)]
                 + [f"mr_{n}" for n in range(20, 121, 20)] + ["other_a", "other_b"])
        colours = style.colours(names)
        self.assertEqual(len({tuple(np.round(np.atleast_1d(
            __import__("matplotlib").colors.to_rgba(c)), 4)) for c in colours.values()}),
            len(names))

    def test_pretty_labels(self):
        from morphodev_analysis import style
        self.assertEqual(style.label("nodev"), "NoDev")
        self.assertEqual(style.label("growth_60"), "Growth-60")
        self.assertEqual(style.label("mr_60"), "MR-60")
        self.assertEqual(style.label("my_condition"), "my_condition")


if __name__ == "__main__":
    import unittest
    unittest.main()
