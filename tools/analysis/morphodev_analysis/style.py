"""Paper-like matplotlib style, condition labels and one fixed colour per condition."""

import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


#: Axis label of every fitness axis.
FITNESS_LABEL = "Best fitness: distance travelled (m)"

_FAMILY_LABELS = {"growth": "Growth", "mr": "MR", "motion_range": "MR", "nodev": "NoDev"}
_FAMILY_MAPS = {"growth": "Blues", "mr": "Oranges", "motion_range": "Oranges"}
_OTHER_COLOURS = ["#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#d62728"]


def apply():
    """Sets the rcParams used by every figure: small serif-free fonts, no top/right spines."""
    plt.rcParams.update(
        {
            "font.size": 9,
            "axes.titlesize": 9,
            "axes.labelsize": 9,
            "legend.fontsize": 8,
            "xtick.labelsize": 8,
            "ytick.labelsize": 8,
            "axes.spines.top": False,
            "axes.spines.right": False,
            "axes.grid": True,
            "grid.color": "#dddddd",
            "grid.linewidth": 0.6,
            "axes.axisbelow": True,
            "savefig.dpi": 200,
            "savefig.bbox": "tight",
            "pdf.fonttype": 42,
            "figure.dpi": 100,
        }
    )


def split_name(name):
    """("growth", 60) for "growth_60"; (name, None) when the name has no numeric suffix."""
    m = re.fullmatch(r"([A-Za-z][A-Za-z_]*?)[_-](\d+)", name)
    if m:
        return m.group(1).lower(), int(m.group(2))
    return name.lower(), None


def label(name):
    """Pretty label: nodev -> NoDev, growth_60 -> Growth-60, mr_60 -> MR-60, others unchanged."""
    family, number = split_name(name)
    if family in _FAMILY_LABELS:
        pretty = _FAMILY_LABELS[family]
        return pretty if number is None else f"{pretty}-{number}"
    return name


def family_of(name):
    """The family of a condition ("growth", "mr", "nodev" or the name itself)."""
    family, _ = split_name(name)
    return "mr" if family == "motion_range" else family


def colours(names):
    """One colour per condition, fixed by its name so that every figure agrees.

    NoDev is dark grey; Growth-N are blues and MR-N oranges, darker for larger N (up to 120);
    other conditions take distinct colours in sorted order.
    """
    result = {}
    others = sorted(n for n in names if family_of(n) not in ("nodev",) + tuple(_FAMILY_MAPS))
    for name in names:
        family, number = split_name(name)
        if family == "nodev":
            result[name] = "#333333"
        elif family in _FAMILY_MAPS:
            n = 60 if number is None else number
            shade = 0.5 + 0.45 * min(max(n / 120.0, 0.0), 1.0)
            result[name] = matplotlib.colormaps[_FAMILY_MAPS[family]](shade)
        else:
            result[name] = _OTHER_COLOURS[others.index(name) % len(_OTHER_COLOURS)]
    return result


def sort_key(name):
    """Order of conditions in tables and figures: NoDev, Growth-N by N, MR-N by N, the rest."""
    family, number = split_name(name)
    rank = {"nodev": 0, "growth": 1, "mr": 2, "motion_range": 2}.get(family, 3)
    return (rank, family, -1 if number is None else number, name)


def save(fig, out_dir, stem):
    """Writes stem.png and stem.pdf in out_dir and closes the figure; returns both paths."""
    paths = []
    for ext in ("png", "pdf"):
        path = out_dir / f"{stem}.{ext}"
        fig.savefig(path)
        paths.append(path)
    plt.close(fig)
    return paths
