"""The results tables as Markdown and CSV."""

import numpy as np


def format_p(p):
    """p-value as the paper prints it (5 decimals), scientific below 1e-4, "—" when absent."""
    if p is None or not np.isfinite(p):
        return "—"
    if p < 1e-4:
        return f"{p:.2e}"
    return f"{p:.5f}"


def _num(x, digits=3):
    return "—" if x is None or not np.isfinite(x) else f"{x:.{digits}f}"


def _amount(a):
    return f"{a:+.0%}" if a else "0%"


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
                     "The verdict uses the first.")
    else:
        lines.append("Final-generation best fitness (distance travelled, m) per condition; "
                     "no baseline, so no tests.")
    lines.append("")
    lines.append("| condition | n | median (m) | q25 (m) | q75 (m) | U | p-value | p (paper's test) "
                 "| verdict |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    for _, r in table.iterrows():
        u = "—" if not np.isfinite(r["U"]) else f"{r['U']:g}"
        lines.append(f"| {r['label']} | {int(r['n'])} | {_num(r['median'])} | {_num(r['q25'])} | "
                     f"{_num(r['q75'])} | {u} | {format_p(r['p_value'])} | "
                     f"{format_p(r['p_normal_cc'])} | {r['verdict'] or '—'} |")
    return "\n".join(lines) + "\n"


def robustness_markdown(table):
    """Robustness: normalised fitness (perturbed / training) per condition and perturbation."""
    lines = ["Champions re-tested on perturbed bodies; fitness normalised by training fitness.", "",
             "| condition | perturbation | amount | n | median | q25 | q75 |",
             "|---|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        lines.append(f"| {r['label']} | {r['perturbation']} | {_amount(r['amount'])} | {int(r['n'])} | "
                     f"{_num(r['median'])} | {_num(r['q25'])} | {_num(r['q75'])} |")
    return "\n".join(lines) + "\n"


def write_comparison(table, out_dir, baseline_label, alpha):
    """Writes results_table.md and results_table.csv; returns (markdown text, paths)."""
    md = comparison_markdown(table, baseline_label, alpha)
    md_path = out_dir / "results_table.md"
    md_path.write_text(md, encoding="utf-8")
    csv_path = out_dir / "results_table.csv"
    table.drop(columns=["stars"]).to_csv(csv_path, index=False, float_format="%.6g")
    return md, [md_path, csv_path]


def write_robustness(table, out_dir):
    """Writes robustness_table.md and robustness_table.csv; returns (markdown text, paths)."""
    md = robustness_markdown(table)
    md_path = out_dir / "robustness_table.md"
    md_path.write_text(md, encoding="utf-8")
    csv_path = out_dir / "robustness_table.csv"
    table.to_csv(csv_path, index=False, float_format="%.6g")
    return md, [md_path, csv_path]
