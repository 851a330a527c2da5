"""`analyze.py DIR`: the study's table and figures from an experiment or suite output folder."""

import argparse
import subprocess
import sys
from pathlib import Path

from . import (cost, engines, figures, genome_graph, nodev_factor, result_files as rf, stats,
               style, tables)
from .errors import InputError
from .results import load_results, load_robustness

#: The authors' single-run data in a source tree (tools/analysis/morphodev_analysis/ -> data/).
DEFAULT_AUTHORS_DATA = Path(__file__).resolve().parents[3] / "data" / "paper_2020"

#: The study's 13 conditions (docs/study.md#conditions), used to say which ones a partial suite lacks.
STUDY_CONDITIONS = (["nodev"] + [f"growth_{n}" for n in range(20, 121, 20)]
                    + [f"mr_{n}" for n in range(20, 121, 20)])


def parse_args(argv):
    """The command line: DIR [--baseline NAME] [--conditions a,b] [--curves a,b] [--out DIR]."""
    p = argparse.ArgumentParser(
        prog="morphodev analyze",
        description="Statistics and figures of an experiment or suite output folder.")
    p.add_argument("dir", help="an experiment's output folder (with summary.csv) or a suite's")
    p.add_argument("--baseline", help="condition the others are tested against "
                                      "(default: nodev, or the one using development.none)")
    p.add_argument("--conditions", help="comma-separated conditions to analyse (default: all)")
    p.add_argument("--curves", help="comma-separated conditions for the fitness-curve figures "
                                    "(default: the baseline and the best of each family)")
    p.add_argument("--out", help="output folder (default: DIR/analysis)")
    p.add_argument("--alpha", type=float, default=0.05, help="significance level (default 0.05)")
    p.add_argument("--authors-data", help="folder of the authors' single-run data drawn over "
                                          "NoDev, Growth-60 and MR-60 (default: the "
                                          "repository's data/paper_2020, when present)")
    p.add_argument("--engines", help="comma-separated results folders of the same conditions on "
                                     "other physics backends (e.g. results/paper_2020_simbody): "
                                     "their results and verdicts beside DIR's, engines_table.*")
    return p.parse_args(argv)


def _split(text):
    return [t.strip() for t in text.split(",") if t.strip()] if text else []


def _resolve(requested, names):
    """Matches names given by the user (name or pretty label, any case) to condition names."""
    lookup = {}
    for n in names:
        lookup[n.lower()] = n
        lookup[style.label(n).lower()] = n
    found, missing = [], []
    for r in requested:
        n = lookup.get(r.lower())
        (found if n else missing).append(n or r)
    return found, missing


def default_curves(experiments, table, baseline):
    """The baseline plus, for every other family, the condition with the highest median."""
    if len(experiments) <= 4:
        return [e.name for e in experiments]
    chosen = [baseline] if baseline else []
    medians = table.set_index("condition")["median"]
    families = {}
    for e in experiments:
        if e.name == baseline:
            continue
        f = style.family_of(e.name)
        if f not in families or medians[e.name] > medians[families[f]]:
            families[f] = e.name
    return chosen + sorted(families.values(), key=style.sort_key)


def draw_best_networks(experiments, out_dir, notes):
    """The champion network of each condition's best run, as <condition>_best_network.*."""
    written = []
    for exp in experiments:
        champion = exp.path / rf.run_folder_name(stats.best_run(exp)) / rf.CHAMPION_FILE
        if not champion.is_file():
            continue
        try:
            genome, _, _ = genome_graph.read_genome(champion)
            names = genome_graph.find_joint_names(champion)
            title = f"{style.label(exp.name)}, best run: {champion.parent.name}"
            written += genome_graph.render(genome_graph.to_dot(genome, names, title=title),
                                           out_dir / f"{exp.name}_best_network")
        except InputError as e:
            notes.append(f"{exp.name}: network not drawn ({e})")
        except (RuntimeError, OSError, subprocess.CalledProcessError) as e:
            notes.append(f"{exp.name}: network not drawn ({e})")
    return written


