"""Results replay the robot they were made with after the robot file changes.

Usage: robot_change_test.py MORPHODEV EXPERIMENT ROBOT WORKDIR

Runs a tiny experiment on a copy of ROBOT, then makes the torso heavier in that copy:
`evaluate` still reproduces every champion's recorded fitness exactly and says the file
differs, `robustness` and `compare RESULTS` give what they gave before the change, and the
changed body really does change the fitness; `compare` without `--physics` takes every physics
plugin found. Results without the recorded robot (as written
before morphodev recorded it) fall back to the file, with a note.
"""
import json
import os
import shutil
import subprocess
import sys


def morphodev(*args, expect):
    run = subprocess.run([EXE, *args], capture_output=True, text=True)
    print(f"$ morphodev {' '.join(args)}  -> {run.returncode}\n{run.stdout}{run.stderr}")
    assert run.returncode == expect, f"expected exit {expect}, got {run.returncode}"
    return run


def write_json(path, value):
    with open(path, "w") as f:
        json.dump(value, f, indent=2)


def without_timing(compare_json):
    report = json.loads(compare_json)
    report.pop("cpu_ms_per_evaluation")
    return report


def main():
    global EXE
    EXE, experiment, robot, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    robot_copy = os.path.join(work, "robot.json")
    shutil.copy(robot, robot_copy)
    config = json.load(open(experiment))
    config["robot"] = "robot.json"
    config["runs"] = 2
    exp_copy = os.path.join(work, "experiment.json")
    write_json(exp_copy, config)
    out = os.path.join(work, "out")
    morphodev("run", exp_copy, "--out", out, "--quiet", expect=0)
    recorded = json.load(open(os.path.join(out, "experiment.json")))
    assert recorded["robot_model"] == json.load(open(robot)), "the robot is not recorded"

    champion = os.path.join(out, "run-01", "champion.json")
    compare_args = ("compare", out, "--physics", "physics.ode", "--genomes", "0",
                    "--champion", champion, "--json")
    before = morphodev("evaluate", out, expect=0)
    assert "note:" not in before.stderr
    morphodev("robustness", out, "--out", os.path.join(work, "before.csv"), expect=0)
    compare_before = without_timing(morphodev(*compare_args, expect=0).stdout)
    # Without --physics, compare takes every physics plugin found.
    listing = json.loads(morphodev("plugins", "--json", expect=0).stdout)
    physics = sorted(p["name"] for p in listing["plugins"] if p["kind"] == "physics")
    every = json.loads(morphodev("compare", out, "--genomes", "1", "--json", expect=0).stdout)
    assert every["backends"] == physics and len(physics) >= 2, every["backends"]

    body = json.load(open(robot_copy))
    body["bodies"][0]["mass"] *= 1.5
    write_json(robot_copy, body)

    # Re-evaluation exits 1 when a champion's fitness differs from the recorded one.
    after = morphodev("evaluate", out, expect=0)
    assert "has changed" in after.stderr and robot_copy in after.stderr, "no notice"
    morphodev("robustness", out, "--out", os.path.join(work, "after.csv"), expect=0)
    assert open(os.path.join(work, "before.csv")).read() == \
        open(os.path.join(work, "after.csv")).read(), "robustness changed with the robot file"
    compare_after = morphodev(*compare_args, expect=0)
    assert "has changed" in compare_after.stderr
    assert without_timing(compare_after.stdout) == compare_before
    # The heavier torso does change the fitness: under the edited file the check fails.
    morphodev("evaluate", out, "--experiment", exp_copy, expect=1)

    # A removed robot file: the recorded copy still serves.
    os.rename(robot_copy, robot_copy + ".moved")
    gone = morphodev("evaluate", out, expect=0)
    assert "cannot be read" in gone.stderr
    os.rename(robot_copy + ".moved", robot_copy)

    # Results from before the robot was recorded use the file as it is now, and say so.
    del recorded["robot_model"]
    write_json(os.path.join(out, "experiment.json"), recorded)
    old = morphodev("evaluate", out, expect=1)
    assert "records no copy of its robot" in old.stderr
    shutil.copy(robot, robot_copy)
    old = morphodev("evaluate", out, expect=0)
    assert "records no copy of its robot" in old.stderr
    print("ok: results replay the robot they were made with")


if __name__ == "__main__":
    main()
