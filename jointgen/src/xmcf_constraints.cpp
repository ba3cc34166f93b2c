#include "xmcf_constraints.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "xmcf_values.hpp"

namespace jointgen::xmcf {

namespace {

using Key = std::optional<std::string> (*)(std::string_view);

std::optional<std::string> integer_key(std::string_view s) {
  return canonical_integer(s);
}
std::optional<std::string> string_key(std::string_view s) {
  return std::string(s);
}
std::optional<std::string> float_key(std::string_view s) {
  const std::optional<double> v = parse_float(s);
  if (!v) return std::nullopt;
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, *v);
  return std::string(buffer, result.ptr);
}

bool has(const xmlNode* n, std::string_view attr) {
  return attribute(n, attr).has_value();
}
std::optional<double> real(const xmlNode* n, std::string_view attr) {
  const std::optional<std::string> v = attribute(n, attr);
  return v ? parse_float(*v) : std::nullopt;
}
std::optional<std::string> index(const xmlNode* n, std::string_view attr) {
  const std::optional<std::string> v = attribute(n, attr);
  return v ? canonical_integer(*v) : std::nullopt;
}
std::string str(std::string_view s) {
  return std::string(s);
}

// Reports every element of `nodes` whose `attr` (compared by `key`) an earlier one has.
void unique(const std::vector<const xmlNode*>& nodes, std::string_view attr, Key key, Diagnostics& d) {
  std::map<std::string, long> seen;
  for (const xmlNode* n : nodes) {
    const std::optional<std::string> raw = attribute(n, attr);
    const std::optional<std::string> k = raw ? key(*raw) : std::nullopt;
    if (!k) continue;
    const auto [it, fresh] = seen.emplace(*k, line(n));
    if (!fresh)
      d.error(n, str(attr) + "='" + *raw + "' is not unique (also on line " + std::to_string(it->second) + ")");
  }
}

// "a > b" etc. when both attributes are given and parse; nothing otherwise (as the schema's `if exists`).
void require_less(const xmlNode* n, std::string_view smaller, std::string_view larger, Diagnostics& d) {
  const std::optional<double> a = real(n, smaller), b = real(n, larger);
  if (a && b && !(*a < *b)) d.error(n, str(larger) + " must be greater than " + str(smaller));
}

void exclusive(const xmlNode* n, std::string_view a, std::string_view b, Diagnostics& d) {
  if (has(n, a) && has(n, b)) d.error(n, str(a) + " and " + str(b) + " exclude each other");
}

// --- assertions on single elements ---------------------------------------------------------

void part_named(const xmlNode* n, Diagnostics& d) {
  if (!has(n, "label") && !has(n, "pid") && !has(n, "pname")) d.error(n, "needs a label, pid or pname");
  if (has(n, "instance") && !has(n, "label")) d.error(n, "an instance needs a label");
}

void coefficients(const xmlNode* n, Diagnostics& d) {
  if (!has(n, "static_friction") && !has(n, "kinetic_friction"))
    d.error(n, "needs static_friction or kinetic_friction");
}

// Each pair of partners once (in either order), and never a part with itself.
void contact_list(const xmlNode* n, Diagnostics& d) {
  std::map<std::pair<std::string, std::string>, long> seen;
  for (const xmlNode* contact : elements(n, "contact")) {
    const std::vector<const xmlNode*> partners = elements(contact, "partner");
    if (partners.size() != 2) continue;
    const std::string a = index(partners[0], "part_index").value_or(""),
                      b = index(partners[1], "part_index").value_or("");
    if (a == b) d.error(contact, "both partners are part index " + (a.empty() ? "(none)" : a));
    const auto [it, fresh] = seen.emplace(std::minmax(a, b), line(contact));
    if (!fresh && a != b)
      d.error(contact,
              "partners " + a + " and " + b + " are in contact already (line " + std::to_string(it->second) + ")");
  }
}

void stacking(const xmlNode* n, Diagnostics& d) {
  const bool levels = child(n, "level") != nullptr, count = has(n, "nr_levels");
  if (levels && count) d.error(n, "<level> and nr_levels exclude each other");
  if (!levels && !count) d.error(n, "needs <level> elements or nr_levels");
  unique(elements(n, "level"), "order", integer_key, d);
}

void rivet(const xmlNode* n, Diagnostics& d) {
  const std::optional<double> head = real(n, "head_height"), sink = real(n, "sink_size");
  if ((head || sink) && !(head.value_or(0.0) + sink.value_or(0.0) > 0.0))
    d.error(n, "head_height + sink_size must be > 0");
}

void grip(const xmlNode* n, Diagnostics& d) {
  const std::optional<double> min = real(n, "min_grip"), max = real(n, "max_grip");
  if (min && max && !(*max >= *min)) d.error(n, "max_grip must not be below min_grip");
}

void threaded_connection(const xmlNode* n, Diagnostics& d) {
  const std::optional<double> length = real(n, "length"), thread = real(n, "thread_length");
  if (length && thread && *length < *thread) d.error(n, "thread_length must not exceed length");
}

void washer(const xmlNode* n, Diagnostics& d) {
  const std::optional<std::string> attached = attribute(n, "attached");
  if (attached && parse_boolean(*attached).value_or(false) && has(n, "part_code"))
    d.error(n, "an attached washer has no part_code");
}

void nut(const xmlNode* n, Diagnostics& d) {
  exclusive(n, "fixed_to", "clipped_to", d);
}

void bolt(const xmlNode* n, Diagnostics& d) {
  exclusive(n, "fixed_to", "clipped_to", d);
  const xmlNode* nut = child(n, "nut");
  if (nut != nullptr && (has(nut, "fixed_to") || has(nut, "clipped_to")) &&
      (has(n, "fixed_to") || has(n, "clipped_to")))
    d.error(n, "the bolt and its nut cannot both be fixed_to or clipped_to a part");
}

void heat_stake(const xmlNode* n, Diagnostics& d) {
  require_less(n, "diameter", "hole_diameter", d);
  require_less(n, "void_diameter", "diameter", d);
  require_less(n, "hole_diameter", "head_diameter", d);
  require_less(n, "diameter", "head_diameter", d);
}

void clip(const xmlNode* n, Diagnostics& d) {
  for (const auto& [extent, diameter] :
       {std::pair{"hole_length", "hole_diameter"}, std::pair{"pin_width", "pin_diameter"}}) {
    const std::optional<double> e = real(n, extent), dia = real(n, diameter);
    if (e && dia && *e > 0.0 && *dia == 0.0) d.error(n, str(extent) + " > 0 needs " + diameter + " > 0");
  }
}

void regular_segments(const xmlNode* n, Diagnostics& d) {
  exclusive(n, "max_percentage_of_compensation", "max_absolute_compensation", d);
}

void segment(const xmlNode* n, Diagnostics& d) {
  const std::optional<double> from = real(n, "from"), to = real(n, "to");
  if (!from || !to || !(*from < *to)) d.error(n, "needs from < to");
}

void face(const xmlNode* n, Diagnostics& d) {
  std::set<std::string> seen;
  for (std::string_view v : {"v1", "v2", "v3", "v4"}) {
    const std::optional<std::string> k = index(n, v);
    if (k && !seen.insert(*k).second) d.error(n, "its vertices must be distinct (" + str(v) + " repeats " + *k + ")");
  }
}

void connection_1d(const xmlNode* n, Diagnostics& d) {
  const std::vector<const xmlNode*> lists = elements(n, "loc_list");
  if (lists.size() > 1)
    for (const xmlNode* l : lists)
      if (!has(l, "index")) d.error(l, "needs an index when a connection has more than one <loc_list>");
  unique(lists, "index", integer_key, d);
}

void loc_list(const xmlNode* n, Diagnostics& d) {
  if (n->parent != nullptr && is_element(n->parent) && name(n->parent) == "connection_1d")
    unique(elements(n, "loc"), "v", float_key, d);
}

void seam_kind(const xmlNode* n, Diagnostics& d) {
  unique(elements(n, "sheet_parameter"), "index", integer_key, d);
}

// A 2-D connection's vertices (loc v) are a key; its faces refer to them.
void connection_2d(const xmlNode* n, Diagnostics& d) {
  const std::vector<const xmlNode*> locs = select(n, "loc_list/loc");
  unique(locs, "v", integer_key, d);
  std::set<std::string> vertices;
  for (const xmlNode* l : locs)
    if (const std::optional<std::string> k = index(l, "v")) vertices.insert(*k);
  for (const xmlNode* f : select(n, "face_list/face"))
    for (std::string_view v : {"v1", "v2", "v3", "v4"}) {
      const std::optional<std::string> k = index(f, v);
      if (k && !vertices.contains(*k)) d.error(f, str(v) + "=" + *k + " is not a vertex (loc v) of this connection");
    }
}

// Unique (owner, for) where both are given (an xs:unique with two fields).
void custom_attributes_list(const xmlNode* n, Diagnostics& d) {
  std::map<std::pair<std::string, std::string>, long> seen;
  for (const xmlNode* c : elements(n, "custom_attributes")) {
    const std::optional<std::string> owner = attribute(c, "owner"), purpose = attribute(c, "for");
    if (!owner || !purpose) continue;
    const auto [it, fresh] = seen.emplace(std::pair{*owner, *purpose}, line(c));
    if (!fresh)
      d.error(c, "owner '" + *owner + "' for '" + *purpose + "' again (line " + std::to_string(it->second) + ")");
  }
}

void custom_attributes(const xmlNode* n, Diagnostics& d) {
  for (std::string_view kind : {"string", "real", "int", "string_list", "real_list", "int_list"})
    unique(elements(n, kind), "key", string_key, d);
}

void typed_list(const xmlNode* n, Diagnostics& d) {
  unique(elements(n, "value"), "index", integer_key, d);
}

// Hemming region B is not filled; region A's connection is an adhesive (as the schema tests it).
void region(const xmlNode* n, Diagnostics& d) {
  const std::string label = attribute(n, "label").value_or("");
  const xmlNode* line_joint = child(n, "connection_1d");
  const xmlNode* face_joint = child(n, "connection_2d");
  if (label == "B" && (line_joint != nullptr || face_joint != nullptr)) d.error(n, "region B holds no connection");
  if (label == "A" && line_joint != nullptr && child(line_joint, "adhesive_line") == nullptr)
    d.error(n, "region A's connection_1d must be an adhesive_line");
  if (label == "A" && face_joint != nullptr && child(face_joint, "adhesive_face") == nullptr)
    d.error(n, "region A's connection_2d must be an adhesive_face");
}

// --- a connection group's part indices ----------------------------------------------------

// Where the schema's keyrefs to connected_to's indices are (path from the group, attribute).
struct PartReference {
  std::string_view path, attribute;
};
constexpr PartReference part_references[] = {
    {"connection_list/connection_0d/robscan", "base"},
    {"connection_list/connection_0d/threaded_connection/bolt", "clipped_to"},
    {"connection_list/connection_0d/threaded_connection/bolt", "fixed_to"},
    {"connection_list/connection_0d/threaded_connection/bolt/nut", "clipped_to"},
    {"connection_list/connection_0d/threaded_connection/bolt/nut", "fixed_to"},
    {"connection_list/connection_0d/threaded_connection/screw", "base"},
    {"connection_list/connection_0d/threaded_connection/screw/flow_drilled", "pre_machined_hole_index"},
    {"connection_list/connection_0d/clip", "clipped_to"},
    {"connection_list/connection_1d/seamweld/*/sheet_parameter", "index"},
    {"connection_list/connection_1d/seamweld/*", "base"},
    {"connection_list/connection_1d/hemming", "folded_part"},
    {"connection_list/connection_1d/hemming/region", "top_index"},
    {"connection_list/connection_1d/hemming/region", "bottom_index"},
    {"connection_list/connection_2d/adhesive_face", "base"},
    {"connection_list/connection_0d/stacking/level", "part_index"},
    {"connection_list/connection_1d/stacking/level", "part_index"},
    {"connection_list/connection_2d/stacking/level", "part_index"},
    {"contact_list/contact/partner", "part_index"},
    {"connection_list/connection_0d/contact_list/contact/partner", "part_index"},
    {"connection_list/connection_1d/contact_list/contact/partner", "part_index"},
    {"connection_list/connection_2d/contact_list/contact/partner", "part_index"},
};
constexpr std::string_view stacking_paths[] = {"connection_list/connection_0d/stacking",
                                               "connection_list/connection_1d/stacking",
                                               "connection_list/connection_2d/stacking"};

std::string listed(const std::set<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out.empty() ? "none" : out;
}

void connection_group(const xmlNode* group, Diagnostics& d) {
  const std::vector<const xmlNode*> entries = select(group, "connected_to/*");
  unique(entries, "index", integer_key, d);
  std::set<std::string> indices;
  for (const xmlNode* e : entries)
    if (const std::optional<std::string> k = index(e, "index")) indices.insert(*k);
  for (const PartReference& ref : part_references)
    for (const xmlNode* n : select(group, ref.path)) {
      // (a value that is no index at all, 0 or negative, check_structure has reported)
      const std::optional<std::string> k = index(n, ref.attribute);
      if (k && *k != "0" && k->front() != '-' && !indices.contains(*k))
        d.error(n, str(ref.attribute) + "=" + *k + " is not an index in this group's <connected_to> (" +
                       listed(indices) + ")");
    }
  for (std::string_view path : stacking_paths)
    for (const xmlNode* s : select(group, path)) {
      const std::optional<long long> nr =
          attribute(s, "nr_levels") ? parse_integer(*attribute(s, "nr_levels")) : std::nullopt;
      if (nr && *nr > 0 && !(*nr > static_cast<long long>(entries.size())))
        d.error(s, "nr_levels=" + std::to_string(*nr) + " must exceed the " + std::to_string(entries.size()) +
                       " entries of <connected_to>");
      const std::vector<const xmlNode*> levels = elements(s, "level");
      if (levels.empty()) continue;
      std::set<std::string> stacked;
      for (const xmlNode* l : levels)
        if (const std::optional<std::string> k = index(l, "part_index")) stacked.insert(*k);
      for (const std::string& k : indices)
        if (!stacked.contains(k)) d.error(s, "its levels do not include part index " + k + " of <connected_to>");
    }
}

// --- the document as a whole -------------------------------------------------------------

std::string number_text(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, std::round(v * 1e6) / 1e6);
  return std::string(buffer, result.ptr);
}

