"""The study's figures: fitness curves, final-fitness boxplots, best runs, robustness."""

import numpy as np
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from pathlib import Path

from . import stats, study_data, style

#: Perturbation names of the unperturbed re-test (normalised fitness 1 by definition): not drawn.
REFERENCE_PERTURBATIONS = ("none", "")

_PERTURBATION_LABELS = {
    "leg_length": "Leg length change (% of final length)",
    "motion_range": "Motion range change (% of full range)",
}


def _dev_end_lines(ax, experiments, colours):
    for exp in experiments:
        g = stats.development_end(exp)
        if g is not None:
            ax.axvline(g, color=colours[exp.name], linestyle=":", linewidth=1.0, alpha=0.9)


def _legend(ax, experiments):
    handles, labels = ax.get_legend_handles_labels()
    if any(stats.development_end(e) is not None for e in experiments):
        handles.append(Line2D([], [], color="#555555", linestyle=":", linewidth=1.0))
        labels.append("development ends")
    ax.legend(handles, labels, loc="lower right", frameon=False)


def _save_generation_figure(fig, ax, experiments, colours, title, out_dir, stem):
    """Finishes a figure of fitness per generation (development ends, axis labels, title, legend)
    and saves it."""
    _dev_end_lines(ax, experiments, colours)
    ax.set_xlabel("Generation")
    ax.set_ylabel(style.FITNESS_LABEL)
    ax.set_title(title)
    _legend(ax, experiments)
    ax.set_xlim(left=0)
    return style.save(fig, out_dir, stem)


def _median_band(ax, exp, colour, linewidth):
    """exp's median best fitness per generation over runs, with its 25-75 % band."""
    bands = stats.generation_bands(exp)
    if bands.empty:
        return
    ax.fill_between(bands["generation"], bands["q25"], bands["q75"], color=colour, alpha=0.18,
                    linewidth=0)
    ax.plot(bands["generation"], bands["median"], color=colour, linewidth=linewidth,
            label=f"{style.label(exp.name)} (n = {len(exp.generations)})")


def fitness_curves(experiments, colours, out_dir, stem="fitness_curves"):
    """Median best fitness per generation across runs, with the 25-75 % band (paper Fig. 2 top)."""
    fig, ax = plt.subplots(figsize=(6.4, 3.2))
    for exp in experiments:
        _median_band(ax, exp, colours[exp.name], 1.4)
    return _save_generation_figure(fig, ax, experiments, colours,
                                   "Median best fitness per generation (band: 25–75 % of runs)",
                                   out_dir, stem)


