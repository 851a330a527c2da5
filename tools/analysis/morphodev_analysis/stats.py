"""Per-condition statistics and the two-sided Mann-Whitney comparison against a baseline."""

import numpy as np
import pandas as pd
from scipy import stats

from . import style

#: Largest sample size for which the exact Mann-Whitney distribution is used (no ties).
EXACT_LIMIT = 50


def describe(values):
    """(n, median, q25, q75) of a sample; quartiles by linear interpolation."""
    values = np.asarray(values, dtype=float)
    if len(values) == 0:
        return 0, np.nan, np.nan, np.nan
    q25, median, q75 = np.percentile(values, [25, 50, 75])
    return len(values), float(median), float(q25), float(q75)


def mann_whitney(a, b):
    """Two-sided Mann-Whitney U test of a against b: (U of a, p-value, method).

    Exact distribution when there are no ties and both samples have at most EXACT_LIMIT values
    (as R's wilcox.test does); otherwise the normal approximation with tie and continuity
    correction. Identical constant samples give p = 1.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if len(a) == 0 or len(b) == 0:
        return np.nan, np.nan, "none"
    pooled = np.concatenate([a, b])
    if np.all(pooled == pooled[0]):
        return len(a) * len(b) / 2.0, 1.0, "constant"
    ties = len(np.unique(pooled)) < len(pooled)
    method = "exact" if not ties and max(len(a), len(b)) <= EXACT_LIMIT else "asymptotic"
    res = stats.mannwhitneyu(a, b, alternative="two-sided", method=method)
    return float(res.statistic), float(min(res.pvalue, 1.0)), method


def normal_cc_p(u, n_a, n_b):
    """The paper's test: two-sided p of U under the normal approximation with continuity
    correction and no tie correction, 2 P(Z >= (|U - n_a n_b / 2| - 1/2) / sd) with
    sd = sqrt(n_a n_b (n_a + n_b + 1) / 12).

    The IJCNN 2020 study's seven published p-values are exactly this for whole-number U
    (n = 20 + 20); on samples without ties it is what scipy's asymptotic Mann-Whitney gives.
    """
    if not (n_a and n_b) or u is None or not np.isfinite(u):
        return np.nan
    sd = np.sqrt(n_a * n_b * (n_a + n_b + 1) / 12.0)
    z = max(abs(u - n_a * n_b / 2.0) - 0.5, 0.0) / sd
    return float(min(1.0, 2.0 * stats.norm.sf(z)))


def pairwise_superiority(x, y, axis=-1):
    """P(X > Y) + P(X = Y) / 2 over all pairs, along axis (vectorised for scipy's bootstrap)."""
    x = np.moveaxis(np.asarray(x, dtype=float), axis, -1)
    y = np.moveaxis(np.asarray(y, dtype=float), axis, -1)
    greater = (x[..., :, None] > y[..., None, :]).mean(axis=(-2, -1))
    equal = (x[..., :, None] == y[..., None, :]).mean(axis=(-2, -1))
    return greater + 0.5 * equal


#: Resamples of the bootstrap interval of the probability of superiority, and its seed.
BOOTSTRAP_RESAMPLES = 10000
BOOTSTRAP_SEED = 2020


def superiority(a, b, level=0.95):
    """(A, low, high): the probability that a run of a ends above a run of b (ties count half;
    A = U_a / (n_a n_b), the effect size of the Mann-Whitney test, 0.5 for no difference) and its
    percentile bootstrap interval at level (scipy.stats.bootstrap, runs resampled within each
    sample, fixed seed: the same data give the same interval; none for a sample of one run)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if len(a) == 0 or len(b) == 0:
        return np.nan, np.nan, np.nan
    value = float(pairwise_superiority(a, b))
    if min(len(a), len(b)) < 2:
        return value, np.nan, np.nan
    if np.all(np.concatenate([a, b]) == a[0]):
        return value, value, value
    result = stats.bootstrap((a, b), pairwise_superiority, vectorized=True, paired=False,
                             n_resamples=BOOTSTRAP_RESAMPLES, confidence_level=level,
                             method="percentile",
                             random_state=np.random.default_rng(BOOTSTRAP_SEED))
    interval = result.confidence_interval
    return value, float(interval.low), float(interval.high)


def stars(p):
    """Significance stars: *** p<0.001, ** p<0.01, * p<0.05, 'n.s.' otherwise."""
    if p is None or not np.isfinite(p):
        return ""
    if p < 0.001:
        return "***"
    if p < 0.01:
        return "**"
    if p < 0.05:
        return "*"
    return "n.s."


def verdict(p, median, base_median, u, n_a, n_b, alpha, base_label):
    """"better than X", "worse than X" or "not significant" at alpha, by the medians' direction.

    When the medians are equal the direction comes from U against its mean n_a*n_b/2.
    """
    if p is None or not np.isfinite(p):
        return ""
    if p >= alpha:
        return "not significant"
    if median != base_median:
        better = median > base_median
    else:
        better = u > n_a * n_b / 2.0
    return f"{'better' if better else 'worse'} than {base_label}"


def comparison_table(experiments, baseline=None, alpha=0.05):
    """One row per condition: condition, label, n, median, q25, q75, U, p_value (exact test when
    it applies, see mann_whitney; its method in test), p_normal_cc (the paper's normal
    approximation, see normal_cc_p), A, A_low, A_high (probability of superiority over the
    baseline and its 95 % interval, see superiority), stars and verdict (both from p_value)."""
    base = next((e for e in experiments if e.name == baseline), None)
    base_values = base.final_best() if base is not None else None
    base_label = style.label(baseline) if baseline else ""
    base_median = describe(base_values)[1] if base is not None else None
    rows = []
    for exp in experiments:
        values = exp.final_best()
        n, median, q25, q75 = describe(values)
        row = {"condition": exp.name, "label": style.label(exp.name), "n": n, "median": median,
               "q25": q25, "q75": q75, "U": np.nan, "p_value": np.nan, "test": "",
               "p_normal_cc": np.nan, "A": np.nan, "A_low": np.nan, "A_high": np.nan,
               "stars": "", "verdict": ""}
        if base is not None and exp is base:
            row["verdict"] = "baseline"
        elif base is not None:
            u, p, method = mann_whitney(values, base_values)
            a, low, high = superiority(values, base_values)
            row.update(A=a, A_low=low, A_high=high)
            row.update(U=u, p_value=p, test=method, stars=stars(p),
                       p_normal_cc=normal_cc_p(u, n, len(base_values)),
                       verdict=verdict(p, median, base_median, u, n, len(base_values), alpha,
                                       base_label))
        rows.append(row)
    return pd.DataFrame(rows)


def choose_baseline(experiments, requested=None):
    """The baseline condition: the requested name, else nodev, else the development.none one."""
    names = [e.name for e in experiments]
    if requested:
        return requested if requested in names else None
    for e in experiments:
        if e.name.lower() == "nodev":
            return e.name
    for e in experiments:
        if e.development_plugin() == "development.none":
            return e.name
    return None


def generation_bands(exp, column="best"):
    """Per generation, across runs: generation, median, q25, q75 and the number of runs."""
    frames = [df[["generation", column]].assign(run=r) for r, df in exp.generations.items()
              if column in df.columns]
    if not frames:
        return pd.DataFrame(columns=["generation", "median", "q25", "q75", "runs"])
    long = pd.concat(frames, ignore_index=True)
    grouped = long.groupby("generation")[column]
    out = pd.DataFrame({
        "median": grouped.median(),
        "q25": grouped.quantile(0.25),
        "q75": grouped.quantile(0.75),
        "runs": grouped.count(),
    }).reset_index()
    return out


def best_run(exp):
    """The run number whose final-generation best is highest (ties: lowest run number)."""
    s = exp.summary.sort_values(["final_best", "run"], ascending=[False, True])
    return int(s["run"].iloc[0])


def development_end(exp):
    """Last generation at which a morphology parameter still changes in any run, or None."""
    last = None
    for df in exp.generations.values():
        for col in exp.morphology_columns():
            if col not in df.columns:
                continue
            values = pd.to_numeric(df[col], errors="coerce").to_numpy()
            changed = np.flatnonzero(np.abs(np.diff(values)) > 1e-12)
            if len(changed):
                g = int(df["generation"].iloc[changed[-1] + 1])
                last = g if last is None else max(last, g)
    return last


def robustness_table(rob):
    """Per condition, perturbation and amount: n, median, q25, q75 of the normalised fitness."""
    rows = []
    for (cond, pert, amount), grp in rob.groupby(["condition", "perturbation", "amount"]):
        n, median, q25, q75 = describe(grp["normalised"].dropna())
        rows.append({"condition": cond, "label": style.label(cond), "perturbation": pert,
                     "amount": amount, "n": n, "median": median, "q25": q25, "q75": q75})
    df = pd.DataFrame(rows)
    if len(df):
        df["_k"] = df["condition"].map(style.sort_key)
        df = df.sort_values(["_k", "perturbation", "amount"]).drop(columns="_k")
    return df.reset_index(drop=True)
