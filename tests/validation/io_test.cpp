#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/io/atomic_file.hpp"
#include "morphodev/io/json_file.hpp"
#include "morphodev/io/json_schema.hpp"
#include "morphodev/io/number_text.hpp"

namespace fs = std::filesystem;
using morphodev::InputError;
using morphodev::Problem;
using nlohmann::json;

namespace {

fs::path scratch_folder(const std::string& name) {
  const fs::path folder = fs::path(MORPHODEV_BINARY_DIR) / "tests-scratch" / "io" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string message_of(const std::string& text) {
  try {
    morphodev::parse_json_text(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const json kSchema = json::parse(R"({
  "type": "object", "additionalProperties": false, "required": ["a"],
  "properties": {
    "a": {"type": "number", "minimum": 0},
    "b": {"type": "array", "items": {"$ref": "#/definitions/item"}},
    "c": {"enum": ["x", "y"]},
    "d": {"type": "object", "properties": {"e": {"type": "integer", "default": 7}}, "default": {}}
  },
  "definitions": {"item": {"type": "object", "additionalProperties": false,
                           "properties": {"n": {"type": "string"}}}}
})");

bool has_problem(const std::vector<Problem>& problems, const std::string& pointer,
                 const std::string& part) {
  for (const Problem& p : problems) {
    if (p.pointer == pointer && p.message.find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("malformed JSON reports line and column") {
  CHECK(
      message_of("{\"a\": 1,\n  \"b\": x}").find("f.json: /: not valid JSON at line 2, column 8") !=
      std::string::npos);
}

TEST_CASE("a key given twice in one object is reported with its pointer") {
  try {
    morphodev::parse_json_text(R"({"a": [1, {"b": 1, "b": 2}], "c": {"d": 0}, "c": 1})", "f.json");
    FAIL("no error");
  } catch (const InputError& e) {
    REQUIRE(e.problems().size() == 2);
    CHECK(e.problems()[0].pointer == "/a/1/b");
    CHECK(e.problems()[1].pointer == "/c");
    CHECK(e.problems()[1].message.find("duplicate key \"c\"") != std::string::npos);
  }
  CHECK(morphodev::parse_json_text(R"({"a": {"x": 1}, "b": {"x": 2}})", "f").size() == 2);
}

TEST_CASE("an empty JSON file is an input error") {
  const fs::path folder = scratch_folder("empty");
  write_text(folder / "empty.json", "  \n");
  REQUIRE_THROWS_AS(morphodev::read_json_file(folder / "empty.json"), InputError);
  CHECK(message_of("").find("not valid JSON at line 1, column 1") != std::string::npos);
}

TEST_CASE("a missing JSON file is an input error naming the file") {
  const fs::path file = scratch_folder("missing") / "nothing.json";
  try {
    morphodev::read_json_file(file);
    FAIL("no error");
  } catch (const InputError& e) {
    REQUIRE(e.problems().size() == 1);
    CHECK(e.problems()[0].file == file.string());
    CHECK(e.problems()[0].pointer.empty());
  }
}

TEST_CASE("a valid JSON file is read") {
  const fs::path folder = scratch_folder("valid");
  write_text(folder / "ok.json", R"({"x": [1, 2.5, "s"]})");
  const json value = morphodev::read_json_file(folder / "ok.json");
  CHECK(value.at("x").at(1).get<double>() == 2.5);
}

TEST_CASE("schema violations become plain-word problems with JSON pointers") {
  const json doc =
      json::parse(R"({"a": "text", "b": [{"n": "ok"}, {"n": 3, "z": 1}], "c": "q", "k": 1})");
  const std::vector<Problem> problems = morphodev::validate_json(doc, kSchema, "f.json", "/base");
  CHECK(has_problem(problems, "/base/a", "expected a number, got a string"));
  CHECK(has_problem(problems, "/base/b/1/n", "expected a string, got an integer"));
  CHECK(has_problem(problems, "/base/b/1/z", "unknown key \"z\""));
  CHECK(has_problem(problems, "/base/c", "expected one of \"x\", \"y\""));
  CHECK(has_problem(problems, "/base/k", "unknown key \"k\""));
  for (const Problem& p : problems) CHECK(p.file == "f.json");
}

TEST_CASE("missing required keys and bounds are reported") {
  const std::vector<Problem> missing = morphodev::validate_json(json::object(), kSchema, "f.json");
  CHECK(has_problem(missing, "", "missing required key \"a\""));
  const std::vector<Problem> below = morphodev::validate_json(json{{"a", -0.5}}, kSchema, "f.json");
  REQUIRE(below.size() == 1);
  CHECK(below[0].pointer == "/a");
  CHECK(below[0].message == "must be >= 0");
}

TEST_CASE("every keyword's problem is worded from the schema, not from the validator's text") {
  const json schema = json::parse(R"({"type": "object", "properties": {
    "m": {"type": "number", "multipleOf": 0.5, "exclusiveMaximum": 4},
    "p": {"type": "string", "pattern": "^[a-z]+$", "maxLength": 3},
    "u": {"type": "array", "uniqueItems": true, "minItems": 3},
    "t": {"type": "array", "items": [{"type": "string"}], "additionalItems": false},
    "k": {"const": 3},
    "o": {"type": "object", "maxProperties": 1, "patternProperties": {"^x_": {}},
          "additionalProperties": false}}})");
  const json doc = json::parse(
      R"({"m": 4.25, "p": "Abcd", "u": [1, 1], "t": ["s", 2], "k": 4, "o": {"x_a": 1, "y": 2}})");
  const std::vector<Problem> problems = morphodev::validate_json(doc, schema, "f.json");
  CHECK(has_problem(problems, "/m", "must be a multiple of 0.5"));
  CHECK(has_problem(problems, "/m", "must be < 4"));
  CHECK(has_problem(problems, "/p", "must match the pattern \"^[a-z]+$\""));
  CHECK(has_problem(problems, "/p", "must be at most 3 characters long"));
  CHECK(has_problem(problems, "/u", "items must be unique"));
  CHECK(has_problem(problems, "/u", "must have at least 3 items"));
  CHECK(has_problem(problems, "/t", "must have at most 1 items"));
  CHECK(has_problem(problems, "/k", "expected 3"));
  CHECK(has_problem(problems, "/o", "must have at most 1 keys"));
  CHECK(has_problem(problems, "/o/y", "unknown key \"y\""));
  CHECK_FALSE(has_problem(problems, "/o/x_a", "unknown key"));
  CHECK(problems.size() == 10);
}

TEST_CASE("branches: each failing anyOf branch says what it expected; a matched one says nothing") {
  const json schema = json::parse(R"({"type": "object", "properties": {
    "f": {"anyOf": [{"type": "string"}, {"type": "integer", "minimum": 3}]},
    "i": {"if": {"type": "number"}, "then": {"minimum": 1}, "else": {"type": "string"}},
    "n": {"not": {"type": "string"}}}})");
  const std::vector<Problem> failing =
      morphodev::validate_json(json{{"f", 0.5}, {"i", true}, {"n", "s"}}, schema, "f");
  CHECK(has_problem(failing, "/f", "expected a string, got a number"));
  CHECK(has_problem(failing, "/f", "expected an integer, got a number"));
  CHECK_FALSE(has_problem(failing, "/f", "does not match any"));  // the branches say more
  CHECK(has_problem(failing, "/i", "expected a string, got a boolean"));
  CHECK_FALSE(has_problem(failing, "/i", "must be >= 1"));  // "if" failed: "then" does not apply
  CHECK(has_problem(failing, "/n", "matches a form that is not allowed"));
  const std::vector<Problem> one =
      morphodev::validate_json(json{{"f", "s"}, {"i", 0}}, schema, "f");
  REQUIRE(one.size() == 1);
  CHECK(one[0].pointer == "/i");
  CHECK(one[0].message == "must be >= 1");
}

TEST_CASE("a failure of a keyword the messages do not cover names the keyword") {
  const json schema = json::parse(R"({"type": "array", "contains": {"type": "string"}})");
  const std::vector<Problem> problems = morphodev::validate_json(json{1, 2}, schema, "f");
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].message == "does not satisfy the schema's \"contains\"");
}

TEST_CASE("a valid document has no problems") {
  CHECK(morphodev::validate_json(json{{"a", 1}, {"b", json::array()}}, kSchema, "f").empty());
}

TEST_CASE("validation gives the same answers from many threads") {
  const json doc = json{{"a", "wrong"}};
  const std::vector<Problem> expected = morphodev::validate_json(doc, kSchema, "f");
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 50; ++i) {
        const std::vector<Problem> got = morphodev::validate_json(doc, kSchema, "f");
        if (got.size() != expected.size() || got[0].message != expected[0].message) ++mismatches;
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  CHECK(mismatches.load() == 0);
}

TEST_CASE("schema defaults are filled recursively without overwriting") {
  const json filled = morphodev::fill_schema_defaults(json{{"a", 1}}, kSchema);
  CHECK(filled.at("d").at("e").get<int>() == 7);
  const json kept = morphodev::fill_schema_defaults(json{{"d", {{"e", 3}}}}, kSchema);
  CHECK(kept.at("d").at("e").get<int>() == 3);
}

TEST_CASE("built-in schemas are embedded and parse") {
  for (const char* name : {"robot.schema.json", "experiment.schema.json", "suite.schema.json"}) {
    REQUIRE(morphodev::has_builtin_schema(name));
    CHECK(morphodev::builtin_schema(name).is_object());
  }
  CHECK_THROWS(morphodev::builtin_schema("nothing.schema.json"));
}

TEST_CASE("pointer tokens are escaped") {
  CHECK(morphodev::append_pointer("/a", "b/c~d") == "/a/b~1c~0d");
  CHECK(morphodev::append_pointer("", std::size_t{3}) == "/3");
}

TEST_CASE("atomic writes replace the whole file and leave no temp files") {
  const fs::path folder = scratch_folder("atomic");
  const fs::path file = folder / "out.txt";
  morphodev::write_file_atomically(file, "old");
  morphodev::write_file_atomically(file, std::string(100000, 'n'));
  std::ifstream in(file, std::ios::binary);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(content == std::string(100000, 'n'));
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(folder)) entries += entry.is_regular_file();
  CHECK(entries == 1);
}

