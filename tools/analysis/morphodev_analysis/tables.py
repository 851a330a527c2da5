"""The results tables as Markdown and CSV."""

import numpy as np
import pandas as pd

from . import paper_2020, style


def format_p(p):
    """p-value as the paper prints it (5 decimals), scientific below 1e-4, "—" when absent."""
    if p is None or not np.isfinite(p):
        return "—"
    if p < 1e-4:
        return f"{p:.2e}"
    return f"{p:.5f}"


def format_number(x, digits=3):
    return "—" if x is None or not np.isfinite(x) else f"{x:.{digits}f}"


def _amount(a):
    return f"{a:+.0%}" if a else "0%"


def superiority_cell(r):
    """"A [low, high]" of a table row, "—" without a test."""
    if not np.isfinite(r["A"]):
        return "—"
    interval = (f" [{format_number(r['A_low'], 2)}, {format_number(r['A_high'], 2)}]"
                if np.isfinite(r["A_low"]) else "")
    return f"{format_number(r['A'], 2)}{interval}"


def comparison_markdown(table, baseline_label, alpha):
    """The comparison table laid out like the paper's (docs/study.md#results), with a caption line."""
    lines = []
    if baseline_label:
        lines.append(f"Final-generation best fitness (distance travelled, m) per condition; "
                     f"two-sided Mann-Whitney U test against {baseline_label}, α = {alpha:g}.")
        lines.append("p-value: the exact distribution of U when there are no ties and n <= 50 "
                     "(else the normal approximation with tie and continuity correction); "
                     "p (paper's test): the normal approximation with continuity correction "
                     "and no tie correction, the test whose values the paper published. "
                     "The verdict uses the first. A: the probability that a run of the "
                     "condition ends above a baseline run (U / (n1 n2), ties half; 0.5: no "
                     "difference), with its 95 % bootstrap interval.")
    else:
        lines.append("Final-generation best fitness (distance travelled, m) per condition; "
                     "no baseline, so no tests.")
    lines.append("")
    lines.append("| condition | n | median (m) | q25 (m) | q75 (m) | U | p-value | p (paper's test) "
                 "| A [95 % interval] | verdict |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for _, r in table.iterrows():
        u = "—" if not np.isfinite(r["U"]) else f"{r['U']:g}"
        lines.append(f"| {r['label']} | {int(r['n'])} | {format_number(r['median'])} | "
                     f"{format_number(r['q25'])} | {format_number(r['q75'])} | {u} | {format_p(r['p_value'])} | "
                     f"{format_p(r['p_normal_cc'])} | {superiority_cell(r)} | "
                     f"{r['verdict'] or '—'} |")
    return "\n".join(lines) + "\n"


def robustness_markdown(table):
    """Robustness: normalised fitness (perturbed / training) per condition and perturbation."""
    lines = ["Champions re-tested on perturbed bodies; fitness normalised by training fitness.", "",
             "| condition | perturbation | amount | n | median | q25 | q75 |",
             "|---|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        lines.append(f"| {r['label']} | {r['perturbation']} | {_amount(r['amount'])} | {int(r['n'])} | "
                     f"{format_number(r['median'])} | {format_number(r['q25'])} | "
                     f"{format_number(r['q75'])} |")
    return "\n".join(lines) + "\n"


def write_markdown_and_csv(stem, md, table, out_dir):
    """Writes STEM.md (md) and STEM.csv (table); returns (md, paths)."""
    md_path = out_dir / f"{stem}.md"
    md_path.write_text(md, encoding="utf-8")
    csv_path = out_dir / f"{stem}.csv"
    table.to_csv(csv_path, index=False, float_format="%.6g")
    return md, [md_path, csv_path]


def write_comparison(table, out_dir, baseline_label, alpha):
    """Writes results_table.md and results_table.csv; returns (markdown text, paths)."""
    return write_markdown_and_csv("results_table",
                                  comparison_markdown(table, baseline_label, alpha),
                                  table.drop(columns=["stars"]), out_dir)


def write_robustness(table, out_dir):
    """Writes robustness_table.md and robustness_table.csv; returns (markdown text, paths)."""
    return write_markdown_and_csv("robustness_table", robustness_markdown(table), table, out_dir)


def paper_comparison(table):
    """The paper's test results beside morphodev's, one row per condition the paper reports
    (table: comparison_table against NoDev; a condition without results here has n 0). U is
    the smaller of the two U statistics, as the paper prints it; paper_A the paper's
    probabilities of superiority (paper_2020.published_superiority, "/"-separated when the
    direction is not published) and paper_A_inside whether one lies in morphodev's 95 %
    interval; same_verdict and paper_A_inside are None while morphodev's n differs from the
    paper's."""
    n_base = int(table.loc[table["verdict"] == "baseline", "n"].iloc[0])
    ours = table.set_index("condition")
    rows = []
    for condition, (paper_u, paper_p, paper_verdict) in paper_2020.PUBLISHED.items():
        paper_a = paper_2020.published_superiority(condition)
        row = {"condition": condition, "label": style.label(condition), "paper_U": paper_u,
               "paper_p": paper_p, "paper_verdict": paper_verdict,
               "paper_A": "/".join(f"{a:.4g}" for a in paper_a), "n": 0, "median": np.nan,
               "q25": np.nan, "q75": np.nan, "U": np.nan, "p_normal_cc": np.nan,
               "p_value": np.nan, "A": np.nan, "A_low": np.nan, "A_high": np.nan, "verdict": "",
               "same_verdict": None, "paper_A_inside": None}
        if condition in ours.index:
            r = ours.loc[condition]
            u = r["U"]
            complete = int(r["n"]) == paper_2020.RUNS and n_base == paper_2020.RUNS
            row.update(n=int(r["n"]), median=r["median"], q25=r["q25"], q75=r["q75"],
                       U=min(u, r["n"] * n_base - u) if np.isfinite(u) else np.nan,
                       p_normal_cc=r["p_normal_cc"], p_value=r["p_value"], A=r["A"],
                       A_low=r["A_low"], A_high=r["A_high"], verdict=r["verdict"])
            if complete:
                row["same_verdict"] = r["verdict"] == paper_verdict
                if paper_a:
                    row["paper_A_inside"] = any(r["A_low"] <= a <= r["A_high"] for a in paper_a)
        rows.append(row)
    return pd.DataFrame(rows)


def paper_comparison_markdown(rows):
    """The paper's table and morphodev's side by side, with a caption line."""
    lines = ["The paper's Mann-Whitney tests against NoDev (n = 20 + 20; U the smaller of the two "
             "U statistics, p the normal approximation with continuity correction) beside "
             "morphodev's final-generation best fitness (m) and the same tests; p (exact): the "
             "exact test, which morphodev's verdict uses. A: the probability that a run of the "
             "condition ends above a NoDev run (U / 400; the paper's in both directions where "
             "it does not give the direction), morphodev's with its 95 % bootstrap interval; "
             "\"paper's A inside\": whether the paper's effect lies in that interval. The last "
             "two columns are left open while a condition has fewer than 20 runs.", "",
             "| condition | paper U | paper p | paper verdict | paper A | n | "
             "median [q25, q75] (m) | U | p (paper's test) | p (exact) | A [95 % interval] | "
             "verdict | same verdict | paper's A inside |",
             "|" + "---|" * 14]
    answer = {True: "yes", False: "**no**"}
    for _, r in rows.iterrows():
        paper_u = ("—" if r["paper_U"] is None or not np.isfinite(r["paper_U"])
                   else f"{r['paper_U']:g}")
        paper = (f"| {r['label']} | {paper_u} | {format_p(r['paper_p'])} | {r['paper_verdict']} | "
                 f"{r['paper_A'] or '—'} |")
        if not r["n"]:
            lines.append(f"{paper} 0 | no results here | | | | | | | |")
            continue
        u = "—" if not np.isfinite(r["U"]) else f"{r['U']:g}"
        lines.append(f"{paper} {r['n']} | {format_number(r['median'])} "
                     f"[{format_number(r['q25'])}, {format_number(r['q75'])}] | {u} | "
                     f"{format_p(r['p_normal_cc'])} | {format_p(r['p_value'])} | "
                     f"{superiority_cell(r)} | {r['verdict'] or '—'} | "
                     f"{answer.get(r['same_verdict'], '—')} | "
                     f"{answer.get(r['paper_A_inside'], '—')} |")
    return "\n".join(lines) + "\n"


def write_paper_comparison(table, out_dir):
    """Writes paper_comparison.md and .csv when the table has study conditions tested against
    NoDev; returns (markdown text or None, paths)."""
    if "nodev" not in set(table.loc[table["verdict"] == "baseline", "condition"]):
        return None, []
    rows = paper_comparison(table)
    return write_markdown_and_csv("paper_comparison", paper_comparison_markdown(rows), rows, out_dir)
