#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "morphodev/experiment/config.hpp"
#include "morphodev/io/json_file.hpp"
#include "validation_support.hpp"

namespace fs = std::filesystem;
using morphodev::Problem;

namespace {

std::string listing(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& p : problems) text += "  " + p.to_string() + "\n";
  return text;
}

}  // namespace

TEST_CASE("the invalid corpus has at least 30 files, each in the manifest") {
  const nlohmann::json manifest =
      morphodev::read_json_file(validation_test::corpus() / "expected.json");
  int files = 0;
  for (const auto& entry : fs::directory_iterator(validation_test::corpus())) {
    if (entry.path().filename() == "expected.json") continue;
    ++files;
    CHECK(manifest.contains(entry.path().filename().string()));
  }
  CHECK(files >= 30);
  CHECK(static_cast<int>(manifest.size()) == files);
}

TEST_CASE("every invalid corpus file reports its expected pointer and message") {
  const nlohmann::json manifest =
      morphodev::read_json_file(validation_test::corpus() / "expected.json");
  for (const auto& [name, expected] : manifest.items()) {
    const fs::path file = validation_test::corpus() / name;
    const std::vector<Problem> problems =
        morphodev::validate_file(file, validation_test::plugins());
    const std::string pointer = expected.at("pointer").get<std::string>();
    const std::string part = expected.at("message").get<std::string>();
    bool found = false;
    for (const Problem& p : problems) {
      found = found || (p.file == file.string() && p.pointer == pointer &&
                        p.message.find(part) != std::string::npos);
    }
    INFO(name << ": expected " << pointer << " with \"" << part << "\"; got\n"
              << listing(problems));
    CHECK(found);
  }
}

TEST_CASE("every valid file and the study's robot validate without problems") {
  std::vector<fs::path> files{fs::path(MORPHODEV_SOURCE_DIR) / "experiments" / "robots" /
                              "quadruped_8dof.json"};
  for (const auto& entry : fs::directory_iterator(validation_test::valid())) {
    files.push_back(entry.path());
  }
  for (const fs::path& file : files) {
    const std::vector<Problem> problems =
        morphodev::validate_file(file, validation_test::plugins());
    INFO(file.string() << "\n" << listing(problems));
    CHECK(problems.empty());
  }
}

TEST_CASE("the study's experiment files validate") {
  const fs::path folder = fs::path(MORPHODEV_SOURCE_DIR) / "experiments" / "paper_2020";
  if (!fs::is_directory(folder)) return;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".json") continue;
    const std::vector<Problem> problems =
        morphodev::validate_file(entry.path(), validation_test::plugins());
    INFO(entry.path().string() << "\n" << listing(problems));
    CHECK(problems.empty());
  }
}
