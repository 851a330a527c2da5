#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"

namespace morphodev::cli {

namespace fs = std::filesystem;

namespace {

/// Debian's interpreter: the one with numpy, scipy, pandas and matplotlib.
constexpr const char* kPython = "/usr/bin/python3";

struct AnalyzeArguments {
  std::string folder;
  std::string baseline;
  std::string conditions;
  std::string curves;
  std::string out;
  std::string alpha;
  std::string engines;
};

/// The folder holding analyze.py: $MORPHODEV_ANALYSIS_DIR, the install's share folder beside the
/// program, or the source tree's tools/analysis.
fs::path find_analysis_dir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("MORPHODEV_ANALYSIS_DIR"); env && *env) {
    candidates.emplace_back(env);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share/morphodev/analysis");
  candidates.push_back(fs::path(MORPHODEV_SOURCE_DIR) / "tools/analysis");
  for (const fs::path& dir : candidates) {
    if (fs::is_regular_file(dir / "analyze.py", ec)) return dir;
  }
  std::string tried;
  for (const fs::path& dir : candidates) tried += "\n  " + dir.string();
  throw std::runtime_error("analyze: analyze.py not found; looked in:" + tried);
}

/// Runs the program with its arguments, waits, and returns its exit code (1 if it was killed).
int run_program(const std::vector<std::string>& command) {
  std::vector<char*> argv;
  for (const std::string& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("analyze: fork: ") + std::strerror(errno));
  if (pid == 0) {
    execv(argv[0], argv.data());
    const std::string message =
        std::string("analyze: cannot run ") + argv[0] + ": " + std::strerror(errno) + "\n";
    (void)!write(2, message.data(), message.size());
    _exit(1);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("analyze: ") + std::strerror(errno));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

int analyze(const AnalyzeArguments& arguments) {
  std::vector<std::string> extra;
  const std::pair<const char*, const std::string*> options[] = {
      {"--baseline", &arguments.baseline},
      {"--conditions", &arguments.conditions},
      {"--curves", &arguments.curves},
      {"--out", &arguments.out},
      {"--alpha", &arguments.alpha},
      {"--engines", &arguments.engines}};
  for (const auto& [flag, value] : options) {
    if (!value->empty()) {
      extra.emplace_back(flag);
      extra.push_back(*value);
    }
  }
  return run_analysis(arguments.folder, extra);
}

}  // namespace

int run_analysis(const fs::path& results, const std::vector<std::string>& arguments) {
  const fs::path script = find_analysis_dir() / "analyze.py";
  if (access(kPython, X_OK) != 0) {
    throw std::runtime_error(std::string("analyze: ") + kPython +
                             " not found (install Debian's python3 with numpy, scipy, pandas, "
                             "matplotlib)");
  }
  std::vector<std::string> command{kPython, script.string(), results.string()};
  command.insert(command.end(), arguments.begin(), arguments.end());
  return run_program(command);
}

void add_analyze_command(CLI::App& app, Action& action) {
  auto arguments = std::make_shared<AnalyzeArguments>();
  CLI::App* command = app.add_subcommand(
      "analyze", "Statistics and figures (PNG, PDF) of an experiment's or a suite's results");
  command->add_option("folder", arguments->folder, "An experiment's or a suite's results folder")
      ->required();
  command->add_option("--baseline", arguments->baseline,
                      "Condition the others are tested against (default: nodev)");
  command->add_option("--conditions", arguments->conditions,
                      "Comma-separated conditions to analyse (default: all)");
  command->add_option("--curves", arguments->curves,
                      "Comma-separated conditions of the fitness-curve figures");
  command->add_option("--out", arguments->out, "Output folder (default: FOLDER/analysis)");
  command->add_option("--alpha", arguments->alpha, "Significance level (default: 0.05)");
  command->add_option("--engines", arguments->engines,
                      "Comma-separated results folders of the same conditions on other physics "
                      "backends: each backend's results and verdicts side by side "
                      "(engines_table.md)");
  command->callback([arguments, &action] { action = [arguments] { return analyze(*arguments); }; });
}

}  // namespace morphodev::cli
