"""C++ and Python state the same results layout: a real run's names and columns equal those of
tools/analysis/morphodev_analysis/result_files.py, and its JSON documents have the keys the
schemas state."""

import csv
import json
import os
import subprocess
import unittest

from helpers import SOURCE_DIR, TempDirCase
from morphodev_analysis import result_files as rf
from morphodev_analysis.results import load_results

MORPHODEV = os.environ.get("MORPHODEV_EXE", str(SOURCE_DIR / "build" / "bin" / "morphodev"))


def header(path):
    with open(path, newline="", encoding="utf-8") as f:
        return next(csv.reader(f))


def schema(name):
    with open(SOURCE_DIR / "schemas" / name, encoding="utf-8") as f:
        return json.load(f)


class ResultFilesAgree(TempDirCase):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.out = cls.tmp / "tiny"
        experiment = SOURCE_DIR / "tests" / "experiment" / "data" / "tiny.json"
        subprocess.run([MORPHODEV, "run", str(experiment), "--runs", "1", "--out", str(cls.out),
                        "--quiet", "--threads", "2"], check=True, capture_output=True)
        subprocess.run([MORPHODEV, "robustness", str(cls.out), "--amounts", "0.05",
                        "--threads", "2"], check=True, capture_output=True)
        with open(cls.out / rf.EXPERIMENT_FILE, encoding="utf-8") as f:
            cls.experiment = json.load(f)
        cls.run_dir = cls.out / rf.run_folder_name(1)

    def test_file_and_folder_names(self):
        self.assertEqual(sorted(p.name for p in self.out.iterdir() if p.is_dir()),
                         [rf.run_folder_name(1)])
        self.assertEqual(rf.run_number(self.run_dir.name), 1)
        for name in (rf.EXPERIMENT_FILE, rf.SUMMARY_FILE, rf.ROBUSTNESS_FILE):
            self.assertTrue((self.out / name).is_file(), name)
        self.assertEqual(
            sorted(p.name for p in self.run_dir.iterdir()),
            sorted([rf.GENERATIONS_FILE, rf.SPECIES_FILE, rf.CHAMPION_FILE, rf.CHECKPOINT_FILE,
                    rf.PREVIOUS_CHECKPOINT_FILE]))

    def test_csv_columns(self):
        parameters = [p["name"] for p in self.experiment["robot_model"]["morphology_parameters"]]
        self.assertEqual(header(self.run_dir / rf.GENERATIONS_FILE), rf.generations_columns(parameters))
        self.assertEqual(header(self.run_dir / rf.SPECIES_FILE), rf.SPECIES_COLUMNS)
        self.assertEqual(header(self.out / rf.SUMMARY_FILE), rf.SUMMARY_COLUMNS)
        self.assertEqual(header(self.out / rf.ROBUSTNESS_FILE), rf.ROBUSTNESS_COLUMNS)

    def test_json_documents_have_the_schemas_keys(self):
        for name, schema_name in ((rf.CHECKPOINT_FILE, "checkpoint.schema.json"),
                                  (rf.CHAMPION_FILE, "champion.schema.json")):
            with open(self.run_dir / name, encoding="utf-8") as f:
                document = json.load(f)
            stated = schema(schema_name)
            self.assertLessEqual(set(stated["required"]), set(document), name)
            self.assertLessEqual(set(document), set(stated["properties"]), name)
        with open(self.run_dir / rf.CHECKPOINT_FILE, encoding="utf-8") as f:
            self.assertEqual(json.load(f)["format"], rf.CHECKPOINT_FORMAT)

    def test_the_analysis_reads_the_run(self):
        experiments, _ = load_results(self.out)
        self.assertEqual([e.name for e in experiments], ["tiny"])
        self.assertEqual(experiments[0].morphology_columns(),
                         [p["name"] for p in self.experiment["robot_model"]["morphology_parameters"]])


if __name__ == "__main__":
    unittest.main()
