"""tools/study: a suite run run by run publishes what one `morphodev run` of the whole suite
writes; an unfinished run resumes, a published one is not run again; failures and bad input
are reported."""
import csv
import json
import os
import re
import shutil
import subprocess
import tempfile
import unittest

SOURCE = os.environ["MORPHODEV_SOURCE_DIR"]
EXE = os.environ["MORPHODEV_EXE"]
TOOL = os.path.join(SOURCE, "tools", "study")
CONDITIONS = ("nodev", "growth")


def rows_without_wall_time(path):
    with open(path, newline="") as f:
        return [{k: v for k, v in row.items() if k != "wall_s"} for row in csv.DictReader(f)]


def read(path):
    with open(path) as f:
        return f.read()


def autogroups_writable():
    """True when this process may set its session's autogroup nice (it writes the current one)."""
    try:
        with open("/proc/self/autogroup") as f:
            current = re.search(r"\bnice (-?\d+)", f.read())
        if current is None:  # a kernel (or sandbox) that lists no autogroup there
            return False
        with open("/proc/self/autogroup", "w") as f:
            f.write(current.group(1))
        return True
    except OSError:
        return False


class Study(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="study_test_")
        cls.suite = os.path.join(cls.tmp, "suite", "suite.json")
        os.makedirs(os.path.dirname(cls.suite))
        base = {"name": "nodev", "seed": 5, "runs": 3, "generations": 3,
                "robot": os.path.join(SOURCE, "experiments", "robots", "quadruped_8dof.json"),
                "physics": {"plugin": "physics.ode"}, "development": {"plugin": "development.none"},
                "fitness": {"plugin": "fitness.forward_distance"},
                "evaluation": {"duration": 0.5}, "neat": {"population_size": 12}}
        cls.write("base.json", base)
        cls.write("nodev.json", {"extends": "base.json"})
        cls.write("growth.json", {"extends": "base.json", "name": "growth",
                                  "development": {"plugin": "development.growth",
                                                  "params": {"generations": 2}}})
        cls.write("suite.json", {"name": "tiny", "experiments": ["nodev.json", "growth.json"]})
        cls.reference = os.path.join(cls.tmp, "reference")
        subprocess.run([EXE, "run", cls.suite, "--out", cls.reference, "--quiet", "--threads", "2"],
                       check=True, stdout=subprocess.DEVNULL)

    @classmethod
    def write(cls, name, document):
        with open(os.path.join(os.path.dirname(cls.suite), name), "w") as f:
            json.dump(document, f)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def folders(self):
        target = tempfile.mkdtemp(dir=self.tmp)
        return os.path.join(target, "work"), os.path.join(target, "published")

    def tool(self, work, published, *args, morphodev=EXE):
        return subprocess.run([TOOL, self.suite, "--work", work, "--publish", published,
                               "--morphodev", morphodev, *args],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    def assert_same_as_reference(self, published):
        for condition in CONDITIONS:
            for run in ("run-01", "run-02", "run-03"):
                ours = os.path.join(published, condition, run)
                theirs = os.path.join(self.reference, condition, run)
                self.assertEqual(sorted(os.listdir(ours)),
                                 ["champion.json", "generations.csv", "species.csv"])
                self.assertEqual(rows_without_wall_time(os.path.join(ours, "generations.csv")),
                                 rows_without_wall_time(os.path.join(theirs, "generations.csv")))
                for name in ("champion.json", "species.csv"):
                    self.assertEqual(read(os.path.join(ours, name)), read(os.path.join(theirs, name)))
            self.assertEqual(read(os.path.join(published, condition, "summary.csv")),
                             read(os.path.join(self.reference, condition, "summary.csv")))
            with open(os.path.join(published, condition, "experiment.json")) as f:
                self.assertEqual(json.load(f)["name"], condition)

    def test_publishes_what_a_whole_suite_run_writes(self):
        work, published = self.folders()
        result = self.tool(work, published, "--jobs", "2")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn("6 runs to do in 2 conditions, 2 at a time", result.stdout)
        self.assertRegex(result.stdout, r"published \(1 of 6; about \d+ h \d\d min to go at "
                                        r"this rate\)")
        self.assertRegex(result.stdout, r"published \(6 of 6\)\n")
        self.assert_same_as_reference(published)
        self.assertTrue(os.path.isfile(os.path.join(work, "growth", "run-02", "run-02",
                                                    "checkpoint.json")))

    def test_an_unfinished_run_resumes_and_a_published_one_is_not_run_again(self):
        work, published = self.folders()
        subprocess.run([EXE, "run", os.path.join(os.path.dirname(self.suite), "growth.json"),
                        "--out", os.path.join(work, "growth", "run-02"), "--only-run", "2",
                        "--stop-after", "1", "--quiet", "--threads", "1"],
                       check=True, stdout=subprocess.DEVNULL)
        result = self.tool(work, published, "--jobs", "1")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn("growth/run-02: resumed", result.stdout)
        self.assertIn("growth/run-01: started", result.stdout)
        self.assert_same_as_reference(published)
        os.remove(os.path.join(published, "growth", "summary.csv"))
        again = self.tool(work, published)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn("0 runs to do", again.stdout)
        self.assertNotIn("started", again.stdout)
        self.assertEqual(read(os.path.join(published, "growth", "summary.csv")),
                         read(os.path.join(self.reference, "growth", "summary.csv")))

    def test_a_condition_is_summarised_when_its_last_run_is_published(self):
        work, published = self.folders()
        seen = os.path.join(self.tmp, "summary_seen")
        wrapper = os.path.join(self.tmp, "recording_morphodev")
        with open(wrapper, "w") as f:
            f.write("#!/bin/sh\n"
                    f"test -f {published}/nodev/summary.csv && echo yes >> {seen} "
                    f"|| echo no >> {seen}\n"
                    f'exec {EXE} "$@"\n')
        os.chmod(wrapper, 0o755)
        result = self.tool(work, published, "--jobs", "1", morphodev=wrapper)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        with open(seen) as f:  # three nodev runs, then three growth runs
            self.assertEqual(f.read().split(), ["no", "no", "no", "yes", "yes", "yes"])
        self.assert_same_as_reference(published)

    def test_conditions_chooses_and_orders(self):
        work, published = self.folders()
        result = self.tool(work, published, "--conditions", "growth", "--dry-run")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertIn("3 runs to do in 1 conditions", result.stdout)
        self.assertIn("--only-run 3", result.stdout)
        self.assertNotIn("nodev", result.stdout)
        self.assertFalse(os.path.exists(published))

    def test_a_failed_run_is_reported_with_its_command(self):
        work, published = self.folders()
        result = self.tool(work, published, "--conditions", "nodev", morphodev="/bin/false")
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn("nodev/run-01: failed, exit 1: /bin/false run", result.stdout)
        self.assertFalse(os.path.exists(os.path.join(published, "nodev", "run-01")))

    def test_nice_reaches_the_runs_and_their_autogroup(self):
        if not autogroups_writable():
            self.skipTest("no scheduler autogroups, or not allowed to set them here")
        work, published = self.folders()
        seen = os.path.join(self.tmp, "seen_nice")
        fake = os.path.join(self.tmp, "fake_morphodev")
        with open(fake, "w") as f:
            f.write("#!/bin/sh\n"
                    "for i in $(seq 50); do grep -q 'nice 7' /proc/self/autogroup && break; "
                    "sleep 0.1; done\n"
                    f"echo $(ps -o ni= -p $$) $(cat /proc/self/autogroup) > {seen}\nexit 1\n")
        os.chmod(fake, 0o755)
        result = self.tool(work, published, "--conditions", "nodev", "--jobs", "1",
                           "--nice", "7", morphodev=fake)
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        with open(seen) as f:
            nice, _, _, autogroup_nice = f.read().split()
        self.assertEqual((int(nice), autogroup_nice), (min(os.nice(0) + 7, 19), "7"))

    def test_an_unknown_condition_is_bad_input(self):
        work, published = self.folders()
        result = self.tool(work, published, "--conditions", "mr")
        self.assertEqual(result.returncode, 2)
        self.assertIn("--conditions: mr: not in", result.stderr)
        self.assertIn("(it has nodev, growth)", result.stderr)

    def test_an_experiment_that_does_not_state_its_generations_is_bad_input(self):
        folder = tempfile.mkdtemp(dir=self.tmp)
        with open(os.path.join(folder, "a.json"), "w") as f:
            json.dump({"name": "a", "runs": 2}, f)
        with open(os.path.join(folder, "suite.json"), "w") as f:
            json.dump({"name": "s", "experiments": ["a.json"]}, f)
        result = subprocess.run([TOOL, os.path.join(folder, "suite.json"), "--morphodev", EXE],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertIn(os.path.join(folder, "a.json") + ": /generations: expected it stated",
                      result.stderr)


if __name__ == "__main__":
    unittest.main()