def family_curves(experiments, baseline, colours, out_dir):
    """Per family of two or more conditions with generations (Growth-N, MR-N): one panel per
    condition, its median best fitness and 25-75 % band over the baseline's, as
    fitness_curves_<family>.*; returns the paths written."""
    base = next((e for e in experiments if e.name == baseline and e.generations), None)
    families = {}
    for exp in experiments:
        if exp.name != baseline and exp.generations:
            families.setdefault(style.family_of(exp.name), []).append(exp)
    written = []
    for family, members in sorted(families.items()):
        if len(members) < 2:
            continue
        members.sort(key=lambda e: style.sort_key(e.name))
        cols = min(3, len(members))
        rows = -(-len(members) // cols)
        fig, axes = plt.subplots(rows, cols, figsize=(3.0 * cols, 2.5 * rows), sharex=True,
                                 sharey=True, squeeze=False, layout="constrained")
        for ax, exp in zip(axes.flat, members):
            for e in ([base] if base is not None else []) + [exp]:
                _median_band(ax, e, colours[e.name], 1.2)
            _dev_end_lines(ax, [exp], colours)
            ax.set_title(style.label(exp.name))
            ax.legend(loc="lower right", frameon=False, fontsize="x-small")
            ax.set_xlim(left=0)
        for ax in axes.flat[len(members):]:
            ax.set_visible(False)
        for ax in axes[-1]:
            ax.set_xlabel("Generation")
        for ax in axes[:, 0]:
            ax.set_ylabel("Best fitness (m)")
        fig.suptitle("Median best fitness per generation (band: 25–75 % of runs; dotted: "
                     "development ends)", fontsize="medium")
        written += style.save(fig, out_dir, f"fitness_curves_{family}")
    return written


def nodev_factor(summary, table, colours, out_dir, stem="nodev_factor"):
    """Each condition's A against NoDev as run, with NoDev scaled by the fitted factor, and the
    paper's (both values where it gives no direction), from nodev_factor.nodev_factor()."""
    fig, ax = plt.subplots(figsize=(6.4, 3.0))
    x = np.arange(len(table))
    for i, (_, r) in enumerate(table.iterrows()):
        paper = [float(v) for v in r["paper_A"].split("/")]
        if len(paper) > 1:
            ax.plot([i, i], paper, color="#999999", linewidth=0.8, zorder=1)
        ax.scatter([i] * len(paper), paper, marker="x", color="black", zorder=3,
                   label="the paper (both directions where it gives none)" if i == 0 else None)
        ax.scatter(i - 0.15, r["A"], facecolors="none", edgecolors=colours[r["condition"]],
                   zorder=2, label="NoDev as run" if i == 0 else None)
        ax.scatter(i + 0.15, r["A_scaled"], color=colours[r["condition"]], zorder=2,
                   label=f"NoDev x {summary['factor']:.3f}" if i == 0 else None)
    ax.axhline(0.5, color="#555555", linestyle="--", linewidth=0.8)
    ax.set_xticks(x, [style.label(c) for c in table["condition"]])
    ax.set_ylim(0, 1)
    ax.set_ylabel("A against NoDev")
    ax.set_title(f"Effect sizes with NoDev scaled by {summary['factor']:.3f} "
                 f"[{summary['low']:.3f}, {summary['high']:.3f}]")
    ax.legend(loc="lower right", frameon=False, fontsize="small")
    return style.save(fig, out_dir, stem)


#: Conditions whose authors' single run is published (data/paper_2020/STEM_mean_median_best_0.pkl).
AUTHORS_RUNS = {"nodev": "nodev", "growth_60": "growth", "mr_60": "rom"}


def authors_runs(experiments, colours, data_dir, out_dir, stem="authors_runs"):
    """Per condition of AUTHORS_RUNS: the median best fitness across runs with its 25-75 % band,
    and over it the authors' single run (best and population median per generation)."""
    pairs = [(e, Path(data_dir) / f"{AUTHORS_RUNS[e.name]}_mean_median_best_0.pkl")
             for e in experiments if e.name in AUTHORS_RUNS and e.generations]
    pairs = [(e, path) for e, path in pairs if path.is_file()]
    if not pairs:
        return []
    fig, axes = plt.subplots(1, len(pairs), figsize=(3.3 * len(pairs), 3.0), sharey=True,
                             squeeze=False)
    for ax, (exp, path) in zip(axes[0], pairs):
        bands = stats.generation_bands(exp)
        c = colours[exp.name]
        ax.fill_between(bands["generation"], bands["q25"], bands["q75"], color=c, alpha=0.2,
                        linewidth=0)
        ax.plot(bands["generation"], bands["median"], color=c, linewidth=1.4,
                label=f"morphodev, median of {len(exp.generations)} runs")
        authors = study_data.read_mean_median_best(path)
        ax.plot(authors["generation"], authors["best"], color="black", linestyle="--",
                linewidth=1.0, label="authors' run: best")
        ax.plot(authors["generation"], authors["median"], color="black", linestyle=":",
                linewidth=0.9, label="authors' run: population median")
        ax.set_title(style.label(exp.name))
        ax.set_xlabel("Generation")
        ax.set_xlim(left=0)
    axes[0][0].set_ylabel(style.FITNESS_LABEL)
    axes[0][0].legend(loc="upper left", frameon=False, fontsize="small")
    return style.save(fig, out_dir, stem)


def best_run_curves(experiments, colours, out_dir, stem="best_run_curves"):
    """Best fitness per generation of each condition's best run (paper Fig. 2 bottom)."""
    fig, ax = plt.subplots(figsize=(6.4, 3.2))
    for exp in experiments:
        run = stats.best_run(exp)
        df = exp.generations.get(run)
        if df is None:
            continue
        ax.plot(df["generation"], df["best"], color=colours[exp.name], linewidth=1.2,
                label=f"{style.label(exp.name)} (run {run}, final {df['best'].iloc[-1]:.2f} m)")
    return _save_generation_figure(fig, ax, experiments, colours, "Best run of each condition",
                                   out_dir, stem)


def _boxes(ax, groups, colours, rng):
    """Draws one box per (name, values) with the runs as jittered dots."""
    data = [v for _, v in groups]
    bp = ax.boxplot(data, widths=0.6, patch_artist=True, showfliers=False,
                    medianprops={"color": "black", "linewidth": 1.3},
                    whiskerprops={"linewidth": 0.9}, capprops={"linewidth": 0.9})
    for patch, (name, _) in zip(bp["boxes"], groups):
        patch.set_facecolor(colours[name])
        patch.set_alpha(0.45)
        patch.set_edgecolor("black")
        patch.set_linewidth(0.9)
    for i, (name, values) in enumerate(groups, start=1):
        x = i + rng.uniform(-0.15, 0.15, size=len(values))
        ax.scatter(x, values, s=9, color=colours[name], edgecolor="black", linewidth=0.3,
                   zorder=3)
    ax.set_xticks(range(1, len(groups) + 1))
    ax.set_xticklabels([style.label(n) for n, _ in groups],
                       rotation=30 if len(groups) > 5 else 0,
                       ha="right" if len(groups) > 5 else "center")


def _stars(ax, groups, table, pad):
    by_name = table.set_index("condition")
    for i, (name, values) in enumerate(groups, start=1):
        if name not in by_name.index or not len(values):
            continue
        text = by_name.loc[name, "stars"]
        if text:
            ns = text == "n.s."
            ax.text(i, np.max(values) + pad, text, ha="center", va="bottom",
                    fontsize=7 if ns else 10, color="#666666" if ns else "black")


def final_boxplot(experiments, table, colours, baseline, out_dir, stem, title):
    """Final-generation best fitness per condition, stars against the baseline (Fig. 2 middle / 3).

    Conditions are drawn in one panel per family (Growth, MR, ...) with the baseline first in each
    panel when there are several families; otherwise in a single panel.
    """
    rng = np.random.default_rng(0)
    base = next((e for e in experiments if e.name == baseline), None)
    others = [e for e in experiments if e is not base]
    families = []
    for e in others:
        f = style.family_of(e.name)
        if f not in families:
            families.append(f)
    if len(families) > 1 and len(experiments) > 4:
        panels = [[e for e in others if style.family_of(e.name) == f] for f in families]
    else:
        panels = [others]
    if base is not None:
        panels = [[base] + p for p in panels]
    widths = [max(len(p), 1) for p in panels]
    fig, axes = plt.subplots(1, len(panels), figsize=(min(1.0 + 0.62 * sum(widths), 9.5) + 0.8,
                                                     3.3),
                             sharey=True, squeeze=False,
                             gridspec_kw={"width_ratios": widths})
    every = np.concatenate([e.final_best() for e in experiments] or [np.zeros(1)])
    lo, hi = float(np.min(every)), float(np.max(every))
    pad = 0.05 * max(hi - lo, 1e-3)
    for ax, panel in zip(axes[0], panels):
        groups = [(e.name, e.final_best()) for e in panel]
        _boxes(ax, groups, colours, rng)
        _stars(ax, groups, table, pad)
    axes[0][0].set_ylim(lo - 2 * pad, hi + 4 * pad)
    axes[0][0].set_ylabel("Final best fitness:\ndistance travelled (m)")
    if base is not None:
        sep = "\n" if sum(widths) <= 4 else " "
        note = (f"vs {style.label(baseline)}, two-sided Mann–Whitney:{sep}"
                f"* p < 0.05, ** p < 0.01, *** p < 0.001, n.s. not significant")
        fig.text(0.5, -0.02, note, ha="center", va="top", fontsize=7, color="#444444")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return style.save(fig, out_dir, stem)


def robustness(rob, colours, out_dir, stem="robustness"):
    """Normalised fitness of perturbed champions, one panel per perturbation (paper Fig. 4).

    Unperturbed re-tests (perturbation "none") are left out: the dashed line at 1 stands for them.
    """
    unperturbed = rob["perturbation"].str.lower().isin(REFERENCE_PERTURBATIONS)
    if not unperturbed.all():
        rob = rob[~unperturbed]
    perturbations = sorted(rob["perturbation"].unique(),
                           key=lambda p: (p not in _PERTURBATION_LABELS, p))
    conditions = sorted(rob["condition"].unique(), key=style.sort_key)
    fig, axes = plt.subplots(1, len(perturbations), figsize=(3.4 * len(perturbations) + 0.4, 3.2),
                             sharey=True, squeeze=False)
    k = len(conditions)
    width = 0.8 / k
    for ax, pert in zip(axes[0], perturbations):
        sub = rob[rob["perturbation"] == pert]
        amounts = sorted(sub["amount"].unique())
        for j, cond in enumerate(conditions):
            data, pos = [], []
            for i, a in enumerate(amounts):
                v = sub[(sub["condition"] == cond) & (sub["amount"] == a)]["normalised"].dropna()
                if len(v):
                    data.append(v.to_numpy(dtype=float))
                    pos.append(i + (j - (k - 1) / 2) * width)
            if not data:
                continue
            bp = ax.boxplot(data, positions=pos, widths=width * 0.85, patch_artist=True,
                            showfliers=True, manage_ticks=False,
                            flierprops={"markersize": 2.5, "markerfacecolor": colours[cond],
                                        "markeredgewidth": 0.3},
                            medianprops={"color": "black", "linewidth": 1.1},
                            whiskerprops={"linewidth": 0.8}, capprops={"linewidth": 0.8})
            for patch in bp["boxes"]:
                patch.set_facecolor(colours[cond])
                patch.set_alpha(0.6)
                patch.set_edgecolor("black")
                patch.set_linewidth(0.8)
        ax.axhline(1.0, color="#777777", linestyle="--", linewidth=0.8)
        ax.set_xticks(range(len(amounts)))
        ax.set_xticklabels([f"{a * 100:+.0f} %" if a else "0 %" for a in amounts])
        ax.set_xlabel(_PERTURBATION_LABELS.get(pert, pert))
        ax.grid(axis="x", visible=False)
    axes[0][0].set_ylabel("Normalised fitness\n(perturbed / unperturbed)")
    handles = [Patch(facecolor=colours[c], alpha=0.6, edgecolor="black", label=style.label(c))
               for c in conditions]
    handles.append(Line2D([], [], color="#777777", linestyle="--", linewidth=0.8,
                          label="unperturbed"))
    fig.legend(handles=handles, loc="upper center", ncol=len(handles), frameon=False,
               bbox_to_anchor=(0.5, 1.04))
    fig.tight_layout()
    return style.save(fig, out_dir, stem)


def species_sizes(experiments, out_dir, stem="species_sizes"):
    """Stacked species sizes per generation of each condition's best run, one panel each (as
    the study's authors plotted their runs). Returns the files written ([] without species.csv)."""
    panels = []
    for exp in experiments:
        run = stats.best_run(exp)
        if run in exp.species:
            panels.append((exp, run, exp.species[run]))
    if not panels:
        return []
    fig, axes = plt.subplots(len(panels), 1, figsize=(6.4, 2.2 * len(panels) + 0.4),
                             squeeze=False, sharex=True)
    palette = plt.get_cmap("tab20").colors
    for ax, (exp, run, df) in zip(axes[:, 0], panels):
        table = df.pivot_table(index="generation", columns="species_id", values="size",
                               aggfunc="sum", fill_value=0).sort_index(axis=1)
        colours = [palette[i % len(palette)] for i in range(table.shape[1])]
        ax.stackplot(table.index, table.to_numpy().T, colors=colours, linewidth=0.3,
                     edgecolor="white")
        counts = (table > 0).sum(axis=1)
        ax.set_ylabel("Genomes")
        ax.set_ylim(0, table.sum(axis=1).max())
        ax.set_title(f"{style.label(exp.name)}, run {run}: {table.shape[1]} species in all, "
                     f"{counts.min()}–{counts.max()} at a time", fontsize=9)
    last = max(int(df["generation"].max()) for _, _, df in panels)
    axes[-1, 0].set_xlim(0, max(last, 1))
    axes[-1, 0].set_xlabel("Generation")
    fig.suptitle("Species sizes per generation (stacked; one colour per species)", fontsize=10)
    return style.save(fig, out_dir, stem)