// An angle within [lo, hi] degrees, converted to the file's angle unit.
void angle_range(const xmlNode* root, std::string_view path, std::string_view attr, double lo, double hi,
                 Diagnostics& d) {
  const xmlNode* units = child(root, "units");
  if (units == nullptr) return;  // the schema tests units/@angle: no units, no test
  const bool radians = attribute(units, "angle").value_or("deg") == "rad";
  const double scale = radians ? std::numbers::pi / 180.0 : 1.0;
  for (const xmlNode* n : select(root, path)) {
    const std::optional<double> v = real(n, attr);
    if (v && (*v < lo * scale || *v > hi * scale))
      d.error(n, str(attr) + "=" + number_text(*v) + " must be from " + number_text(lo * scale) + " to " +
                     number_text(hi * scale) + (radians ? " rad" : " deg"));
  }
}

void document(const xmlNode* root, Diagnostics& d) {
  if (const xmlNode* time = child(root, "time"); time != nullptr && child(root, "date") == nullptr)
    d.error(time, "a time needs a <date>");
  unique(elements(root, "connection_group"), "id", integer_key, d);
  unique(select(root, "connection_group/connection_list/*"), "ident", integer_key, d);
  angle_range(root, "connection_group/connection_list/connection_0d/robscan", "orientation_angle", -180.0, 180.0, d);
  angle_range(root, "connection_group/connection_list/connection_1d/seamweld/*/sheet_parameter", "sheet_angle", 0.0,
              360.0, d);
  const xmlNode* version = child(root, "version");
  if (version != nullptr && collapse(text(version)) != "3.0.0")
    for (const xmlNode* n : select(root, "connection_group/connection_list/connection_0d/rivet/self_piercing"))
      if (has(n, "hardness"))
        d.error(n,
                "hardness belongs to <rivet> since version 3.0.0 (this file is " + str(collapse(text(version))) + ")");
}

