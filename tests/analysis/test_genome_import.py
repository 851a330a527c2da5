"""`morphodev genome import`: the study's MultiNEAT genomes become valid morphodev genomes;
damaged files are refused with exit code 2 and the place named."""

import json
import os
import subprocess
import unittest

from helpers import SOURCE_DIR, TempDirCase

EXE = os.environ.get("MORPHODEV_EXE", "")
DATA = SOURCE_DIR / "data" / "paper_2020"


def morphodev(*args):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, timeout=600)


@unittest.skipUnless(EXE, "MORPHODEV_EXE not set to the morphodev program")
class GenomeImport(TempDirCase):
    def test_imports_the_study_winners(self):
        for name, hidden, links in [("nodev", 18, 62), ("rom", 5, 36)]:
            out = self.tmp / f"{name}.json"
            result = morphodev("genome", "import", DATA / f"{name}_winner_genome_0.pkl", "-o", out)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn(f"{hidden} hidden, {links} links", result.stdout)
            genome = json.loads(out.read_text())
            types = [n["type"] for n in genome["neurons"]]
            self.assertEqual(types[:2], ["input", "bias"])
            self.assertEqual(types.count("output"), 8)
            self.assertEqual(types.count("hidden"), hidden)
            self.assertEqual(len(genome["links"]), links)
            checked = morphodev("validate", out)
            self.assertEqual(checked.returncode, 0, checked.stderr)

    def test_without_out_prints_the_genome(self):
        result = morphodev("genome", "import", DATA / "rom_winner_genome_0.pkl")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(json.loads(result.stdout)["format"], "morphodev-genome")

    def test_damaged_files_exit_with_2(self):
        pickle = (DATA / "nodev_winner_genome_0.pkl").read_bytes()
        truncated = self.tmp / "truncated.pkl"
        truncated.write_bytes(pickle[: len(pickle) // 3])
        result = morphodev("genome", "import", truncated, "-o", self.tmp / "t.json")
        self.assertEqual(result.returncode, 2)
        self.assertTrue(result.stderr.startswith(f"{truncated}: /: byte "), result.stderr)
        self.assertFalse((self.tmp / "t.json").exists())

        other = self.tmp / "other.pkl"
        other.write_bytes(b"cnumpy\ndtype\n(S'f8'\ntRS'x'\nb.")
        result = morphodev("genome", "import", other)
        self.assertEqual(result.returncode, 2)
        self.assertIn(f"{other}: /: expected a pickled MultiNEAT Genome", result.stderr)

        missing = self.tmp / "missing.pkl"
        result = morphodev("genome", "import", missing)
        self.assertEqual(result.returncode, 2)
        self.assertIn(f"{missing}: /: cannot read the file", result.stderr)

    def test_evaluate_replays_an_imported_genome_on_a_set_morphology(self):
        genome = self.tmp / "mr.json"
        self.assertEqual(morphodev("genome", "import", DATA / "rom_winner_genome_0.pkl", "-o",
                                   genome).returncode, 0)
        experiment = SOURCE_DIR / "experiments" / "study_replay" / "nodev_robot_v0.json"

        def fitness(*extra):
            result = morphodev("evaluate", genome, "--experiment", experiment, *extra)
            self.assertEqual(result.returncode, 0, result.stderr)
            return float(result.stdout.strip().splitlines()[-1].split()[-2])

        full = fitness()
        half = fitness("--set", "motion_range_scale=0.5")
        self.assertNotEqual(full, half)
        self.assertEqual(half, fitness("--set", "motion_range_scale=0.5"))

        result = morphodev("evaluate", genome)
        self.assertEqual(result.returncode, 2)
        self.assertIn(f"{genome}: /: not inside a results folder", result.stderr)
        result = morphodev("evaluate", genome, "--experiment", experiment, "--set", "tail=1")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--set: expected NAME=VALUE with NAME a morphology parameter", result.stderr)
        result = morphodev("evaluate", genome, "--experiment", experiment, "--set",
                           "motion_range_scale=7")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--set: expected motion_range_scale=VALUE with VALUE a number in [0.1, 1.5]",
                      result.stderr)

    def test_usage_errors_exit_with_2(self):
        self.assertEqual(morphodev("genome").returncode, 2)
        self.assertEqual(morphodev("genome", "import").returncode, 2)


if __name__ == "__main__":
    unittest.main()
