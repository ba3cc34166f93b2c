#include "batch/study_manifest.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

namespace batch {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json case_json(const CaseDefinition& c) {
  json joints = json::object(), parameters = json::object();
  for (const auto& [id, entry] : c.joints) joints[std::to_string(id)] = entry.family + "-" + entry.size;
  for (const auto& [name, value] : c.parameters) std::visit([&](const auto& v) { parameters[name] = v; }, value.value);
  return {{"name", c.name}, {"resolution", c.resolution}, {"end_time", optional_number(c.end_time)},
          {"speed", optional_number(c.speed)}, {"joints", joints}, {"parameters", parameters}};
}

std::optional<double> number_or_none(const json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<double>();
}

}  // namespace

std::string case_definition_text(const CaseDefinition& c) { return case_json(c).dump(); }

fs::path manifest_path(const fs::path& folder) { return folder / "cases.json"; }

std::string write_manifest(const Study& study, const fs::path& folder) {
  json names = json::object(), cases = json::array();
  for (const auto& [id, name] : study.joint_names) names[std::to_string(id)] = name;
  for (const CaseDefinition& c : study.cases) cases.push_back(case_json(c));
  const json j = {{"schema", 1},
                  {"cases_file", study.cases_file.string()},
                  {"deck", study.deck.string()},
                  {"connections", study.connections.string()},
                  {"database", study.database.string()},
                  {"crush_set", study.crush_set ? json(*study.crush_set) : json(nullptr)},
                  {"crush_direction", std::string(1, axis_letter(study.crush_direction))},
                  {"joint_names", names},
                  {"cases", cases}};
  const fs::path file = manifest_path(folder), temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << j.dump(2) << '\n';
    if (!out) return "cannot write " + temporary.string();
  }
  std::error_code ec;
  fs::rename(temporary, file, ec);
  return ec ? "cannot rename " + temporary.string() + ": " + ec.message() : "";
}

std::string read_manifest(const fs::path& folder, Study& study) {
  const fs::path file = manifest_path(folder);
  std::ifstream in(file, std::ios::binary);
  if (!in) return file.string() + ": cannot read it (is " + folder.string() + " a batch's output folder?)";
  try {
    const json j = json::parse(in);
    if (j.at("schema").get<int>() != 1) return file.string() + ": schema must be 1";
    study = Study{};
    study.cases_file = j.at("cases_file").get<std::string>();
    study.deck = j.at("deck").get<std::string>();
    study.connections = j.at("connections").get<std::string>();
    study.database = j.at("database").get<std::string>();
    if (!j.at("crush_set").is_null()) study.crush_set = j.at("crush_set").get<std::int64_t>();
    const std::string axis = j.at("crush_direction").get<std::string>();
    study.crush_direction = axis == "x" ? Axis::x : axis == "y" ? Axis::y : Axis::z;
    for (const auto& [id, name] : j.at("joint_names").items()) study.joint_names[std::stoll(id)] = name.get<std::string>();
    for (const json& c : j.at("cases")) {
      CaseDefinition d;
      d.name = c.at("name").get<std::string>();
      d.resolution = c.at("resolution").get<std::string>();
      d.end_time = number_or_none(c, "end_time");
      d.speed = number_or_none(c, "speed");
      for (const auto& [id, entry] : c.at("joints").items()) {
        const std::string e = entry.get<std::string>();
        d.joints[std::stoll(id)] = {e.substr(0, e.find('-')), e.substr(e.find('-') + 1), 0};
      }
      for (const auto& [name, value] : c.at("parameters").items()) {
        if (value.is_number_integer()) d.parameters[name] = {value.get<std::int64_t>(), 0};
        else if (value.is_number()) d.parameters[name] = {value.get<double>(), 0};
        else d.parameters[name] = {value.get<std::string>(), 0};
      }
      study.cases.push_back(std::move(d));
    }
  } catch (const std::exception& e) {
    return file.string() + ": " + e.what();
  }
  return "";
}

}  // namespace batch
