"""`morphodev bench neat`: pooled seeds, thread-count independence and bad --seeds values."""

import json
import os
import subprocess
import unittest

EXE = os.environ["MORPHODEV_EXE"]
XOR = ["bench", "neat", "xor", "--profile", "neat2002", "--max-generations", "30", "--json"]


def bench(*args):
    out = subprocess.run([EXE, *XOR, *args], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


class PooledSeeds(unittest.TestCase):
    def test_seeds_pool_the_runs_of_each_seed(self):
        pooled = bench("--runs", "3", "--seeds", "4-5", "--threads", "2")
        alone = [bench("--runs", "3", "--seed", str(s), "--threads", "2") for s in (4, 5)]
        self.assertEqual(pooled["seeds"], [4, 5])
        self.assertEqual(pooled["runs"], 6)
        self.assertEqual(pooled["per_run"], [dict(r, base_seed=s) for a, s in zip(alone, (4, 5))
                                             for r in a["per_run"]])
        solved = [r["evaluations"] for r in pooled["per_run"] if r["solved"]]
        self.assertEqual(pooled["solved"], len(solved))
        self.assertEqual(pooled["failures"], 6 - len(solved))
        self.assertAlmostEqual(pooled["evaluations_mean"], sum(solved) / len(solved))
        self.assertAlmostEqual(pooled["evaluations_se"],
                               pooled["evaluations_sd"] / len(solved) ** 0.5)
        for entry, single in zip(pooled["per_seed"], alone):
            self.assertEqual(entry["solved"], single["solved"])
            self.assertEqual(entry["evaluations_mean"], single["evaluations_mean"])

    def test_the_figures_do_not_depend_on_the_thread_count(self):
        args = [EXE, *XOR, "--runs", "4", "--seeds", "1-2"]
        one = subprocess.run(args + ["--threads", "1"], capture_output=True, check=True).stdout
        two = subprocess.run(args + ["--threads", "2"], capture_output=True, check=True).stdout
        self.assertEqual(one, two)


class DefaultProfile(unittest.TestCase):
    def test_without_profile_the_2002_profile_runs(self):
        args = ["bench", "neat", "xor", "--max-generations", "30", "--json", "--runs", "3"]
        plain = subprocess.run([EXE, *args], capture_output=True, text=True, check=True)
        self.assertEqual(json.loads(plain.stdout)["profile"], "neat2002")
        self.assertEqual(plain.stdout, subprocess.run(
            [EXE, *args, "--profile", "neat2002"], capture_output=True, text=True,
            check=True).stdout)

    def test_the_code_profile_on_pole_nv_does_not_depend_on_the_thread_count(self):
        args = [EXE, "bench", "neat", "pole-nv", "--profile", "neat2002-code", "--runs", "2",
                "--seed", "7", "--max-generations", "8", "--json"]
        one = subprocess.run(args + ["--threads", "1"], capture_output=True, check=True).stdout
        two = subprocess.run(args + ["--threads", "2"], capture_output=True, check=True).stdout
        self.assertEqual(one, two)
        self.assertEqual(json.loads(one)["runs"], 2)

    def test_the_code_profile_is_named_in_the_output(self):
        args = ["bench", "neat", "xor", "--max-generations", "5", "--json", "--runs", "2",
                "--profile", "neat2002-code"]
        out = json.loads(subprocess.run([EXE, *args], capture_output=True, text=True,
                                        check=True).stdout)
        self.assertEqual(out["profile"], "neat2002-code")
        self.assertTrue(out["parameters"]["parallel_recurrent_links"])


class BadSeeds(unittest.TestCase):
    def test_a_bad_range_is_exit_2_naming_the_option(self):
        for bad in ("3-1", "a-b", "7", "1-", "1-5000"):
            with self.subTest(seeds=bad):
                out = subprocess.run([EXE, *XOR, "--seeds", bad], capture_output=True, text=True)
                self.assertEqual(out.returncode, 2)
                self.assertIn("--seeds", out.stderr)
                self.assertIn("expected A-B", out.stderr)

    def test_seed_and_seeds_exclude_each_other(self):
        out = subprocess.run([EXE, *XOR, "--seeds", "1-2", "--seed", "3"], capture_output=True,
                             text=True)
        self.assertEqual(out.returncode, 2)
        self.assertIn("excludes", out.stderr)


if __name__ == "__main__":
    unittest.main()
