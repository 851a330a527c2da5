"""Reading the study's per-generation pickles (data/paper_2020/*_mean_median_best_0.pkl)."""

import unittest

from helpers import SOURCE_DIR, TempDirCase

from morphodev_analysis.errors import InputError
from morphodev_analysis.study_data import read_mean_median_best

DATA = SOURCE_DIR / "data" / "paper_2020"


class StudyData(TempDirCase):
    def test_reads_the_three_runs(self):
        # The authors' figures for these runs: best of generation 0 and 299, best ever and when.
        for name, first, last, best, when in [("nodev", 0.514, 2.020, 2.0201, 297),
                                              ("growth", 0.270, 1.983, 1.9832, 219),
                                              ("rom", 0.228, 1.456, 1.5245, 58)]:
            table = read_mean_median_best(DATA / f"{name}_mean_median_best_0.pkl")
            self.assertEqual(list(table.columns), ["generation", "mean", "median", "best"])
            self.assertEqual(len(table), 300)
            self.assertAlmostEqual(table["best"].iloc[0], first, places=3)
            self.assertAlmostEqual(table["best"].iloc[299], last, places=3)
            self.assertAlmostEqual(table["best"].max(), best, places=4)
            self.assertEqual(int(table["best"].idxmax()), when)
            self.assertTrue((table["median"] <= table["best"]).all())

    def test_nodev_best_never_decreases(self):
        best = read_mean_median_best(DATA / "nodev_mean_median_best_0.pkl")["best"]
        self.assertTrue((best.diff().dropna() >= 0).all())

    def test_refuses_other_classes_and_damage(self):
        evil = self.tmp / "evil.pkl"
        evil.write_bytes(b"cos\nsystem\n(S'true'\ntR.")
        with self.assertRaises(InputError) as e:
            read_mean_median_best(evil)
        self.assertIn("class os.system is not allowed", str(e.exception))
        whole = (DATA / "rom_mean_median_best_0.pkl").read_bytes()
        cut = self.tmp / "cut.pkl"
        cut.write_bytes(whole[: len(whole) // 2])
        with self.assertRaises(InputError) as e:
            read_mean_median_best(cut)
        self.assertTrue(str(e.exception).startswith(f"{cut}: /: expected the study's pickled"))


if __name__ == "__main__":
    unittest.main()
