#include "batch/study.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include <toml++/toml.h>

namespace batch {
namespace fs = std::filesystem;

std::string InputProblem::to_string() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!field.empty()) s += field + ": ";
  return s + what;
}

std::string Study::joint_name(std::int64_t id) const {
  const auto it = joint_names.find(id);
  return it != joint_names.end() ? it->second : std::to_string(id);
}

char axis_letter(Axis axis) { return axis == Axis::x ? 'x' : axis == Axis::y ? 'y' : 'z'; }

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool is_folder_name(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

// A table key that is a joint id: digits only, > 0.
std::optional<std::int64_t> joint_id(std::string_view key) {
  if (key.empty() || key.size() > 18 || !std::all_of(key.begin(), key.end(), [](unsigned char c) { return std::isdigit(c); }))
    return std::nullopt;
  const std::int64_t id = std::stoll(std::string(key));
  return id > 0 ? std::optional(id) : std::nullopt;
}

int line_of(const toml::source_region& r) { return static_cast<int>(r.begin.line); }

// Reads one CASES file, reporting every problem with its line and the key's path.
class StudyReader {
 public:
  StudyReader(fs::path file, std::vector<InputProblem>& problems) : file_(std::move(file)), problems_(problems) {}

  Study read(const StudyOverrides& overrides) {
    Study study;
    study.cases_file = fs::absolute(file_);
    toml::table root;
    try {
      root = toml::parse_file(file_.string());
    } catch (const toml::parse_error& e) {
      problem(line_of(e.source()), "", std::string(e.description()));
      return study;
    }
    only(root, {"schema", "deck", "connections", "database", "resolution", "end_time", "crush_set", "crush_direction", "speed",
                "joints", "case"},
         "");
    if (root["schema"].value<std::int64_t>() != 1) problem(line(root.get("schema"), 1), "schema", "must be 1 (this reader's schema)");
    const fs::path folder = study.cases_file.parent_path();
    study.deck = existing_file(root, "deck", folder, true);
    study.connections = existing_file(root, "connections", folder, true);
    if (!study.connections.empty()) {
      const std::string extension = lower(study.connections.extension().string());
      if (extension != ".csv" && extension != ".xml" && extension != ".xmcf")
        problem(line(root.get("connections"), 1), "connections", "must be a .csv or an xMCF (.xml, .xmcf) file, as jointgen import reads");
    }
    if (const std::string db = text(root, "database", ""); !db.empty()) {
      study.database = (folder / db).lexically_normal();
      std::error_code ec;
      if (!fs::is_directory(study.database, ec))
        problem(line(root.get("database"), 1), "database", "folder " + study.database.string() + " does not exist");
    }
    const std::string resolution = resolution_of(root, "resolution", "", "medium");  // jointgen's default
    const std::optional<double> end_time = positive(root, "end_time", "");
    const std::optional<double> speed = positive(root, "speed", "");
    if (const toml::node* n = root.get("crush_set")) {
      const std::optional<std::int64_t> set = n->value<std::int64_t>();
      if (!n->is_integer() || !set || *set <= 0) problem(line(n, 1), "crush_set", "must be a node set id (an integer > 0)");
      else study.crush_set = set;
    }
    const std::string direction = text(root, "crush_direction", "z");
    if (direction == "x" || direction == "y" || direction == "z")
      study.crush_direction = direction == "x" ? Axis::x : direction == "y" ? Axis::y : Axis::z;
    else
      problem(line(root.get("crush_direction"), 1), "crush_direction", "must be \"x\", \"y\" or \"z\", not \"" + direction + "\"");
    if (const toml::node* n = root.get("joints")) joint_names(n, study.joint_names);

    const toml::array* cases = root["case"].as_array();
    if (!cases || cases->empty()) {
      problem(line(root.get("case"), 1), "case", "no [[case]] tables: a study needs at least one case");
      return study;
    }
    std::set<std::string> names;
    for (std::size_t k = 0; k < cases->size(); ++k) {
      const std::string at = "case[" + std::to_string(k + 1) + "]";
      const toml::table* t = (*cases)[k].as_table();
      if (!t) {
        problem(line(&(*cases)[k], 1), at, "must be a table ([[case]])");
        continue;
      }
      CaseDefinition c = case_definition(*t, at);
      c.resolution = !overrides.resolution.empty() ? overrides.resolution : resolution_of(*t, "resolution", at + ".", resolution);
      if (overrides.end_time) c.end_time = overrides.end_time;
      else if (!c.end_time) c.end_time = end_time;
      if (!c.speed) c.speed = speed;
      if (!c.name.empty() && !names.insert(c.name).second)
        problem(line(t->get("name"), c.line), at + ".name", "case '" + c.name + "' is named twice");
      study.cases.push_back(std::move(c));
    }
    return study;
  }

 private:
  void problem(int line, const std::string& field, const std::string& what) { problems_.push_back({file_.string(), line, field, what}); }
  static int line(const toml::node* n, int fallback) { return n ? line_of(n->source()) : fallback; }

  // Every key of `t` must be one of `allowed`: a misspelt key would silently take a default.
  void only(const toml::table& t, std::initializer_list<std::string_view> allowed, const std::string& at) {
    for (const auto& [key, node] : t)
      if (std::find(allowed.begin(), allowed.end(), key.str()) == allowed.end()) {
        std::string known;
        for (std::string_view a : allowed) known += (known.empty() ? "" : ", ") + std::string(a);
        problem(line_of(key.source()), at + std::string(key.str()), "unknown key (known: " + known + ")");
      }
  }

  std::string text(const toml::table& t, std::string_view key, const std::string& fallback) {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_string()) {
      problem(line(n, 1), std::string(key), "must be a string");
      return fallback;
    }
    return *n->value<std::string>();
  }

  fs::path existing_file(const toml::table& t, std::string_view key, const fs::path& folder, bool required) {
    const std::string name = text(t, key, "");
    if (name.empty()) {
      if (required) problem(line(t.get(key), 1), std::string(key), t.contains(key) ? "must not be empty" : "missing (required)");
      return {};
    }
    const fs::path p = (folder / name).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) problem(line(t.get(key), 1), std::string(key), "file " + p.string() + " does not exist");
    return p;
  }

  std::string resolution_of(const toml::table& t, std::string_view key, const std::string& at, const std::string& fallback) {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    const std::string r = n->value_or(std::string());
    if (r != "coarse" && r != "medium" && r != "fine") {
      problem(line(n, 1), at + std::string(key), "must be \"coarse\", \"medium\" or \"fine\"");
      return fallback;
    }
    return r;
  }

  std::optional<double> positive(const toml::table& t, std::string_view key, const std::string& at) {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const std::optional<double> v = n->is_number() ? n->value<double>() : std::nullopt;
    if (!v || !(*v > 0.0) || !std::isfinite(*v)) {
      problem(line(n, 1), at + std::string(key), "must be a number > 0");
      return std::nullopt;
    }
    return v;
  }

  void joint_names(const toml::node* n, std::map<std::int64_t, std::string>& names) {
    const toml::table* t = n->as_table();
    if (!t) return problem(line(n, 1), "joints", "must be a table: joint id = \"name\"");
    for (const auto& [key, value] : *t) {
      const std::optional<std::int64_t> id = joint_id(key.str());
      const std::optional<std::string> name = value.value<std::string>();
      if (!id) problem(line_of(key.source()), "joints." + std::string(key.str()), "must be a joint id (an integer > 0)");
      else if (!value.is_string() || !name || name->empty())
        problem(line(&value, 1), "joints." + std::string(key.str()), "must be a name (a non-empty string)");
      else
        names[*id] = *name;
    }
  }

  CaseDefinition case_definition(const toml::table& t, const std::string& at) {
    CaseDefinition c;
    c.line = line_of(t.source());
    only(t, {"name", "joints", "parameters", "resolution", "end_time", "speed"}, at + ".");
    c.name = text(t, "name", "");
    if (!t.contains("name")) problem(c.line, at + ".name", "missing (required)");
    else if (!is_folder_name(c.name))
      problem(line(t.get("name"), c.line), at + ".name", "'" + c.name + "' is not a folder name (letters, digits, _ and - only)");
    c.end_time = positive(t, "end_time", at + ".");
    c.speed = positive(t, "speed", at + ".");
    if (const toml::node* n = t.get("joints")) case_joints(n, at + ".joints", c.joints);
    if (const toml::node* n = t.get("parameters")) case_parameters(n, at + ".parameters", c.parameters);
    return c;
  }

  void case_joints(const toml::node* n, const std::string& at, std::map<std::int64_t, JointEntryName>& joints) {
    const toml::table* t = n->as_table();
    if (!t) return problem(line(n, 1), at, "must be a table: joint id = \"family-size\"");
    for (const auto& [key, value] : *t) {
      const std::string field = at + "." + std::string(key.str());
      const std::optional<std::int64_t> id = joint_id(key.str());
      if (!id) {
        problem(line_of(key.source()), field, "must be a joint id (an integer > 0)");
        continue;
      }
      const std::string entry = value.value_or(std::string());
      const std::size_t dash = entry.find('-');
      const std::string family = lower(entry.substr(0, dash));
      if (!value.is_string() || dash == std::string::npos || dash + 1 == entry.size() ||
          (family != "bolt" && family != "screw" && family != "weld"))
        problem(line(&value, 1), field, "must name a joint database entry as family-size (bolt-M6, screw-M5, weld-6; jointgen database list)");
      else
        joints[*id] = {family, entry.substr(dash + 1), line(&value, 1)};
    }
  }

  void case_parameters(const toml::node* n, const std::string& at, std::map<std::string, ParameterValue>& parameters) {
    const toml::table* t = n->as_table();
    if (!t) return problem(line(n, 1), at, "must be a table: name = value");
    std::set<std::string> seen;  // deck parameter names are case-insensitive
    for (const auto& [key, value] : *t) {
      const std::string name(key.str()), field = at + "." + name;
      const int where = line(&value, 1);
      if (name.empty() || !std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; }))
        problem(where, field, "is not a *PARAMETER name (letters, digits and _)");
      else if (!seen.insert(lower(name)).second)
        problem(where, field, "set twice (parameter names are case-insensitive)");
      else if (value.is_integer())
        parameters[name] = {*value.value<std::int64_t>(), where};
      else if (value.is_floating_point() && std::isfinite(*value.value<double>()))
        parameters[name] = {*value.value<double>(), where};
      else if (value.is_string())
        parameters[name] = {*value.value<std::string>(), where};
      else
        problem(where, field, "must be a number or a string");
    }
  }

  fs::path file_;
  std::vector<InputProblem>& problems_;
};

}  // namespace

Study read_study(const fs::path& cases_file, const StudyOverrides& overrides, std::vector<InputProblem>& problems) {
  return StudyReader(cases_file, problems).read(overrides);
}

}  // namespace batch
