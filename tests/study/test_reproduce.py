"""tools/reproduce: a run re-made from its experiment.json and seed matches its published
generations.csv; a changed number (in the first run, or in a later one with --every-run), a
missing run and bad input are reported."""
import csv
import json
import os
import shutil
import subprocess
import tempfile
import unittest

SOURCE = os.environ["MORPHODEV_SOURCE_DIR"]
EXE = os.environ["MORPHODEV_EXE"]
TOOL = os.path.join(SOURCE, "tools", "reproduce")


def edit_rows(path, change):
    """Rewrites a CSV file after change(rows) edits its rows in place."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    change(rows)
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)


def experiment(name, development):
    return {"name": name, "seed": 11, "runs": 2, "generations": 3,
            "robot": os.path.join(SOURCE, "experiments", "robots", "quadruped_8dof.json"),
            "physics": {"plugin": "physics.ode"}, "development": development,
            "fitness": {"plugin": "fitness.forward_distance"},
            "evaluation": {"duration": 0.5}, "neat": {"population_size": 12}}


class Reproduce(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="reproduce_test_")
        cls.results = os.path.join(cls.tmp, "results")
        for name, development in [("nodev", {"plugin": "development.none"}),
                                  ("growth", {"plugin": "development.growth",
                                              "params": {"generations": 2}})]:
            path = os.path.join(cls.tmp, name + ".json")
            with open(path, "w") as f:
                json.dump(experiment(name, development), f)
            subprocess.run([EXE, "run", path, "--out", os.path.join(cls.results, name),
                            "--quiet", "--threads", "2"], check=True, stdout=subprocess.DEVNULL)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def tool(self, *args):
        return subprocess.run([TOOL, *args, "--morphodev", EXE], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)

    def copy(self):
        target = tempfile.mkdtemp(dir=self.tmp)
        shutil.copytree(self.results, os.path.join(target, "results"))
        return os.path.join(target, "results")

    def test_published_runs_reproduce(self):
        result = self.tool(self.results, "--generations", "3")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn("(development.none), 3 generations: reproduced", result.stdout)
        self.assertIn("(development.growth), 3 generations: reproduced", result.stdout)

    def test_a_changed_number_is_a_difference(self):
        results = self.copy()
        def nudge_mean(rows):
            rows[1]["mean"] = repr(float(rows[1]["mean"]) + 1e-12)
        edit_rows(os.path.join(results, "growth", "run-01", "generations.csv"), nudge_mean)
        result = self.tool(results, "--generations", "3")
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn("DIFFERS: generation 1, column mean", result.stdout)

    def test_wall_time_is_not_compared(self):
        results = self.copy()
        def set_wall_time(rows):
            for row in rows:
                row["wall_s"] = "123.0"
        edit_rows(os.path.join(results, "nodev", "run-01", "generations.csv"), set_wall_time)
        self.assertEqual(self.tool(os.path.join(results, "nodev")).returncode, 0)

    def test_reuse_is_a_cost_reported_not_a_difference(self):
        results = self.copy()
        def lower_reuse(rows):
            for row in rows:
                row["reused_evaluations"] = "0"
        edit_rows(os.path.join(results, "nodev", "run-01", "generations.csv"), lower_reuse)
        with open(os.path.join(self.results, "nodev", "run-01", "generations.csv")) as f:
            rerun = sum(int(row["reused_evaluations"]) for row in csv.DictReader(f))
        self.assertGreater(rerun, 0)  # elites of the first generations
        result = self.tool(os.path.join(results, "nodev"), "--generations", "3")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn(f"reproduced (reused evaluations: published 0, re-run {rerun})",
                      result.stdout)

    def test_every_run_checks_the_later_runs_in_order(self):
        results = self.copy()
        def nudge_best(rows):
            rows[2]["best"] = repr(float(rows[2]["best"]) + 1e-9)
        edit_rows(os.path.join(results, "nodev", "run-02", "generations.csv"), nudge_best)
        nodev = os.path.join(results, "nodev")
        self.assertEqual(self.tool(nodev).returncode, 0)  # run 1 only
        one_job = self.tool(nodev, "--every-run")
        self.assertEqual(one_job.returncode, 1, one_job.stdout + one_job.stderr)
        lines = one_job.stdout.splitlines()
        self.assertEqual(len(lines), 2, one_job.stdout)
        self.assertIn("run 1 (development.none), 3 generations: reproduced", lines[0])
        self.assertIn("run 2 (development.none), 3 generations: DIFFERS: generation 2, column best",
                      lines[1])
        two_jobs = self.tool(nodev, "--every-run", "--jobs", "2", "--threads", "1")
        self.assertEqual((two_jobs.returncode, two_jobs.stdout), (1, one_job.stdout))

    def test_a_bad_job_count_is_bad_input(self):
        result = self.tool(self.results, "--jobs", "0")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--jobs: expected a positive number, got 0", result.stderr)

    def test_too_few_published_generations_is_bad_input(self):
        result = self.tool(self.results, "--generations", "4")
        self.assertEqual(result.returncode, 2)
        self.assertIn("no run with 4 generations to check", result.stderr)

    def test_a_folder_without_experiments_is_bad_input(self):
        result = self.tool(self.tmp + "/nowhere")
        self.assertEqual(result.returncode, 2)
        self.assertIn("nowhere: not a folder", result.stderr)


if __name__ == "__main__":
    unittest.main()
