// The bare ODE reference loop of `morphodev bench physics` as a program: times
// morphodev::ode::bare_evaluation (ode_bare_loop.hpp) on one thread and on THREADS.
//
// morphodev_bench_ode_bare ROBOT_FILE MORPHOLOGY_JSON PARAMS_JSON TARGETS_FILE STEP
//                          WARMUP_STEPS STEPS_PER_CONTROL EVALUATIONS THREADS
//
// TARGETS_FILE holds one line of joint targets per control step (the controller's outputs,
// recorded by the bench). Prints one JSON object.
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/robot_model.hpp"
#include "ode_bare_loop.hpp"
#include "ode_parameters.hpp"
#include "ode_runtime.hpp"

int main(int argc, char** argv) {
  using namespace morphodev::ode;
  if (argc != 10) {
    std::cerr << "usage: morphodev_bench_ode_bare ROBOT_FILE MORPHOLOGY_JSON PARAMS_JSON "
                 "TARGETS_FILE STEP WARMUP_STEPS STEPS_PER_CONTROL EVALUATIONS THREADS\n";
    return 2;
  }
  try {
    const auto morphology = nlohmann::json::parse(argv[2]).get<std::map<std::string, double>>();
    const auto robot = morphodev::RobotModel::load(argv[1]).resolve(morphology);
    const OdeParameters parameters = parse_parameters(nlohmann::json::parse(argv[3]));
    morphodev::ReferenceRun run;
    std::ifstream in(argv[4]);
    for (std::string line; std::getline(in, line);) {
      std::istringstream fields(line);
      std::vector<double> row;
      for (double v; fields >> v;) row.push_back(v);
      if (row.size() == robot.controlled.size()) run.targets.push_back(row);
    }
    run.settings.step = std::stod(argv[5]);
    run.warmup_steps = std::stoi(argv[6]);
    run.steps_per_control = std::stoi(argv[7]);
    const int evaluations = std::stoi(argv[8]);
    const int threads = std::stoi(argv[9]);
    if (run.targets.empty() || run.steps_per_control < 1 || run.warmup_steps < 0 ||
        evaluations < 1 || threads < 1) {
      std::cerr << "morphodev_bench_ode_bare: nothing to run\n";
      return 2;
    }
    prepare_thread();
    bare_evaluation(robot, parameters, run);  // warm-up
    using clock = std::chrono::steady_clock;
    const std::clock_t cpu0 = std::clock();
    const auto t0 = clock::now();
    double final_x = 0.0;
    for (int e = 0; e < evaluations; ++e) final_x = bare_evaluation(robot, parameters, run)[0];
    const double one = std::chrono::duration<double>(clock::now() - t0).count();
    const double cpu_ms =
        1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / evaluations;
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<size_t>(threads));
    tbb::task_arena arena(threads);
    const std::clock_t cpu1 = std::clock();
    const auto t1 = clock::now();
    arena.execute([&] {
      tbb::parallel_for(0, evaluations, [&](int) {
        prepare_thread();
        bare_evaluation(robot, parameters, run);
      });
    });
    const double all = std::chrono::duration<double>(clock::now() - t1).count();
    const double parallel_cpu_ms =
        1000.0 * static_cast<double>(std::clock() - cpu1) / CLOCKS_PER_SEC / evaluations;
    nlohmann::json out{{"evaluations", evaluations},
                       {"threads", threads},
                       {"one_thread_evaluations_per_second", evaluations / one},
                       {"all_threads_evaluations_per_second", evaluations / all},
                       {"cpu_ms_per_evaluation", cpu_ms},
                       {"parallel_cpu_ms_per_evaluation", parallel_cpu_ms},
                       {"final_x", final_x}};
    std::cout << out.dump() << '\n';
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "morphodev_bench_ode_bare: " << e.what() << '\n';
    return 2;
  }
}