using Rule = void (*)(const xmlNode*, Diagnostics&);
struct ElementRule {
  std::string_view element;
  Rule check;
};
constexpr ElementRule element_rules[] = {
    {"connection_group", connection_group},
    {"part", part_named},
    {"coefficients", coefficients},
    {"contact_list", contact_list},
    {"stacking", stacking},
    {"rivet", rivet},
    {"blind", grip},
    {"solid", grip},
    {"threaded_connection", threaded_connection},
    {"washer", washer},
    {"nut", nut},
    {"bolt", bolt},
    {"heat_stake", heat_stake},
    {"clip", clip},
    {"regular_segments", regular_segments},
    {"segment", segment},
    {"face", face},
    {"connection_1d", connection_1d},
    {"loc_list", loc_list},
    {"butt_joint", seam_kind},
    {"corner_weld", seam_kind},
    {"edge_weld", seam_kind},
    {"i_weld", seam_kind},
    {"overlap_weld", seam_kind},
    {"y_joint", seam_kind},
    {"k_joint", seam_kind},
    {"cruciform_joint", seam_kind},
    {"flared_joint", seam_kind},
    {"connection_2d", connection_2d},
    {"custom_attributes_list", custom_attributes_list},
    {"custom_attributes", custom_attributes},
    {"string_list", typed_list},
    {"real_list", typed_list},
    {"int_list", typed_list},
    {"region", region},
};

// Applies the element rules to `n` and everything below it but <appdata>'s free content.
void walk(const xmlNode* n, Diagnostics& d) {
  if (n->ns != nullptr) return;  // not xMCF's (check_structure said so)
  for (const ElementRule& r : element_rules)
    if (r.element == name(n)) r.check(n, d);
  if (name(n) == "appdata") return;
  for (const xmlNode* c : elements(n)) walk(c, d);
}

}  // namespace

void check_constraints(const xmlNode* root, Diagnostics& d) {
  if (name(root) != "xmcf") return;
  document(root, d);
  walk(root, d);
}

}  // namespace jointgen::xmcf
