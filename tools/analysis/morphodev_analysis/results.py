"""Reads the results layout of a run (docs/user-guide.md "Results"): experiments and suites."""

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from . import result_files as rf
from .errors import InputError

#: The columns the analysis needs in each file.
REQUIRED_SUMMARY_COLUMNS = ["run", "final_best"]
REQUIRED_GENERATION_COLUMNS = ["generation", "best"]
#: generations.csv columns that are not morphology parameters ("run" is added when read).
KNOWN_GENERATION_COLUMNS = set(rf.GENERATIONS_LEADING_COLUMNS + rf.GENERATIONS_TRAILING_COLUMNS
                               + ["run"])


@dataclass
class Experiment:
    """One experiment's results: its condition name, configuration, summary and curves."""

    name: str
    path: Path
    config: dict
    summary: pd.DataFrame
    generations: dict = field(default_factory=dict)  # run number -> DataFrame
    species: dict = field(default_factory=dict)  # run number -> species.csv DataFrame
    notes: list = field(default_factory=list)

    def final_best(self):
        """Final-generation best fitness of every run, in run order."""
        return self.summary.sort_values("run")["final_best"].to_numpy(dtype=float)

    def development_plugin(self):
        """The development plugin's name from experiment.json, or ""."""
        dev = self.config.get("development")
        return dev.get("plugin", "") if isinstance(dev, dict) else ""

    def morphology_columns(self):
        """Morphology parameter columns found in generations.csv (e.g. leg_extension)."""
        cols = []
        for df in self.generations.values():
            for c in df.columns:
                if c not in KNOWN_GENERATION_COLUMNS and c not in cols:
                    cols.append(c)
        return cols


def read_csv(path, required, text_columns=()):
    """Reads a CSV file; checks that the required columns exist and, but for text_columns, hold
    numbers."""
    try:
        df = pd.read_csv(path)
    except pd.errors.EmptyDataError:
        raise InputError(path, "line 1", "empty file: expected a header line") from None
    except (pd.errors.ParserError, UnicodeDecodeError) as e:
        raise InputError(path, "/", f"not a readable CSV file ({e})") from None
    df.columns = [str(c).strip() for c in df.columns]
    for col in required:
        if col not in df.columns:
            raise InputError(path, f"column {col}",
                             f"missing; expected columns {', '.join(required)}")
        if col in text_columns:
            continue
        values = pd.to_numeric(df[col], errors="coerce")
        bad = values.isna() & df[col].notna()
        if bad.any():
            line = int(np.flatnonzero(bad.to_numpy())[0]) + 2
            raise InputError(path, f"line {line}, column {col}",
                             f"expected a number, got '{df[col].iloc[line - 2]}'")
        df[col] = values
    return df


def read_json(path):
    """Reads a JSON file; a broken file is bad input."""
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except json.JSONDecodeError as e:
        raise InputError(path, "/", f"not valid JSON (line {e.lineno}: {e.msg})") from None
    except OSError as e:
        raise InputError(path, "/", f"cannot read ({e.strerror})") from None


def run_dirs(folder):
    """{run number: folder} for every run-NN subfolder."""
    runs = {}
    for p in sorted(Path(folder).iterdir()):
        run = rf.run_number(p.name)
        if run is not None and p.is_dir():
            runs[run] = p
    return runs


def is_experiment(folder):
    """True when the folder holds an experiment's results (summary.csv or run-NN/generations.csv)."""
    folder = Path(folder)
    if (folder / rf.SUMMARY_FILE).is_file():
        return True
    return folder.is_dir() and any((p / rf.GENERATIONS_FILE).is_file()
                                   for p in run_dirs(folder).values())


