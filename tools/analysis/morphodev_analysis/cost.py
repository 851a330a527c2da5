"""What each condition's runs cost: evaluations, the share reused, run time (cost_table.*)."""

import pandas as pd

from . import style, tables

#: generations.csv columns the cost needs; results without them are left out.
COST_COLUMNS = ("evaluations", "reused_evaluations", "wall_s")


def run_costs(exp):
    """Per run of exp: generations, evaluations (the last row's running count), evaluations
    reused and run time (the sum of the generations' wall_s)."""
    rows = []
    for run, df in sorted(exp.generations.items()):
        if df.empty or any(c not in df.columns for c in COST_COLUMNS):
            continue
        rows.append({"run": run, "generations": len(df),
                     "evaluations": int(df["evaluations"].iloc[-1]),
                     "reused": int(df["reused_evaluations"].sum()),
                     "run_time_s": float(df["wall_s"].sum())})
    return pd.DataFrame(rows)


def cost_table(experiments):
    """One row per condition with costed runs: runs, evaluations, reused share, run time per
    run (min, median, max) and the runs' total in core-hours."""
    rows = []
    for exp in sorted(experiments, key=lambda e: style.sort_key(e.name)):
        runs = run_costs(exp)
        if runs.empty:
            continue
        t = runs["run_time_s"]
        rows.append({"condition": exp.name, "label": style.label(exp.name), "runs": len(runs),
                     "generations": int(runs["generations"].sum()),
                     "evaluations": int(runs["evaluations"].sum()),
                     "reused": int(runs["reused"].sum()),
                     "reused_share": runs["reused"].sum() / runs["evaluations"].sum(),
                     "run_time_min_s": t.min(), "run_time_median_s": t.median(),
                     "run_time_max_s": t.max(), "core_hours": t.sum() / 3600.0})
    return pd.DataFrame(rows)


def cost_markdown(table):
    """The cost table with a total row."""
    lines = ["What the runs cost, from their `generations.csv`: evaluations (reused: fitness taken "
             "from an identical earlier evaluation), run time per run (the sum of its generations' "
             "`wall_s`: the time of the one core a run has when runs run one per core) and the "
             "runs' total in core-hours.", "",
             "| condition | runs | evaluations | reused | run time per run (s): min, median, max "
             "| core-hours |", "|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        lines.append(f"| {r['label']} | {int(r['runs'])} | {int(r['evaluations']):,} | "
                     f"{100 * r['reused_share']:.1f} % | {r['run_time_min_s']:.0f}, "
                     f"{r['run_time_median_s']:.0f}, {r['run_time_max_s']:.0f} | "
                     f"{r['core_hours']:.2f} |")
    if len(table) > 1:
        share = table["reused"].sum() / table["evaluations"].sum()
        lines.append(f"| all | {int(table['runs'].sum())} | {int(table['evaluations'].sum()):,} | "
                     f"{100 * share:.1f} % | | {table['core_hours'].sum():.2f} |")
    return "\n".join(lines) + "\n"


def write_cost(experiments, out_dir):
    """Writes cost_table.md and cost_table.csv; returns the paths (none without costed runs)."""
    table = cost_table(experiments)
    if table.empty:
        return []
    _, paths = tables.write_markdown_and_csv("cost_table", cost_markdown(table), table, out_dir)
    return paths
