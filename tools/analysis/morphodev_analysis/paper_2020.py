"""What the IJCNN 2020 study published about its conditions (Naya-Varela, Faina and Duro, "An
Experiment in Morphological Development for Learning ANN Based Controllers", IJCNN 2020; the
table of Mann-Whitney tests against NoDev, docs/study.md#results), for setting morphodev's
results beside it."""

#: n per condition in the paper's tests (20 runs each).
RUNS = 20

#: condition -> (U, p-value, verdict) as published. U is the smaller of the two samples' U
#: statistics; the p-values are the normal approximation with continuity correction. The paper
#: prints U and p only for Growth-N and MR-60 and states that no MR condition differs from NoDev.
PUBLISHED = {
    "growth_20": (135, 0.08103, "not significant"),
    "growth_40": (133, 0.07205, "not significant"),
    "growth_60": (85, 0.00195, "better than NoDev"),
    "growth_80": (115, 0.02227, "better than NoDev"),
    "growth_100": (105, 0.01058, "better than NoDev"),
    "growth_120": (132, 0.06787, "not significant"),
    "mr_20": (None, None, "not significant"),
    "mr_40": (None, None, "not significant"),
    "mr_60": (170, 0.42488, "not significant"),
    "mr_80": (None, None, "not significant"),
    "mr_100": (None, None, "not significant"),
    "mr_120": (None, None, "not significant"),
}

#: The best individual the paper reports over a condition's 20 runs (m).
BEST_INDIVIDUAL = {"nodev": 1.78, "growth_60": 2.14}


def published_superiority(condition):
    """The paper's effect as probabilities of superiority over NoDev, A = U / (20 x 20) for the
    condition's sample: one value when the verdict gives the direction, both directions when
    it does not, () when the paper gives no U."""
    u, _, verdict = PUBLISHED[condition]
    if u is None:
        return ()
    smaller = u / (RUNS * RUNS)
    if verdict.startswith("better"):
        return (1 - smaller,)
    if verdict.startswith("worse"):
        return (smaller,)
    return (smaller, 1 - smaller)
