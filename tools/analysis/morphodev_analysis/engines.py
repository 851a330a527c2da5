"""The same conditions on several physics backends: each backend's results and verdicts side by
side, and each condition's final fitness compared between the backends."""

import numpy as np
import pandas as pd

from . import stats, style
from .tables import format_number, format_p, write_markdown_and_csv


def engine_label(experiments, folder):
    """The physics plugin all of a folder's experiments use (from experiment.json), else the
    folder's name."""
    plugins = {(e.config.get("physics") or {}).get("plugin", "") for e in experiments}
    return plugins.pop() if len(plugins) == 1 and "" not in plugins else folder.name


def engines_table(engine_sets, baseline, alpha, reference_table=None):
    """engine_sets: [(label, experiments)], the first the reference. One row per condition the
    reference has: per backend n, median, q25, q75 and its verdict against that backend's own
    baseline; and for every other backend the two-sided Mann-Whitney test of the condition's
    final fitness against the reference's (U of the other backend, p as in stats.mann_whitney).
    reference_table: the reference's comparison_table when the caller has it already."""
    tables = [(label, (reference_table if k == 0 and reference_table is not None
                       else stats.comparison_table(exps, baseline, alpha)).set_index("condition"))
              for k, (label, exps) in enumerate(engine_sets)]
    finals = [{e.name: e.final_best() for e in exps} for _, exps in engine_sets]
    reference_label = tables[0][0]
    rows = []
    for condition in tables[0][1].index:
        row = {"condition": condition, "label": style.label(condition)}
        for k, (label, table) in enumerate(tables):
            present = condition in table.index
            r = table.loc[condition] if present else None
            row[f"{label} n"] = int(r["n"]) if present else 0
            for column in ("median", "q25", "q75", "p_value"):
                row[f"{label} {column}"] = r[column] if present else np.nan
            row[f"{label} verdict"] = r["verdict"] if present else ""
            if k == 0:
                continue
            u, p, _ = (stats.mann_whitney(finals[k][condition], finals[0][condition])
                       if present else (np.nan, np.nan, ""))
            row[f"{label} vs {reference_label} U"] = u
            row[f"{label} vs {reference_label} p"] = p
        rows.append(row)
    return pd.DataFrame(rows)


def engines_markdown(table, labels, alpha):
    """The engines table as Markdown, with a caption line."""
    reference = labels[0]
    head = ["condition"]
    for label in labels:
        head += [f"{label}: n", "median [q25, q75] (m)", "verdict"]
    for label in labels[1:]:
        head += [f"{label} vs {reference}: U", "p"]
    lines = [f"Final-generation best fitness per condition on each physics backend; verdicts "
             f"against each backend's own baseline, and each condition's final fitness on "
             f"{', '.join(labels[1:])} against {reference}: two-sided Mann-Whitney test "
             f"(exact without ties), α = {alpha:g}.", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, r in table.iterrows():
        cells = [r["label"]]
        for label in labels:
            if not r[f"{label} n"]:
                cells += ["0", "no results here", ""]
                continue
            cells += [str(r[f"{label} n"]),
                      f"{format_number(r[f'{label} median'])} [{format_number(r[f'{label} q25'])}, "
                      f"{format_number(r[f'{label} q75'])}]",
                      r[f"{label} verdict"] or "—"]
        for label in labels[1:]:
            u = r[f"{label} vs {reference} U"]
            cells += ["—" if not np.isfinite(u) else f"{u:g}",
                      format_p(r[f"{label} vs {reference} p"])]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def write_engines(engine_sets, baseline, alpha, out_dir, reference_table=None):
    """Writes engines_table.md and engines_table.csv; returns (markdown text, paths)."""
    table = engines_table(engine_sets, baseline, alpha, reference_table)
    labels = [label for label, _ in engine_sets]
    return write_markdown_and_csv("engines_table", engines_markdown(table, labels, alpha), table,
                                  out_dir)
