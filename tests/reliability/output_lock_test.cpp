#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/output_lock.hpp"
#include "morphodev/experiment/runner.hpp"
#include "test_support.hpp"

using namespace morphodev;
using namespace morphodev::testing;
namespace fs = std::filesystem;

TEST_CASE("a second lock on an output folder is refused with the holder's pid and host") {
  const fs::path out = fresh_folder("lock-twice");
  OutputLock first(out);
  CHECK(first.stale_holder().empty());
  try {
    OutputLock second(out);
    FAIL("the second lock was granted");
  } catch (const InputError& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Contains((out / ".morphodev.lock").string() +
                                        ": /: the output folder is in use by another morphodev "
                                        "run (pid " + std::to_string(::getpid()) + " on host "));
  }
}

TEST_CASE("a released lock is removed and can be taken again") {
  const fs::path out = fresh_folder("lock-release");
  { OutputLock first(out); }
  CHECK_FALSE(fs::exists(out / ".morphodev.lock"));
  OutputLock again(out);
  CHECK(again.stale_holder().empty());
}

TEST_CASE("a lock file left by a dead process is taken over as stale") {
  const fs::path out = fresh_folder("lock-stale");
  std::ofstream(out / ".morphodev.lock") << "pid 4194303 on host elsewhere since 2026-01-01T00:00:00Z\n";
  OutputLock lock(out);
  CHECK(lock.stale_holder() == "pid 4194303 on host elsewhere since 2026-01-01T00:00:00Z");
}

TEST_CASE("run_experiment refuses a folder another run holds, even with resume") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path out = fresh_folder("lock-run");
  OutputLock holder(out);
  RunOptions options;
  options.out = out;
  options.progress = false;
  options.resume = true;
  CHECK_THROWS_WITH(run_experiment(config, build_plugins(), options),
                    Catch::Contains("in use by another morphodev run"));
  CHECK_FALSE(fs::exists(out / "experiment.json"));
}