def main(argv=None):
    """Runs the analysis; returns the exit code (0 ok, 2 bad input)."""
    args = parse_args(argv)
    root = Path(args.dir)
    if not 0 < args.alpha < 1:
        raise InputError("--alpha", "/", f"expected a number between 0 and 1, got {args.alpha}")
    experiments, notes = load_results(root)
    experiments.sort(key=lambda e: style.sort_key(e.name))
    names = [e.name for e in experiments]

    authors_data = Path(args.authors_data) if args.authors_data else DEFAULT_AUTHORS_DATA
    if args.authors_data and not authors_data.is_dir():
        raise InputError(authors_data, "--authors-data", "expected a folder with the authors' "
                                                         "*_mean_median_best_0.pkl files")

    if args.conditions:
        wanted, missing = _resolve(_split(args.conditions), names)
        for m in missing:
            notes.append(f"{m}: condition not found in {root}; left out")
        if not wanted:
            raise InputError(root, "--conditions",
                             f"none of the conditions {args.conditions} has results here; "
                             f"found: {', '.join(names)}")
        experiments = [e for e in experiments if e.name in wanted]
        names = [e.name for e in experiments]
    else:
        study_found = [n for n in names if n in STUDY_CONDITIONS]
        if any(n != "nodev" for n in study_found):
            absent = [n for n in STUDY_CONDITIONS if n not in names]
            if absent:
                notes.append(f"study conditions without results: "
                             f"{', '.join(style.label(n) for n in absent)}")

    if args.baseline:
        found, _ = _resolve([args.baseline], names)
        if not found:
            raise InputError(root, "--baseline",
                             f"no condition named {args.baseline}; found: {', '.join(names)}")
        baseline = found[0]
    else:
        baseline = stats.choose_baseline(experiments)
        if baseline is None and len(experiments) > 1:
            notes.append("no baseline (no nodev or development.none condition): no tests; "
                         "name one with --baseline")

    out_dir = Path(args.out) if args.out else root / "analysis"
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise InputError(out_dir, "/", f"cannot create the output folder ({e.strerror})") from None

    style.apply()
    colours = style.colours(names)
    table = stats.comparison_table(experiments, baseline, args.alpha)
    base_label = style.label(baseline) if baseline else ""
    md, written = tables.write_comparison(table, out_dir, base_label, args.alpha)
    print(md)
    paper_md, paths = tables.write_paper_comparison(table, out_dir)
    if paper_md:
        written += paths
        print(paper_md)

    fitted = nodev_factor.nodev_factor(experiments)
    if fitted is not None:
        summary, factor_table, verdicts = fitted
        written += nodev_factor.write_nodev_factor(summary, factor_table, verdicts, out_dir)
        written += figures.nodev_factor(summary, factor_table, colours, out_dir)
    cost_paths = cost.write_cost(experiments, out_dir)
    if not cost_paths:
        notes.append("no evaluations, reused_evaluations and wall_s in generations.csv: no cost table")
    written += cost_paths

    if args.engines:
        engine_sets = [(engines.engine_label(experiments, root), experiments)]
        for folder in map(Path, _split(args.engines)):
            others, other_notes = load_results(folder)
            notes += [f"{folder}: {n}" for n in other_notes]
            others = [e for e in others if e.name in names]
            if not others:
                raise InputError(folder, "--engines", f"expected results of the conditions "
                                                      f"{', '.join(names)}; found none")
            engine_sets.append((engines.engine_label(others, folder), others))
        labels = [label for label, _ in engine_sets]
        if len(set(labels)) < len(labels):
            raise InputError(root, "--engines", f"expected results of different physics backends; "
                                                f"got {', '.join(labels)}")
        engines_md, paths = engines.write_engines(engine_sets, baseline, args.alpha, out_dir,
                                                  reference_table=table)
        written += paths
        print(engines_md)

    if args.curves:
        curve_names, missing = _resolve(_split(args.curves), names)
        for m in missing:
            notes.append(f"{m}: --curves condition not found; left out of the curves")
    else:
        curve_names = default_curves(experiments, table, baseline)
    curve_exps = [e for e in experiments if e.name in curve_names]
    with_curves = [e for e in curve_exps if e.generations]
    if with_curves:
        written += figures.fitness_curves(with_curves, colours, out_dir)
        written += figures.best_run_curves(with_curves, colours, out_dir)
    else:
        notes.append("no generations.csv for the chosen conditions: no fitness-curve figures")
    written += figures.family_curves(experiments, baseline, colours, out_dir)
    if authors_data.is_dir():
        written += figures.authors_runs(experiments, colours, authors_data, out_dir)
    written += figures.final_boxplot(curve_exps, table, colours, baseline, out_dir,
                                     "final_fitness_selected",
                                     "Final-generation best fitness")
    if len(experiments) > len(curve_exps):
        written += figures.final_boxplot(experiments, table, colours, baseline, out_dir,
                                         "final_fitness_all",
                                         "Final-generation best fitness, every condition")

    written += draw_best_networks(curve_exps, out_dir, notes)

    species_paths = figures.species_sizes(curve_exps, out_dir)
    if species_paths:
        written += species_paths
    else:
        notes.append("no species.csv for the chosen conditions: no species-size figure")

    rob = load_robustness(root, experiments)
    if rob is not None:
        rob_names = sorted(set(rob["condition"]) | set(names), key=style.sort_key)
        rob_colours = style.colours(rob_names)
        rtable = stats.robustness_table(rob)
        rmd, paths = tables.write_robustness(rtable, out_dir)
        written += paths
        print(rmd)
        written += figures.robustness(rob, rob_colours, out_dir)
    else:
        notes.append("no robustness.csv: no robustness figure (run `morphodev robustness` first)")

    log = out_dir / "analysis_log.txt"
    log.write_text("command: morphodev analyze " + " ".join(sys.argv[1:] if argv is None
                                                             else argv) + "\n"
                   + "".join(f"note: {n}\n" for n in notes), encoding="utf-8")
    for n in notes:
        print(f"note: {n}", file=sys.stderr)
    print("written:")
    for p in written + [log]:
        print(f"  {p}")
    return 0