TEST_CASE("an atomic write into a missing folder throws and names the file") {
  const fs::path file = scratch_folder("atomic-missing") / "no" / "out.txt";
  try {
    morphodev::write_file_atomically(file, "x");
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find(file.string()) != std::string::npos);
  }
}

TEST_CASE("concurrent readers never see a partial file") {
  const fs::path folder = scratch_folder("atomic-readers");
  const fs::path file = folder / "data.txt";
  const std::string a(200000, 'a');
  const std::string b(300000, 'b');
  morphodev::write_file_atomically(file, a);
  std::atomic<bool> done{false};
  std::atomic<int> partial{0};
  std::thread reader([&] {
    while (!done) {
      std::ifstream in(file, std::ios::binary);
      const std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (s != a && s != b) ++partial;
    }
  });
  for (int i = 0; i < 40; ++i) morphodev::write_file_atomically(file, i % 2 ? a : b);
  done = true;
  reader.join();
  CHECK(partial.load() == 0);
}

TEST_CASE("numbers in messages read like %g and back as the same double") {
  CHECK(morphodev::number_text(0.1) == "0.1");
  CHECK(morphodev::number_text(0.0001) == "0.0001");
  CHECK(morphodev::number_text(1e8) == "1e+08");
  CHECK(morphodev::number_text(-2.5) == "-2.5");
  CHECK(morphodev::number_text(0.123456789) == "0.123456789");  // not rounded to 6 digits
  for (double x : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, 5e-324}) {
    CHECK(std::strtod(morphodev::number_text(x).c_str(), nullptr) == x);
  }
  CHECK(morphodev::format_double(0.0001) == "1e-04");  // files: shortest exact text instead
}