def load_experiment(folder):
    """Loads one experiment folder; notes say what was missing or derived."""
    folder = Path(folder)
    notes = []
    config = {}
    if (folder / rf.EXPERIMENT_FILE).is_file():
        config = read_json(folder / rf.EXPERIMENT_FILE)
        if not isinstance(config, dict):
            raise InputError(folder / rf.EXPERIMENT_FILE, "/", "expected a JSON object")
    name = config.get("name") if isinstance(config.get("name"), str) else folder.name
    generations = {}
    for run, p in run_dirs(folder).items():
        if (p / rf.GENERATIONS_FILE).is_file():
            df = read_csv(p / rf.GENERATIONS_FILE, REQUIRED_GENERATION_COLUMNS)
            if len(df):
                generations[run] = df.sort_values("generation").reset_index(drop=True)
    species = {}
    for run, p in run_dirs(folder).items():
        if (p / rf.SPECIES_FILE).is_file():
            df = read_csv(p / rf.SPECIES_FILE, rf.SPECIES_COLUMNS)
            if len(df):
                species[run] = df.sort_values(["generation", "species_id"]).reset_index(drop=True)
    summary = None
    has_summary = (folder / rf.SUMMARY_FILE).is_file()
    if has_summary:
        summary = read_csv(folder / rf.SUMMARY_FILE, REQUIRED_SUMMARY_COLUMNS)
        summary = summary.dropna(subset=["final_best"])
    if (summary is None or summary.empty) and generations:
        rows = [{"run": r, "final_best": float(df["best"].iloc[-1]),
                 "last_generation": int(df["generation"].iloc[-1])}
                for r, df in generations.items()]
        summary = pd.DataFrame(rows)
        why = "summary.csv lists no finished run" if has_summary else "no summary.csv"
        notes.append(f"{name}: {why}; final fitness taken from the last line of each run's "
                     f"generations.csv (runs may be unfinished)")
    elif summary is None:
        raise InputError(folder, "/", "no results: expected summary.csv or run-NN/generations.csv")
    expected_runs = config.get("runs")
    if isinstance(expected_runs, int) and len(summary) < expected_runs:
        notes.append(f"{name}: {len(summary)} of {expected_runs} runs finished")
    missing_curves = sorted(set(summary["run"].astype(int)) - set(generations))
    if missing_curves:
        notes.append(f"{name}: no generations.csv for run(s) {', '.join(map(str, missing_curves))}")
    return Experiment(name=name, path=folder, config=config, summary=summary,
                      generations=generations, species=species, notes=notes)


def load_results(root):
    """Loads an experiment folder or a suite folder (subfolders that are experiments).

    Returns (experiments, notes). Raises InputError when the folder does not exist or holds no
    results at all.
    """
    root = Path(root)
    if not root.exists():
        raise InputError(root, "/", "no such folder")
    if not root.is_dir():
        raise InputError(root, "/", "not a folder: expected an experiment or suite output folder")
    if is_experiment(root):
        exp = load_experiment(root)
        if exp.summary.empty:
            raise InputError(root / rf.SUMMARY_FILE, "line 2", "no finished runs yet")
        return [exp], list(exp.notes)
    experiments, notes = [], []
    for sub in sorted(p for p in root.iterdir() if p.is_dir()):
        if is_experiment(sub):
            exp = load_experiment(sub)
            if len(exp.summary) == 0:
                notes.append(f"{exp.name}: summary.csv has no finished runs; skipped")
                continue
            experiments.append(exp)
            notes.extend(exp.notes)
        elif (sub / rf.EXPERIMENT_FILE).is_file():
            notes.append(f"{sub.name}: no results yet (experiment.json but no summary.csv); "
                         f"skipped")
    if not experiments:
        raise InputError(root, "/", "no results: expected summary.csv here (an experiment) or in "
                                    "its subfolders (a suite)")
    names = [e.name for e in experiments]
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise InputError(root, "/", f"two experiment folders share the name {dupes[0]}")
    return experiments, notes


def load_robustness(root, experiments):
    """Every robustness.csv in the root folder and in the experiments' folders, concatenated."""
    required = ["run", "perturbation", "amount", "normalised"]
    paths = [Path(root) / rf.ROBUSTNESS_FILE] + [e.path / rf.ROBUSTNESS_FILE for e in experiments]
    frames, seen = [], set()
    for p in paths:
        if p.is_file() and p.resolve() not in seen:
            seen.add(p.resolve())
            df = read_csv(p, required, text_columns=("perturbation",))
            if "condition" not in df.columns:
                owner = next((e.name for e in experiments if e.path == p.parent), p.parent.name)
                df["condition"] = owner
            df["condition"] = df["condition"].astype(str)
            df["perturbation"] = df["perturbation"].astype(str)
            frames.append(df)
    if not frames:
        return None
    return pd.concat(frames, ignore_index=True).drop_duplicates()
