#include "jointgen/assembly_check.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include <fmt/format.h>

#include "jointgen/assembly.hpp"
#include "jointgen/connection_report.hpp"
#include "jointgen/deck_domains.hpp"
#include "jointgen/flange_search.hpp"
#include "jointgen/shell_surface.hpp"
#include "keyword/reader.hpp"

namespace jointgen {
namespace fs = std::filesystem;
namespace {

std::string read_text(const fs::path& file) {
  std::ifstream f(file);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Ids defined more than once, named.
void duplicates(std::vector<std::int64_t> ids, const char* what, std::vector<std::string>& problems) {
  std::sort(ids.begin(), ids.end());
  for (std::size_t k = 1; k < ids.size(); ++k)
    if (ids[k] == ids[k - 1] && (k < 2 || ids[k - 2] != ids[k])) problems.push_back(std::string(what) + " " + std::to_string(ids[k]) + " is defined twice");
}

}  // namespace

CheckResult check_assembly(const fs::path& out, const database::JointDatabase& joints) {
  CheckResult result;
  ConnectionReport report;
  try {
    report = read_report_json(report_json_path(out));
  } catch (const std::runtime_error& e) {
    result.input_errors.push_back(e.what());
    return result;
  }
  if (read_text(out) != master_deck(report))
    result.problems.push_back(out.string() + ": not the master deck its report describes (edited since jointgen wrote it?)");
  const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  bool missing = false;
  for (const ConnectionRecord& r : report.records)
    if (r.status == "realized" && read_text(folder / r.include).empty()) {
      result.problems.push_back(r.type + " " + r.size + " " + std::to_string(r.id) + ": its file " + (folder / r.include).string() + " is missing or empty");
      missing = true;
    }
  if (missing) return result;  // the deck cannot be read without them
  keyword::Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck(out, diagnostics);
  for (const auto& d : diagnostics.all())
    if (d.severity == keyword::Severity::error) result.input_errors.push_back(keyword::to_string(d));
  if (!result.input_errors.empty()) return result;
  duplicates(deck.mesh().nodes.id, "node", result.problems);
  const std::vector<DomainInDeck> placed = domains_in_deck(deck);
  for (std::size_t a = 0; a < placed.size(); ++a)
    for (std::size_t b = a + 1; b < placed.size(); ++b) {
      const Point& p = placed[a].centre;
      const Point& q = placed[b].centre;
      const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (d < placed[a].radius + placed[b].radius)
        result.problems.push_back("meso domains " + std::to_string(placed[a].id) + " and " + std::to_string(placed[b].id) + " overlap (" +
                                  fmt::format("{:.3g}", d) + " mm apart, their joints reach " +
                                  fmt::format("{:.3g} and {:.3g}", placed[a].radius, placed[b].radius) + " mm)");
    }
  std::vector<std::int64_t> elements = deck.mesh().shells.id;
  elements.insert(elements.end(), deck.mesh().solids.id.begin(), deck.mesh().solids.id.end());
  duplicates(std::move(elements), "element", result.problems);
  // The flange search over the shells as they stand now: OUT's are the user's deck's (the joints
  // add solids only), read with it above.
  std::vector<std::string> ignored;
  const FlangeSearch search(shell_surface(deck, ignored));
  const std::unordered_set<std::int64_t> node_ids(deck.mesh().nodes.id.begin(), deck.mesh().nodes.id.end());
  const std::unordered_set<std::int64_t> solid_ids(deck.mesh().solids.id.begin(), deck.mesh().solids.id.end());
  std::vector<std::int64_t> domains;
  for (const keyword::KeywordBlock& b : deck.blocks())
    if (b.known() && b.resolved.schema->name == "TWOSCALE_MESO_DOMAIN")
      for (const keyword::CardRecord& c : b.cards) domains.push_back(c.integer("did"));
  for (const ConnectionRecord& r : report.records) {
    if (r.status != "realized") continue;
    ++result.joints_checked;
    const std::string name = r.type + " " + r.size + " " + std::to_string(r.id);
    const fs::path file = folder / r.include;
    if (std::find(domains.begin(), domains.end(), r.id) == domains.end())
      result.problems.push_back(name + ": no *TWOSCALE_MESO_DOMAIN " + std::to_string(r.id) + " in " + file.string());
    for (std::int64_t id : {r.first_node, r.last_node})
      if (!node_ids.count(id)) result.problems.push_back(name + ": node " + std::to_string(id) + " of its recorded range is not in the deck");
    for (std::int64_t id : {r.first_element, r.last_element})
      if (!solid_ids.count(id)) result.problems.push_back(name + ": solid " + std::to_string(id) + " of its recorded range is not in the deck");
    const auto family = database::family_from_string(r.type);
    const database::JointEntry* entry = family ? joints.find(*family, r.size) : nullptr;
    if (!entry) {
      result.problems.push_back(name + ": no longer in the joint database");
      continue;
    }
    FlangeQuery query;
    query.at = r.at, query.normal = r.axis, query.tolerance = report.tolerance, query.angle = report.angle, query.parts = r.layers, query.patch_radius = entry->patch.solid_radius, query.layers = 2;
    const FlangeResult now = search.find(query);
    std::vector<std::int64_t> layers;
    for (const FlangeLayer& l : now.layers) layers.push_back(l.part);
    if (!now.error.empty()) result.problems.push_back(name + ": the flange search now says: " + now.error);
    else if (layers != r.layers) result.problems.push_back(name + ": the sheets at its point are no longer those it joins");
  }
  return result;
}

}  // namespace jointgen
