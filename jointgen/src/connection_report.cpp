#include "jointgen/connection_report.hpp"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace jointgen {
namespace {

std::string csv_field(const std::string& text) {  // quoted when it holds a comma, a quote or a line break
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::filesystem::path beside(const std::filesystem::path& out, const char* suffix) {
  return out.parent_path() / (out.stem().string() + suffix);
}

}  // namespace

std::size_t ConnectionReport::count(const std::string& status) const {
  std::size_t n = 0;
  for (const ConnectionRecord& r : records) n += r.status == status;
  return n;
}

std::filesystem::path report_csv_path(const std::filesystem::path& out) { return beside(out, ".connections.csv"); }
std::filesystem::path report_json_path(const std::filesystem::path& out) { return beside(out, ".connections.json"); }
std::filesystem::path joints_folder(const std::filesystem::path& out) { return beside(out, ".joints"); }

void write_report_csv(const ConnectionReport& report, const std::filesystem::path& file) {
  std::ofstream f(file);
  f << "id,type,size,x,y,z,layers,status,detail\n";
  for (const ConnectionRecord& r : report.records) {
    std::string layers;
    for (std::size_t k = 0; k < r.layers.size(); ++k) fmt::format_to(std::back_inserter(layers), "{}{}", k ? ";" : "", r.layers[k]);
    f << fmt::format("{},{},{},{:.6g},{:.6g},{:.6g},{},{},{}\n", r.id, csv_field(r.type), csv_field(r.size), r.at[0], r.at[1], r.at[2], layers,
                     r.status, csv_field(r.detail));
  }
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

void write_report_json(const ConnectionReport& report, const std::filesystem::path& file) {
  nlohmann::ordered_json j;
  j["deck"] = report.deck;
  j["tolerance"] = report.tolerance, j["angle"] = report.angle;
  j["realized"] = report.count("realized"), j["failed"] = report.count("failed"), j["unsupported"] = report.count("unsupported");
  j["connections"] = nlohmann::ordered_json::array();
  for (const ConnectionRecord& r : report.records) {
    nlohmann::ordered_json c;
    c["id"] = r.id, c["type"] = r.type, c["size"] = r.size, c["at"] = r.at, c["layers"] = r.layers;
    c["status"] = r.status, c["detail"] = r.detail, c["source"] = r.source, c["label"] = r.label;
    if (r.status == "realized") {
      c["include"] = r.include, c["axis"] = r.axis;
      if (!r.mesh.empty()) c["mesh"] = r.mesh;
      c["nodes"] = {r.first_node, r.last_node}, c["elements"] = {r.first_element, r.last_element};
    }
    j["connections"].push_back(std::move(c));
  }
  std::ofstream f(file);
  f << j.dump(1) << '\n';
  if (!f) throw std::runtime_error("cannot write " + file.string());
}

ConnectionReport read_report_json(const std::filesystem::path& file) {
  std::ifstream f(file);
  if (!f) throw std::runtime_error(file.string() + ": cannot open (is it beside a deck jointgen wrote?)");
  ConnectionReport report;
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    report.deck = j.at("deck").get<std::string>();
    report.tolerance = j.value("tolerance", 5.0), report.angle = j.value("angle", 15.0);
    for (const auto& c : j.at("connections")) {
      ConnectionRecord r;
      r.id = c.at("id").get<std::int64_t>(), r.type = c.at("type").get<std::string>(), r.size = c.at("size").get<std::string>();
      r.at = c.at("at").get<std::array<double, 3>>(), r.layers = c.at("layers").get<std::vector<std::int64_t>>();
      r.status = c.at("status").get<std::string>(), r.detail = c.at("detail").get<std::string>();
      r.source = c.value("source", ""), r.label = c.value("label", "");
      if (r.status == "realized") {
        r.include = c.at("include").get<std::string>(), r.axis = c.at("axis").get<std::array<double, 3>>();
        r.mesh = c.value("mesh", "");
        const auto nodes = c.at("nodes").get<std::array<std::int64_t, 2>>(), elements = c.at("elements").get<std::array<std::int64_t, 2>>();
        r.first_node = nodes[0], r.last_node = nodes[1], r.first_element = elements[0], r.last_element = elements[1];
      }
      report.records.push_back(std::move(r));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not a connection report: " + e.what());
  }
  return report;
}

}  // namespace jointgen
