#!/usr/bin/python3
"""Sets runs made with multineat_learner beside morphodev's runs of the same conditions.

    tools/multineat_learner/compare.py results/paper_2020_multineat results/paper_2020

For each condition of the second (a results folder, read as `morphodev analyze` reads it) that
the first has runs of (CONDITION/seed-NN.csv): the final best fitness of both learners, the
two-sided Mann-Whitney test and the effect size A of MultiNEAT's runs against morphodev's, and
the population over generations 150-299 (median number of species, median of each run's
population median and mean as shares of its best). With NoDev and Growth-60 in the
first folder, also Growth-60 against NoDev within MultiNEAT's runs; with NoDev, also how far
the paper's effect sizes are from the second folder's complete conditions against MultiNEAT's
NoDev (root-mean-square difference, and the factor on that NoDev that fits best: analysis.md).
"""

import glob
import os
import sys

import numpy as np
import pandas as pd

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "analysis"))
from morphodev_analysis import nodev_factor, results, stats  # noqa: E402
from morphodev_analysis.errors import run_main  # noqa: E402

LATE = slice(150, 300)  # generations 150-299


def late_population(runs):
    """(species, median/best, mean/best): medians over runs of each run's means over the late
    generations."""
    return (float(np.median(np.concatenate([r.species.values[LATE] for r in runs]))),
            float(np.median([(r["median"] / r.best).values[LATE].mean() for r in runs])),
            float(np.median([(r["mean"] / r.best).values[LATE].mean() for r in runs])))


def describe(x):
    n, median, q25, q75 = stats.describe(x)
    return f"n {n}, median {median:.3f} [{q25:.3f}, {q75:.3f}], range {x.min():.3f}-{x.max():.3f}"


def test(a, b):
    u, p, method = stats.mann_whitney(a, b)
    effect, low, high = stats.superiority(a, b)
    return f"U {u:.0f}, p {p:.3f} ({method}), A {effect:.2f} [{low:.2f}, {high:.2f}]"


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    multineat_dir, morphodev_dir = argv[1], argv[2]
    experiments, _ = results.load_results(morphodev_dir)
    morphodev = {e.path.name: e for e in experiments}
    finals = {}
    for condition in sorted(morphodev):
        paths = sorted(glob.glob(os.path.join(multineat_dir, condition, "seed-*.csv")))
        if not paths:
            continue
        mn = [pd.read_csv(f) for f in paths]
        md = list(morphodev[condition].generations.values())
        mn_finals = finals[condition] = np.array([r.best.values[-1] for r in mn])
        md_finals = morphodev[condition].final_best()
        print(f"{condition}: MultiNEAT {describe(mn_finals)}; morphodev {describe(md_finals)}")
        print(f"  MultiNEAT against morphodev: {test(mn_finals, md_finals)}")
        for name, runs in (("MultiNEAT", mn), ("morphodev", md)):
            species, median_share, mean_share = late_population(runs)
            print(f"  {name}, generations 150-299: species {species:.0f}, population median "
                  f"{median_share:.2f} and mean {mean_share:.2f} of the best")
    if "nodev" in finals:
        runs, targets = nodev_factor.paper_targets(
            {c: e.final_best() for c, e in morphodev.items()})
        if targets:
            _, rms = nodev_factor.fit_factor(finals["nodev"], runs, targets, [1.0])
            factor, fitted = nodev_factor.fit_factor(finals["nodev"], runs, targets)
            print(f"paper's effect sizes against MultiNEAT's nodev ({len(targets)} conditions of "
                  f"{morphodev_dir}): rms difference {rms:.3f}; factor {factor:.3f} "
                  f"(rms {fitted:.3f})")
    if "nodev" in finals and "growth_60" in finals:
        print(f"growth_60 against nodev, MultiNEAT: {test(finals['growth_60'], finals['nodev'])}")
    return 0 if finals else 1


if __name__ == "__main__":
    sys.exit(run_main(main, sys.argv))
