"""The files of a results folder, stated once for Python: folder and file names and the columns
of every CSV file. The C++ statement is core/include/morphodev/experiment/result_files.hpp
(what `morphodev run` writes); the CTest `analysis:result_files_agree` checks that the two agree
on a real run. docs/user-guide.md ("Results") describes the files; schemas/champion.schema.json
and schemas/checkpoint.schema.json describe the JSON documents."""

import re

#: OUT/experiment.json: the resolved experiment.
EXPERIMENT_FILE = "experiment.json"
#: OUT/summary.csv: one line per finished run.
SUMMARY_FILE = "summary.csv"
#: OUT/robustness.csv (what `morphodev robustness` writes by default).
ROBUSTNESS_FILE = "robustness.csv"
#: OUT/run-NN/generations.csv: one line per generation.
GENERATIONS_FILE = "generations.csv"
#: OUT/run-NN/species.csv: the species of every generation.
SPECIES_FILE = "species.csv"
#: OUT/run-NN/champion.json: the run's best genome.
CHAMPION_FILE = "champion.json"
#: OUT/run-NN/checkpoint.json: the state a run resumes from.
CHECKPOINT_FILE = "checkpoint.json"
#: OUT/run-NN/checkpoint.prev.json: the checkpoint of the generation before.
PREVIOUS_CHECKPOINT_FILE = "checkpoint.prev.json"
#: The "format" of checkpoint.json.
CHECKPOINT_FORMAT = "morphodev-checkpoint-1"

#: generations.csv columns before the robot's morphology parameters.
GENERATIONS_LEADING_COLUMNS = ["generation", "best", "mean", "median", "q25", "q75", "species",
                               "evaluations", "best_neurons", "best_links"]
#: generations.csv columns after the morphology parameters.
GENERATIONS_TRAILING_COLUMNS = ["failed_evaluations", "reused_evaluations", "wall_s"]
#: species.csv columns.
SPECIES_COLUMNS = ["generation", "species_id", "size"]
#: summary.csv columns.
SUMMARY_COLUMNS = ["run", "seed", "final_best", "best_ever", "generation_of_best_ever"]
#: robustness.csv columns.
ROBUSTNESS_COLUMNS = ["condition", "run", "perturbation", "amount", "fitness", "normalised"]

_RUN_FOLDER = re.compile(r"run-(\d{2,9})")


def generations_columns(morphology_parameters):
    """Every generations.csv column of a robot with these morphology parameters (in the robot's
    order)."""
    return GENERATIONS_LEADING_COLUMNS + list(morphology_parameters) + GENERATIONS_TRAILING_COLUMNS


def run_folder_name(run):
    """"run-NN" (two digits at least) for a 1-based run number."""
    return f"run-{run:02d}"


def run_number(name):
    """The run number of a "run-NN" folder name, or None for any other name."""
    match = _RUN_FOLDER.fullmatch(name)
    return int(match.group(1)) if match else None
