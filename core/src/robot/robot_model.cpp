#include "morphodev/robot_model.hpp"

#include "morphodev/io/json_file.hpp"
#include "morphodev/io/json_schema.hpp"
#include "robot/robot_data.hpp"

namespace morphodev {

std::vector<Problem> RobotModel::check(const nlohmann::json& document, const std::string& file) {
  std::vector<Problem> problems =
      validate_json(document, builtin_schema("robot.schema.json"), file);
  if (problems.empty()) parse_robot(document, file, &problems);
  return problems;
}

RobotModel RobotModel::from_json(const nlohmann::json& document, const std::string& file) {
  std::vector<Problem> problems =
      validate_json(document, builtin_schema("robot.schema.json"), file);
  if (!problems.empty()) throw InputError(problems);
  auto data = std::make_shared<Data>(parse_robot(document, file, &problems));
  if (!problems.empty()) throw InputError(problems);
  return RobotModel(std::move(data));
}

RobotModel RobotModel::load(const std::filesystem::path& file) {
  return from_json(read_json_file(file), file.string());
}

const std::vector<MorphologyParameterSpec>& RobotModel::morphology_parameters() const {
  return data_->parameters;
}

MorphologyParameters RobotModel::defaults() const {
  MorphologyParameters values;
  for (const MorphologyParameterSpec& spec : data_->parameters) {
    values[spec.name] = spec.default_value;
  }
  return values;
}

const std::string& RobotModel::name() const {
  return data_->name;
}

const nlohmann::json& RobotModel::document() const {
  return data_->document;
}

const std::string& RobotModel::file() const {
  return data_->file;
}

}  // namespace morphodev
