"""Builds synthetic results folders, trajectories and genomes with known properties for the tests."""

import csv
import json
import math
from pathlib import Path

import numpy as np
from morphodev_analysis import result_files as rf

BASE_FINAL = [0.91, 1.02, 0.85, 1.10, 0.97, 1.05, 0.88, 1.13, 0.94, 1.00]


def _write_csv(path, header, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def write_experiment(folder, name, finals, generations=30, development="development.none",
                     grow_until=None, parameter="leg_extension", write_summary=True,
                     write_config=True, physics="physics.ode"):
    """One experiment folder whose run r ends with best fitness finals[r-1].

    The best curve rises towards the final value; a morphology column grows linearly until
    grow_until (or stays at its final value when None).
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    if write_config:
        config = {"name": name, "seed": 1, "runs": len(finals), "generations": generations,
                  "development": {"plugin": development, "version": "1.0.0", "params": {}},
                  "physics": {"plugin": physics}, "fitness": {"plugin": "fitness.x"},
                  "robot": "robots/quadruped_8dof.json", "morphodev_version": "0.1.0"}
        (folder / "experiment.json").write_text(json.dumps(config, indent=2), encoding="utf-8")
    rng = np.random.default_rng(abs(hash(name)) % 2**32)
    summary = []
    for run, final in enumerate(finals, start=1):
        rows = []
        for g in range(generations):
            frac = 1.0 - math.exp(-g / (generations / 5.0))
            noise = rng.normal(0, 0.02) if g < generations - 1 else 0.0
            best = 0.2 + (final - 0.2) * frac / (1.0 - math.exp(-5.0 * (generations - 1) / generations)) + noise
            mean = best * 0.6
            morph = 0.075 if grow_until is None else 0.075 * min(g / grow_until, 1.0)
            rows.append([g, f"{best:.6f}", f"{mean:.6f}", f"{mean:.6f}", f"{mean * 0.9:.6f}",
                         f"{mean * 1.1:.6f}", 3, 50 * (g + 1), 11 + g // 10, 16 + g // 5,
                         f"{morph:.6f}", 1.0, 0, 0 if g == 0 else 3, 0.1])
        _write_csv(folder / rf.run_folder_name(run) / rf.GENERATIONS_FILE,
                   rf.generations_columns([parameter, "motion_range_scale"]), rows)
        # Species: one founder species of 50, splitting into two, then three (ids 1, 2, 3).
        species_rows = []
        for g in range(generations):
            k = 1 + min(g // 10, 2)
            sizes = [50 - 10 * (k - 1)] + [10] * (k - 1)
            species_rows += [[g, i + 1, size] for i, size in enumerate(sizes)]
        _write_csv(folder / rf.run_folder_name(run) / rf.SPECIES_FILE, rf.SPECIES_COLUMNS,
                   species_rows)
        summary.append([run, 1000 + run, f"{final:.6f}", f"{final:.6f}", generations - 1])
        (folder / rf.run_folder_name(run) / rf.CHAMPION_FILE).write_text(
            json.dumps({"fitness": final, "generation": generations - 1, "genome": genome()}),
            encoding="utf-8")
    if write_summary:
        _write_csv(folder / rf.SUMMARY_FILE, rf.SUMMARY_COLUMNS, summary)
    return folder


def suite_finals():
    """Known differences: growth_60 above nodev, mr_60 below it, growth_20 interleaved with it,
    mr_20 with ties (rounded to 0.1)."""
    base = BASE_FINAL
    return {
        "nodev": base,
        "growth_60": [v + 0.5 for v in base],
        "mr_60": [v - 0.4 for v in base],
        "growth_20": [v + 0.004 for v in base],
        "mr_20": [round(v + 0.05, 1) for v in base],
    }


def write_suite(root, conditions=None, robustness=True):
    """A suite folder with one experiment per condition (all of suite_finals() by default)."""
    root = Path(root)
    finals = suite_finals()
    for name in conditions or finals:
        dev = "development.none" if name == "nodev" else (
            "development.growth" if name.startswith("growth") else "development.motion_range")
        grow = None if name == "nodev" else 12
        write_experiment(root / name, name, finals[name], development=dev, grow_until=grow)
    if robustness:
        write_robustness(root / rf.ROBUSTNESS_FILE,
                         [c for c in ("nodev", "growth_60", "mr_60")
                          if c in (conditions or finals)])
    return root


def write_robustness(path, conditions, runs=10):
    """robustness.csv as `morphodev robustness` writes it: an unperturbed re-test ("none") and
    normalised fitness falling with the size of the perturbation."""
    rng = np.random.default_rng(7)
    rows = []
    for c in conditions:
        for run in range(1, runs + 1):
            rows.append([c, run, "none", 0, "1.5", "1"])
            for pert in ("leg_length", "motion_range"):
                for amount in (-0.10, -0.05, 0.05, 0.10):
                    norm = 1.0 - 1.5 * abs(amount) + rng.normal(0, 0.05)
                    rows.append([c, run, pert, amount, f"{norm * 1.5:.5f}", f"{norm:.5f}"])
    _write_csv(Path(path), rf.ROBUSTNESS_COLUMNS, rows)


def genome():
    """A small genome: sine and bias inputs, two hidden neurons, eight outputs, a recurrent link."""
    neurons = [{"id": 0, "type": "input", "bias": 0.0, "activation": "linear"},
               {"id": 1, "type": "bias", "bias": 0.0, "activation": "linear"}]
    neurons += [{"id": 2 + i, "type": "output", "bias": 0.1 * i,
                 "activation": "unsigned_sigmoid"} for i in range(8)]
    neurons += [{"id": 10, "type": "hidden", "bias": -0.5, "activation": "unsigned_sigmoid"},
                {"id": 11, "type": "hidden", "bias": 0.3, "activation": "unsigned_sigmoid"}]
    links, innov = [], 0
    for src in (0, 1):
        for out in range(2, 10):
            innov += 1
            links.append({"innovation": innov, "from": src, "to": out,
                          "weight": round(math.sin(innov) * 3, 3), "enabled": innov != 3,
                          "recurrent": False})
    extra = [(0, 10, 2.5, False), (10, 4, -4.0, False), (10, 11, 1.0, False),
             (11, 7, 0.7, False), (7, 11, -1.2, True), (11, 11, 0.5, True)]
    for src, dst, w, rec in extra:
        innov += 1
        links.append({"innovation": innov, "from": src, "to": dst, "weight": w, "enabled": True,
                      "recurrent": rec})
    return {"neurons": neurons, "links": links}


def write_trajectory(path, steps=30, dt=0.1):
    """A quadruped-like trajectory: a body box and four limbs moving forward along x."""
    bodies = [("body", (0.0, 0.0), (0.30, 0.15, 0.01))]
    for i, (x, y) in enumerate([(0.12, 0.1), (-0.12, 0.1), (0.12, -0.1), (-0.12, -0.1)]):
        bodies.append((f"leg{i}", (x, y), (0.025, 0.005, 0.15)))
    rows = []
    for k in range(steps + 1):
        t = k * dt
        x0 = 0.05 * k
        for name, (dx, dy), size in bodies:
            angle = 0.3 * math.sin(k + (0 if dx > 0 else math.pi)) if name != "body" else 0.0
            z = 0.16 if name == "body" else 0.08
            qw, qy = math.cos(angle / 2), math.sin(angle / 2)
            rows.append([f"{t:.3f}", name, x0 + dx, dy, z, qw, 0.0, qy, 0.0, *size])
    _write_csv(Path(path), ["time", "body", "x", "y", "z", "qw", "qx", "qy", "qz", "sx", "sy",
                            "sz"], rows)
    return path
