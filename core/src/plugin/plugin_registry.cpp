#include "morphodev/plugin_registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <regex>
#include <set>
#include <sstream>
#include <system_error>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "morphodev/io/json_schema.hpp"
#include "morphodev/plugin.hpp"
#include "morphodev/plugin_parameters.hpp"
#include "plugin/layout_check.hpp"

namespace morphodev {

namespace fs = std::filesystem;

struct PluginRegistry::Library {
  boost::dll::shared_library library;
};

namespace {

std::vector<fs::path> split_path_list(const char* text) {
  std::vector<fs::path> paths;
  if (text == nullptr) return paths;
  std::stringstream stream{std::string(text)};
  std::string entry;
  while (std::getline(stream, entry, ':')) {
    if (!entry.empty()) paths.emplace_back(entry);
  }
  return paths;
}

bool is_shared_library_name(const fs::path& file) { return file.extension() == ".so"; }

std::string join_names(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? std::string("(none found)") : text;
}

/// Checks the descriptor's fields; returns the reason it is unacceptable, or "".
std::string descriptor_problem(const PluginDescriptor& descriptor) {
  if (descriptor.abi_version != kAbiVersion) {
    return "descriptor declares ABI version " + std::to_string(descriptor.abi_version) +
           " but the library reports " + std::to_string(kAbiVersion);
  }
  if (descriptor.kind < static_cast<int>(PluginKind::kPhysics) ||
      descriptor.kind > static_cast<int>(PluginKind::kFitness)) {
    return "descriptor has unknown plugin kind " + std::to_string(descriptor.kind);
  }
  if (descriptor.name == nullptr || descriptor.version == nullptr ||
      descriptor.parameters_schema == nullptr) {
    return "descriptor lacks a name, a version or a parameters schema";
  }
  static const std::regex dotted_name{"[a-z][a-z0-9_]*(\\.[a-z][a-z0-9_]*)+"};
  const std::string name = descriptor.name;
  if (!std::regex_match(name, dotted_name)) {
    return "plugin name \"" + name + "\" is not a dotted lower-case name like \"physics.ode\"";
  }
  const std::string kind = to_string(static_cast<PluginKind>(descriptor.kind));
  if (name.compare(0, kind.size() + 1, kind + ".") != 0) {
    return "plugin name \"" + name + "\" does not start with its kind \"" + kind + ".\"";
  }
  static const std::regex semantic_version{"[0-9]+\\.[0-9]+\\.[0-9]+([-+][0-9A-Za-z.-]+)?"};
  if (!std::regex_match(std::string(descriptor.version), semantic_version)) {
    return "plugin version \"" + std::string(descriptor.version) +
           "\" is not MAJOR.MINOR.PATCH";
  }
  return "";
}

struct Inspected {
  PluginInfo info;
  std::shared_ptr<PluginRegistry::Library> library;
};

}  // namespace

std::vector<fs::path> default_plugin_search_path() {
  std::vector<fs::path> candidates = split_path_list(std::getenv("MORPHODEV_PLUGIN_PATH"));
  boost::system::error_code error;
  const boost::dll::fs::path program = boost::dll::program_location(error);
  const fs::path beside_program =
      error ? fs::path() : fs::path(program.parent_path().string()) / ".." / "lib" / "morphodev" /
                               "plugins";
  if (!beside_program.empty() && fs::is_directory(beside_program)) {
    candidates.push_back(beside_program);  // an installed morphodev uses its own plugins
  } else {
    candidates.emplace_back(MORPHODEV_BUILD_PLUGIN_DIR);
    candidates.emplace_back(MORPHODEV_INSTALL_PLUGIN_DIR);
  }
  std::vector<fs::path> path;
  std::set<fs::path> seen;
  for (const fs::path& candidate : candidates) {
    std::error_code ignored;
    if (!fs::is_directory(candidate, ignored)) continue;
    const fs::path canonical = fs::weakly_canonical(candidate, ignored);
    if (seen.insert(canonical).second) path.push_back(canonical);
  }
  return path;
}

static Inspected inspect_library(const fs::path& file) {
  auto fail = [&file](const std::string& reason) -> PluginError {
    return PluginError(file.string() + ": " + reason);
  };
  auto library = std::make_shared<PluginRegistry::Library>();
  try {
    library->library.load(boost::dll::fs::path(file.string()),
                          boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw fail(std::string("not a loadable shared library (") + e.what() + ")");
  }
  boost::dll::shared_library& lib = library->library;
  if (!lib.has(kAbiVersionSymbol)) {
    throw fail(std::string("not a morphodev plugin: no ") + kAbiVersionSymbol + " symbol");
  }
  const int abi = lib.get<PluginAbiVersionFunction>(kAbiVersionSymbol)();
  if (abi != kAbiVersion) {
    throw fail("built against plugin ABI version " + std::to_string(abi) +
               ", this morphodev needs " + std::to_string(kAbiVersion) + "; rebuild the plugin");
  }
  if (!lib.has(kLayoutSymbol)) {
    throw fail(std::string("no layout record: the ") + kLayoutSymbol +
               " symbol is missing (use MORPHODEV_REGISTER_PLUGIN)");
  }
  const LayoutRecord* layout = lib.get<PluginLayoutFunction>(kLayoutSymbol)();
  if (layout == nullptr) throw fail("the layout record is null");
  if (const std::string problem = layout_problem(*layout); !problem.empty()) throw fail(problem);
  if (!lib.has(kDescriptorSymbol)) {
    throw fail(std::string("no plugin descriptor: the ") + kDescriptorSymbol +
               " symbol is missing (use MORPHODEV_REGISTER_PLUGIN)");
  }
  const PluginDescriptor* descriptor = lib.get<PluginDescriptorFunction>(kDescriptorSymbol)();
  if (descriptor == nullptr) throw fail("the plugin descriptor is null");
  if (const std::string problem = descriptor_problem(*descriptor); !problem.empty()) {
    throw fail(problem);
  }
  if (!lib.has(kCreateSymbol)) {
    throw fail(std::string("no factory: the ") + kCreateSymbol + " symbol is missing");
  }
  Inspected inspected;
  PluginInfo& info = inspected.info;
  info.name = descriptor->name;
  info.kind = static_cast<PluginKind>(descriptor->kind);
  info.version = descriptor->version;
  info.description = descriptor->description == nullptr ? "" : descriptor->description;
  info.library = file;
  try {
    info.parameters_schema = nlohmann::json::parse(descriptor->parameters_schema);
  } catch (const nlohmann::json::parse_error& e) {
    throw fail("parameters schema of plugin \"" + info.name + "\" is not valid JSON: " +
               e.what());
  }
  if (!info.parameters_schema.is_object()) {
    throw fail("parameters schema of plugin \"" + info.name + "\" is not a JSON object");
  }
  inspected.library = std::move(library);
  return inspected;
}

PluginInfo PluginRegistry::inspect(const fs::path& library) { return inspect_library(library).info; }

PluginRegistry PluginRegistry::discover(const std::vector<fs::path>& search_path) {
  PluginRegistry registry;
  registry.search_path_ = search_path;
  std::vector<Inspected> accepted;
  for (const fs::path& folder : search_path) {
    std::error_code error;
    std::vector<fs::path> files;
    for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
      if (is_shared_library_name(it->path())) files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      try {
        Inspected inspected = inspect_library(file);
        auto same_name = std::find_if(accepted.begin(), accepted.end(), [&](const Inspected& a) {
          return a.info.name == inspected.info.name;
        });
        if (same_name != accepted.end()) {
          registry.refusals_.push_back(
              {file, file.string() + ": duplicate plugin name \"" + inspected.info.name +
                         "\", already provided by " + same_name->info.library.string()});
          continue;
        }
        accepted.push_back(std::move(inspected));
      } catch (const PluginError& e) {
        registry.refusals_.push_back({file, e.what()});
      }
    }
  }
  std::sort(accepted.begin(), accepted.end(),
            [](const Inspected& a, const Inspected& b) { return a.info.name < b.info.name; });
  for (Inspected& inspected : accepted) {
    registry.plugins_.push_back(std::move(inspected.info));
    registry.libraries_.push_back(std::move(inspected.library));
  }
  return registry;
}

const PluginRegistry& PluginRegistry::instance() {
  static const PluginRegistry registry = discover(default_plugin_search_path());
  return registry;
}

const PluginInfo* PluginRegistry::find(const std::string& name) const {
  for (const PluginInfo& info : plugins_) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

std::vector<std::string> PluginRegistry::names(PluginKind kind) const {
  std::vector<std::string> result;
  for (const PluginInfo& info : plugins_) {
    if (info.kind == kind) result.push_back(info.name);
  }
  return result;
}

void PluginRegistry::check_kind(const std::string& name, PluginKind kind) const {
  const PluginInfo* info = find(name);
  if (info == nullptr) {
    throw PluginError("unknown " + std::string(to_string(kind)) + " plugin \"" + name +
                      "\"; valid names: " + join_names(names(kind)));
  }
  if (info->kind != kind) {
    throw PluginError("plugin \"" + name + "\" is a " + to_string(info->kind) +
                      " plugin, not a " + to_string(kind) + " plugin");
  }
}

nlohmann::json PluginRegistry::resolve_parameters(PluginKind kind, const std::string& name,
                                                  const nlohmann::json& parameters,
                                                  const std::string& file,
                                                  const std::string& pointer) const {
  const PluginInfo* info = find(name);
  if (info == nullptr || info->kind != kind) {
    throw InputError(file, pointer + "/plugin",
                     "unknown " + std::string(to_string(kind)) + " plugin \"" + name +
                         "\"; valid names: " + join_names(names(kind)));
  }
  const nlohmann::json given = parameters.is_null() ? nlohmann::json::object() : parameters;
  if (!given.is_object()) {
    throw InputError(file, pointer + "/params",
                     "expected an object of parameters for plugin \"" + name + "\"");
  }
  std::vector<Problem> problems =
      validate_json(given, info->parameters_schema, file, pointer + "/params");
  if (!problems.empty()) throw InputError(std::move(problems));
  return with_schema_defaults(info->parameters_schema, given);
}

std::shared_ptr<PluginBase> PluginRegistry::create_base(const std::string& name,
                                                        const nlohmann::json& parameters) const {
  const auto it = std::find_if(plugins_.begin(), plugins_.end(),
                               [&](const PluginInfo& info) { return info.name == name; });
  if (it == plugins_.end()) throw PluginError("unknown plugin \"" + name + "\"");
  // Validated and completed here too, so no factory ever sees parameters its schema refuses.
  const nlohmann::json resolved_parameters =
      resolve_parameters(it->kind, name, parameters, "plugin " + name, "");
  std::shared_ptr<Library> library = libraries_[static_cast<size_t>(it - plugins_.begin())];
  auto* create = &library->library.get<PluginCreateFunction>(kCreateSymbol);
  char error[1024] = {0};
  const std::string text = resolved_parameters.dump();
  PluginBase* object = create(text.c_str(), error, sizeof(error));
  if (object == nullptr) {
    throw PluginError("plugin \"" + name + "\" (" + it->library.string() +
                      ") could not be created: " + (error[0] ? error : "no reason given"));
  }
  return std::shared_ptr<PluginBase>(object, [library](PluginBase* p) { delete p; });
}

}  // namespace morphodev
