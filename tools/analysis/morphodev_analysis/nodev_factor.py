"""How much lower NoDev would have to end for morphodev's conditions to give the paper's effect
sizes: the factor f on NoDev's final fitness whose A(condition, f x NoDev) come closest to the
paper's A against NoDev (nodev_factor.*)."""

import numpy as np
import pandas as pd

from . import paper_2020, stats, style, tables

#: The factors tried, and the bootstrap's resamples and seed.
FACTORS = np.round(np.arange(0.50, 1.5001, 0.005), 3)
RESAMPLES = 1000
SEED = 1
#: Pairs of simulated studies in the test of chance alone.
CHANCE_STUDIES = 2000


def superiority(a, b):
    """A: the probability that a run of a ends above a run of b (ties half)."""
    return float(stats.pairwise_superiority(a, b))


def fit_factor(nodev, runs, targets, factors=FACTORS):
    """(f, rms): the factor of factors minimising the mean squared difference between
    A(runs[c], f x nodev) and the closest of targets[c], over the conditions of targets."""
    scaled = np.asarray(factors, float)[:, None] * np.asarray(nodev, float)[None, :]
    errors = np.zeros(len(factors))
    for c, target in targets.items():
        x = np.asarray(runs[c], float)
        a = stats.pairwise_superiority(np.broadcast_to(x, (len(scaled), len(x))), scaled)
        errors += np.min([(a - t) ** 2 for t in target], axis=0)
    i = int(np.argmin(errors))
    return float(factors[i]), float(np.sqrt(errors[i] / len(targets)))


def complete_conditions(finals):
    """The conditions of finals ({condition: final fitness of each run}) that the paper tests
    against NoDev and that have the paper's number of runs, in the paper's order."""
    return [name for name in sorted(paper_2020.PUBLISHED, key=style.sort_key)
            if name in finals and len(finals[name]) == paper_2020.RUNS]


def paper_targets(finals):
    """(runs, targets): the complete conditions of finals (see complete_conditions) that the
    paper gives A for, with the paper's A."""
    runs, targets = {}, {}
    for name in complete_conditions(finals):
        target = paper_2020.published_superiority(name)
        if target:
            runs[name], targets[name] = finals[name], target
    return runs, targets


def chance(nodev, runs, targets, factor, rms_unscaled, rng, studies=CHANCE_STUDIES):
    """How often chance alone gives the observed fit: pairs of studies of the paper's size drawn
    from morphodev's runs (with replacement), the second in the role of the paper (its A given
    in both directions where the paper gives no direction). Returns the share of pairs whose
    fitted factor is at most factor, the share whose difference at factor 1 is at least
    rms_unscaled, the 2.5 and 97.5 percentiles of the fitted factor, and the share of the
    second studies whose best NoDev run is at most the paper's best NoDev individual."""
    fitted, unscaled, best = [], [], []
    for _ in range(studies):
        own_nodev = rng.choice(nodev, paper_2020.RUNS)
        own = {c: rng.choice(v, paper_2020.RUNS) for c, v in runs.items()}
        other_nodev = rng.choice(nodev, paper_2020.RUNS)
        best.append(other_nodev.max())
        other = {}
        for c, v in runs.items():
            a = superiority(rng.choice(v, paper_2020.RUNS), other_nodev)
            other[c] = (a,) if len(targets[c]) == 1 else (a, 1 - a)
        fitted.append(fit_factor(own_nodev, own, other)[0])
        unscaled.append(fit_factor(own_nodev, own, other, factors=[1.0])[1])
    fitted = np.asarray(fitted)
    low, high = np.percentile(fitted, [2.5, 97.5])
    return {"chance_p_factor": float(np.mean(fitted <= factor + 1e-9)),
            "chance_p_rms": float(np.mean(np.asarray(unscaled) >= rms_unscaled - 1e-9)),
            "chance_low": float(low), "chance_high": float(high),
            "chance_p_best": float(np.mean(np.asarray(best)
                                           <= paper_2020.BEST_INDIVIDUAL["nodev"]))}


def verdicts_at_factor(finals, factor, alpha=0.05):
    """The paper's verdict against NoDev beside morphodev's by the paper's test (normal_cc_p),
    with NoDev as run and with NoDev x factor: one row per condition of finals ({condition:
    final fitness of each run}, NoDev's included) that is complete (see complete_conditions).
    fitted: whether the paper gives A for it, so that the factor was fitted on it."""
    nodev = np.asarray(finals["nodev"], float)
    rows = []
    for name in complete_conditions(finals):
        x = np.asarray(finals[name], float)
        row = {"condition": name, "label": style.label(name),
               "paper_verdict": paper_2020.PUBLISHED[name][2],
               "fitted": bool(paper_2020.published_superiority(name))}
        for suffix, base in (("", nodev), ("_scaled", factor * nodev)):
            u, _, _ = stats.mann_whitney(x, base)
            p = stats.normal_cc_p(u, len(x), len(base))
            row["p" + suffix] = p
            row["verdict" + suffix] = stats.verdict(p, np.median(x), np.median(base), u, len(x),
                                                    len(base), alpha, "NoDev")
        rows.append(row)
    return pd.DataFrame(rows)


