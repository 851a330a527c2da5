#pragma once

/// @file
/// The robustness study (the paper's Fig. 4): every champion of the chosen conditions re-run on
/// its final morphology, unchanged and with the leg length and the motion range perturbed.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "morphodev/plugin_registry.hpp"
#include "morphodev/robot_model.hpp"

namespace morphodev {

/// What the robustness study perturbs, and by how much.
struct RobustnessOptions {
  /// Experiments of a suite to test (ignored when the folder is one experiment's results).
  std::vector<std::string> conditions{"nodev", "growth_60", "mr_60"};
  /// Relative perturbations, each applied to the leg length and to the motion range.
  std::vector<double> amounts{-0.10, -0.05, 0.05, 0.10};
  /// Morphology parameter that lengthens the legs.
  std::string leg_parameter = "leg_extension";
  /// Leg length (m) at zero extension: leg length = base + extension.
  double leg_base_length = 0.10;
  /// Morphology parameter that scales the motion range.
  std::string range_parameter = "motion_range_scale";
};

/// One perturbed morphology.
struct Perturbation {
  /// "none", "leg_length" or "motion_range".
  std::string kind;
  /// The relative amount (0 for "none").
  double amount = 0.0;
  /// The morphology to evaluate on.
  MorphologyParameters morphology;
};

/// The morphologies a champion is tested on: "none" (the final morphology) first, then per
/// amount a: the leg length (extension e becomes e + a (base + e), so the whole leg changes by
/// the fraction a) and the motion range (scale s becomes s (1 + a)).
std::vector<Perturbation> robustness_perturbations(const MorphologyParameters& final_morphology,
                                                   const RobustnessOptions& options);

/// One line of robustness.csv.
struct RobustnessRow {
  /// The experiment's name.
  std::string condition;
  /// The champion's run number.
  int run = 0;
  /// Perturbation::kind.
  std::string perturbation;
  /// Perturbation::amount.
  double amount = 0.0;
  /// The fitness on the perturbed morphology.
  double fitness = 0.0;
  /// fitness / the same champion's fitness unperturbed (0 when that is 0).
  double normalised = 0.0;
};

/// The outcome of a robustness study.
struct RobustnessStudy {
  /// Per experiment, per champion (by run), its perturbations in robustness_perturbations()
  /// order.
  std::vector<RobustnessRow> rows;
  /// Champions tested.
  int champions = 0;
};

/// The experiment results to test: the folder itself when it is one experiment's results,
/// otherwise the conditions found in it (a suite's output), in name order. Conditions not
/// found are appended to `missing` (when given).
/// @throws InputError when none is found.
std::vector<std::filesystem::path> robustness_experiments(
    const std::filesystem::path& folder, const std::vector<std::string>& conditions,
    std::vector<std::string>* missing);

/// Runs the robustness study on the champions of these experiment results folders, in
/// parallel (the caller limits the threads). `notify` receives what the user should know
/// about the robot each experiment uses (robot_notice()), when there is something.
/// @throws InputError when a perturbed morphology is outside the robot's ranges (before any
/// evaluation), or a results file does not read.
RobustnessStudy run_robustness(const std::vector<std::filesystem::path>& experiments,
                               const RobustnessOptions& options, const PluginRegistry& plugins,
                               const std::function<void(const std::string&)>& notify);

/// The text of robustness.csv (header and one line per row).
std::string robustness_csv(const std::vector<RobustnessRow>& rows);

}  // namespace morphodev
