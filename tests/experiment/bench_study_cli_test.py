"""`morphodev bench study` measures whole runs by default and predicts the study from them.

Usage: bench_study_cli_test.py MORPHODEV EXPERIMENT SUITE

EXPERIMENT is a seconds-long experiment. By default the bench runs one whole run (the
experiment's generations) per thread; its report adds up (genomes, simulated and reused, the
prediction from the CPU per genome), reuse off simulates every genome, a shorter sample says
that it stands for whole runs, and a negative --generations is refused with exit code 2.
"""
import json
import subprocess
import sys


def morphodev(*args, expect=0):
    run = subprocess.run([EXE, *args], capture_output=True, text=True)
    print(f"$ morphodev {' '.join(args)}  -> {run.returncode}\n{run.stdout}{run.stderr}")
    assert run.returncode == expect, f"expected exit {expect}, got {run.returncode}"
    return run


def bench(*args):
    return json.loads(morphodev("bench", "study", "--experiment", EXPERIMENT, "--suite", SUITE,
                                "--threads", "2", "--json", *args).stdout)


def main():
    global EXE, EXPERIMENT, SUITE
    EXE, EXPERIMENT, SUITE = sys.argv[1:4]
    with open(EXPERIMENT) as f:
        experiment = json.load(f)
    generations = experiment["generations"]
    population = experiment["neat"]["population_size"]

    report = bench()
    assert report["generations"] == generations and report["whole_runs"], report
    assert report["runs"] == 2, "one run per thread by default"
    assert report["genomes"] == 2 * generations * population, report
    assert report["simulated"] + report["reused"] == report["genomes"], report
    assert 0 < report["reused"] < report["genomes"], "unchanged elites are reused"
    assert abs(report["reused_share"] - report["reused"] / report["genomes"]) < 1e-12
    assert report["study_evaluations"] == 13 * 20 * 300 * 50, report
    idle = report["study_evaluations"] * report["cpu_ms_per_genome"] / 1000 / report["threads"]
    assert abs(report["predicted_study_wall_s_idle"] - idle) <= 1e-9 * idle, report

    off = bench("--no-reuse")
    assert off["reused"] == 0 and off["simulated"] == off["genomes"] == report["genomes"], off

    short = morphodev("bench", "study", "--experiment", EXPERIMENT, "--suite", SUITE,
                      "--threads", "2", "--generations", "2", "--runs", "1").stdout
    assert "1 runs x 2 generations" in short, short
    assert f"the first 2 of {generations} generations" in short, short

    refused = morphodev("bench", "study", "--experiment", EXPERIMENT, "--generations", "-1",
                        expect=2)
    assert "--generations" in refused.stderr and "0 (the experiment's own) or more" in \
        refused.stderr, refused.stderr
    print("bench study: whole runs by default, report consistent, bad --generations refused")


if __name__ == "__main__":
    main()