def nodev_factor(experiments):
    """(summary dict, per-condition DataFrame, verdicts_at_factor DataFrame), or None without
    NoDev and two complete conditions the paper gives A for. Complete: the paper's number of
    runs."""
    by_name = {e.name: e for e in experiments}
    if "nodev" not in by_name or len(by_name["nodev"].summary) != paper_2020.RUNS:
        return None
    nodev = by_name["nodev"].final_best()
    finals = {name: e.final_best() for name, e in by_name.items()}
    runs, targets = paper_targets(finals)
    if len(targets) < 2:
        return None
    factor, rms = fit_factor(nodev, runs, targets)
    rng = np.random.default_rng(SEED)
    boot = [fit_factor(rng.choice(nodev, len(nodev)),
                       {c: rng.choice(v, len(v)) for c, v in runs.items()}, targets)[0]
            for _ in range(RESAMPLES)]
    low, high = np.percentile(boot, [2.5, 97.5])
    summary = {"factor": factor, "low": float(low), "high": float(high), "rms": rms,
               "rms_unscaled": fit_factor(nodev, runs, targets, factors=[1.0])[1],
               "nodev_best_scaled": factor * float(nodev.max()), "conditions": len(targets)}
    summary.update(chance(nodev, runs, targets, factor, summary["rms_unscaled"], rng))
    rows = [{"condition": c, "label": style.label(c), "A": superiority(runs[c], nodev),
             "A_scaled": superiority(runs[c], factor * nodev),
             "paper_A": "/".join(f"{t:.4g}" for t in targets[c])} for c in targets]
    return summary, pd.DataFrame(rows), verdicts_at_factor(finals, factor)


def nodev_factor_markdown(summary, table, verdicts):
    """The factor, its interval, each condition's A as run, scaled and in the paper, and the
    verdicts by the paper's test at the factor."""
    lines = [f"The factor on NoDev's final fitness whose effect sizes come closest to the paper's "
             f"(least squares over {summary['conditions']} conditions; for a condition whose "
             f"direction the paper does not give, the closer of its two values): "
             f"**{summary['factor']:.3f}**, 95 % bootstrap interval [{summary['low']:.3f}, "
             f"{summary['high']:.3f}] ({RESAMPLES} resamplings of every condition's runs). "
             f"Root-mean-square difference from the paper's A: {summary['rms']:.3f} "
             f"(NoDev as run: {summary['rms_unscaled']:.3f}). NoDev's best run times the "
             f"factor: {summary['nodev_best_scaled']:.3f} m.", "",
             f"Chance alone: of {CHANCE_STUDIES} pairs of studies of the paper's size drawn from "
             f"morphodev's runs, the second in the paper's role, "
             f"{100 * summary['chance_p_factor']:.1f} % give a factor of at most "
             f"{summary['factor']:.3f} (95 % of them lie in [{summary['chance_low']:.3f}, "
             f"{summary['chance_high']:.3f}]) and {100 * summary['chance_p_rms']:.1f} % a "
             f"difference at factor 1 of at least {summary['rms_unscaled']:.3f}; in "
             f"{100 * summary['chance_p_best']:.1f} % the best NoDev run of the second is at "
             f"most the paper's best NoDev individual "
             f"({paper_2020.BEST_INDIVIDUAL['nodev']:.2f} m).", "",
             "| condition | A, NoDev as run | A, NoDev x factor | paper A |", "|---|---|---|---|"]
    for _, r in table.iterrows():
        lines.append(f"| {r['label']} | {r['A']:.2f} | {r['A_scaled']:.2f} | {r['paper_A']} |")
    lines += ["", f"Verdicts against NoDev by the paper's test (normal approximation with "
              f"continuity correction, p < 0.05), NoDev as run and NoDev x "
              f"{summary['factor']:.3f}; the factor was fitted on the conditions marked *fitted*, "
              f"the others test it (the paper gives their verdict only):", "",
              "| condition | the paper | p, NoDev as run | verdict | p, NoDev x factor | verdict "
              "| |", "|---|---|---|---|---|---|---|"]
    for _, r in verdicts.iterrows():
        lines.append(f"| {r['label']} | {r['paper_verdict']} | {r['p']:.4f} | {r['verdict']} | "
                     f"{r['p_scaled']:.4f} | {r['verdict_scaled']} | "
                     f"{'fitted' if r['fitted'] else ''} |")
    return "\n".join(lines) + "\n"


def write_nodev_factor(summary, table, verdicts, out_dir):
    """Writes nodev_factor.md, nodev_factor.csv (the summary repeated on every row) and
    nodev_factor_verdicts.csv; returns the paths."""
    csv_table = table.assign(**{key: summary[key]
                                for key in ("factor", "low", "high", "rms", "rms_unscaled",
                                            "chance_p_factor", "chance_p_rms", "chance_low",
                                            "chance_high", "chance_p_best")})
    _, paths = tables.write_markdown_and_csv("nodev_factor",
                                             nodev_factor_markdown(summary, table, verdicts),
                                             csv_table, out_dir)
    verdicts_path = out_dir / "nodev_factor_verdicts.csv"
    verdicts.to_csv(verdicts_path, index=False, float_format="%.6g")
    return paths + [verdicts_path]
