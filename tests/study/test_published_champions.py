"""Every published champion of the study re-runs to its recorded fitness (`morphodev evaluate`)."""

import os
import subprocess
import unittest
from pathlib import Path

SOURCE = Path(os.environ["MORPHODEV_SOURCE_DIR"])
EXE = os.environ["MORPHODEV_EXE"]
PUBLISHED = ["paper_2020", "paper_2020_simbody"]


def conditions(results):
    """The condition folders of a results folder that hold at least one published champion."""
    return sorted(p for p in results.iterdir()
                  if (p / "experiment.json").is_file() and any(p.glob("run-*/champion.json")))


class PublishedChampions(unittest.TestCase):
    def test_every_published_champion_reproduces_its_fitness(self):
        checked = 0
        for name in PUBLISHED:
            results = SOURCE / "results" / name
            if not results.is_dir():
                continue
            for folder in conditions(results):
                with self.subTest(condition=str(folder.relative_to(SOURCE))):
                    result = subprocess.run([EXE, "evaluate", str(folder)], capture_output=True,
                                            text=True, timeout=600)
                    self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
                    rows = [line.split() for line in result.stdout.splitlines()
                            if "champion.json" in line]
                    self.assertEqual(len(rows), len(list(folder.glob("run-*/champion.json"))))
                    for row in rows:  # file, generation, recorded, re-run, ms
                        self.assertEqual(row[2], row[3], row[0])
                    checked += len(rows)
        self.assertGreater(checked, 0, "no published champion found")


if __name__ == "__main__":
    unittest.main()
