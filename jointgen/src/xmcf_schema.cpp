#include "xmcf_schema.hpp"

#include <map>
#include <string>

namespace jointgen::xmcf {

namespace {

using Types = std::map<std::string_view, ElementType, std::less<>>;
using V = Value;

Attribute opt(std::string_view name, Value type) {
  return {name, type, false, {}};
}
Attribute req(std::string_view name, Value type) {
  return {name, type, true, {}};
}
Attribute one_of(std::string_view name, std::vector<std::string_view> choices) {
  return {name, Value::choice, false, std::move(choices)};
}

ElementType element(std::vector<Attribute> attributes, std::vector<Particle> children = {}) {
  ElementType e;
  e.attributes = std::move(attributes), e.children = std::move(children);
  return e;
}
ElementType simple(Value text, std::vector<Attribute> attributes = {}) {
  ElementType e;
  e.attributes = std::move(attributes), e.text = text;
  return e;
}
ElementType open_content() {
  ElementType e;
  e.open = true;
  return e;
}

// A child of its own type (the element's name) unless `type` says otherwise.
Particle one(std::string_view element, std::string_view type = {}) {
  return {{{element, type.empty() ? element : type}}, 1, 1};
}
Particle maybe(std::string_view element, std::string_view type = {}) {
  return {{{element, type.empty() ? element : type}}, 0, 1};
}
Particle many(std::string_view element, int min = 0, std::string_view type = {}) {
  return {{{element, type.empty() ? element : type}}, min, unbounded};
}
Particle choice(std::vector<std::string_view> elements, int min, int max) {
  Particle p{{}, min, max};
  for (std::string_view e : elements) p.options.push_back({e, e});
  return p;
}

// The document's head: <xmcf>, <units>, femdata (its <entity> is FATXML's: TYPE and ID).
void head(Types& t) {
  t["xmcf"] = element({}, {maybe("units"), maybe("date"), maybe("time"), one("version"), many("appdata"),
                           many("femdata"), many("connection_group")});
  t["units"] =
      element({one_of("length", {"mm", "m", "in", "ft"}), one_of("angle", {"deg", "rad"}),
               one_of("mass", {"g", "kg", "t", "lb"}), one_of("force", {"kN", "N"}), one_of("time", {"s", "min", "h"}),
               one_of("torque", {"Nm"}), one_of("angular_speed", {"Hz", "kHz", "rpm", "rad/s"})});
  t["date"] = simple(V::date);
  t["time"] = simple(V::time);
  t["version"] = simple(V::non_empty);
  t["appdata"] = open_content();
  ElementType femdata;
  for (std::string_view solver :
       {"PAMCRASH", "LSDYNA", "PERMAS", "ABAQUS", "RADIOSS", "OPTISTRUCT", "NASTRAN", "FEMFAT"})
    femdata.children.push_back(maybe(solver, "femdata_solver"));
  t["femdata"] = femdata;
  t["femdata_solver"] = element({}, {many("entity")});
  t["entity"] = element({}, {maybe("TYPE", "entity_text"), maybe("ID", "entity_text")});
  t["entity_text"] = simple(V::string);
}

// <connection_group> and what it says about its parts and contacts.
void groups(Types& t) {
  t["connection_group"] = element(
      {req("id", V::int32)}, {one("connected_to"), one("connection_list"), maybe("contact_list"), maybe("appdata")});
  t["connected_to"] = element({}, {{{{"part", "connected_part"}, {"assy", "assy"}}, 0, unbounded}});
  const std::vector<Attribute> names{opt("label", V::non_empty), opt("pid", V::positive_integer),
                                     opt("pname", V::non_empty), opt("instance", V::non_empty)};
  t["assy_part"] = element(names);
  t["connected_part"] = element(names);
  t["connected_part"].attributes.push_back(req("index", V::positive_integer));
  t["assy"] = element({req("index", V::positive_integer)}, {many("part", 2, "assy_part")});
  t["contact_list"] = element({}, {many("contact", 1)});
  t["contact"] = element({}, {{{{"partner", "partner"}}, 2, 2}, one("coefficients")});
  t["partner"] = element({opt("part_index", V::positive_integer)});
  t["coefficients"] = element({opt("static_friction", V::non_negative), opt("kinetic_friction", V::non_negative)});
  t["connection_list"] = element({}, {choice({"connection_0d", "connection_1d", "connection_2d"}, 1, unbounded)});
  t["stacking"] = element({opt("nr_levels", V::positive_integer)}, {many("level")});
  t["level"] = element({req("order", V::int32), req("part_index", V::positive_integer)});
}

// <connection_0d> and its types (the schema's connection_0d_type substitution group).
void zero_d(Types& t) {
  const std::vector<std::string_view> spotweld_technologies{"resistance", "laser", "projection", "friction"};
  t["connection_0d"] =
      element({opt("label", V::string), opt("ident", V::positive_integer), opt("quality_control", V::string)},
              {one("loc", "point"), maybe("appdata"), maybe("femdata"), maybe("contact_list"),
               maybe("custom_attributes_list"), maybe("stacking"),
               choice({"spotweld", "robscan", "rivet", "threaded_connection", "gumdrop", "clinch", "heat_stake", "clip",
                       "nail", "rotation_joint"},
                      1, 1)});
  t["point"] = simple(V::point);
  t["direction"] = element({req("x", V::real), req("y", V::real), req("z", V::real)});
  const std::vector<Particle> directions{maybe("normal_direction", "direction"),
                                         maybe("tangential_direction", "direction")};
  t["spotweld"] = element({opt("diameter", V::positive), one_of("technology", spotweld_technologies)}, directions);
  t["robscan"] =
      element({opt("base", V::positive_integer), opt("pattern", V::non_empty), opt("gap", V::non_negative),
               opt("width", V::positive), opt("pattern_width", V::positive), opt("pattern_length", V::positive),
               opt("mirrored", V::boolean), opt("orientation_angle", V::real), opt("filler_material", V::string)},
              directions);
  t["rivet"] = element(
      {opt("hardness", V::positive), opt("shaft_diameter", V::positive), opt("length", V::positive),
       opt("head_diameter", V::positive), opt("head_height", V::non_negative), opt("head_type", V::string),
       opt("sink_size", V::non_negative), opt("strength_property_class", V::string), opt("part_code", V::string)},
      directions);
  t["rivet"].children.push_back(choice({"blind", "self_piercing", "solid", "swop", "clinch_rivet_stud"}, 0, 1));
  t["blind"] = element({opt("min_grip", V::positive), opt("max_grip", V::positive), opt("clearance", V::positive),
                        opt("material", V::string)});
  t["self_piercing"] =
      element({opt("head_label", V::string), opt("shaft_label", V::string), opt("die_label", V::string),
               opt("die_diameter", V::positive), opt("die_depth", V::positive), opt("hardness", V::positive)});
  t["solid"] = element({opt("min_grip", V::positive), opt("max_grip", V::positive), opt("hole_diameter", V::positive),
                        opt("hole_depth", V::positive), opt("shoulder_diameter", V::positive),
                        opt("shoulder_length", V::positive), opt("tennon_diameter", V::positive),
                        opt("tennon_length", V::positive)});
  t["swop"] = element({opt("insert_shape", V::string), opt("insert_height", V::positive),
                       opt("spotweld_diameter", V::positive), one_of("spotweld_technology", spotweld_technologies)});
  t["clinch_rivet_stud"] = element({opt("press_in_force", V::positive)});
  t["threaded_connection"] =
      element({opt("diameter", V::non_negative), opt("length", V::positive), opt("thread_length", V::positive),
               opt("head_diameter", V::positive), opt("head_height", V::non_negative), opt("head_type", V::string),
               opt("sink_size", V::non_negative), opt("pitch", V::positive), opt("lead", V::positive),
               opt("torque", V::positive), opt("angle", V::positive), opt("pretension", V::positive),
               opt("static_friction", V::positive), opt("kinetic_friction", V::positive),
               opt("thread_static_friction", V::positive), opt("thread_kinetic_friction", V::positive),
               opt("strength_property_class", V::string), opt("part_code", V::string)},
              directions);
  t["threaded_connection"].children.push_back(choice({"bolt", "screw"}, 1, 1));
  t["threaded_connection"].children.push_back(maybe("washer"));
  t["washer"] =
      element({req("outer_diameter", V::positive), opt("inner_diameter", V::positive), opt("thickness", V::positive),
               opt("attached", V::boolean), opt("static_friction", V::positive), opt("kinetic_friction", V::positive),
               opt("strength_property_class", V::string), opt("part_code", V::string)});
  t["nut"] =
      element({opt("diameter", V::positive), opt("height", V::positive), opt("torque", V::positive),
               opt("angle", V::positive), opt("static_friction", V::positive), opt("kinetic_friction", V::positive),
               opt("clipped_to", V::positive_integer), opt("fixed_to", V::positive_integer),
               opt("strength_property_class", V::string), opt("part_code", V::string)},
              {maybe("washer")});
  t["bolt"] = element({opt("clipped_to", V::positive_integer), opt("fixed_to", V::positive_integer)}, {maybe("nut")});
  t["screw"] = element({opt("base", V::positive_integer)}, {maybe("flow_drilled")});
  t["flow_drilled"] =
      element({opt("pre_machined_hole_diameter", V::non_negative), opt("pre_machined_hole_index", V::positive_integer),
               opt("pilot_hole_diameter", V::non_negative)});
  t["gumdrop"] =
      element({opt("diameter", V::non_negative), opt("mass", V::non_negative), opt("material", V::string)}, directions);
  t["clinch"] = element({opt("clinch_type", V::string), opt("strength_class", V::string),
                         opt("shear_strength", V::positive), opt("peel_strength", V::positive),
                         opt("button_diameter", V::positive), one_of("die_type", {"round", "rectangular"})},
                        directions);
  t["heat_stake"] =
      element({opt("heat_stake_type", V::string), opt("strength", V::positive), opt("diameter", V::positive),
               opt("head_diameter", V::positive), opt("head_height", V::non_negative),
               opt("void_diameter", V::non_negative), opt("hole_diameter", V::positive)},
              directions);
  t["clip"] = element(
      {opt("clip_type", V::string), opt("attachment_type", V::string), opt("hole_diameter", V::non_negative),
       opt("hole_length", V::non_negative), opt("pin_diameter", V::non_negative), opt("pin_width", V::non_negative),
       opt("pin_length", V::non_negative), opt("strap_length", V::non_negative), opt("clipped_to", V::positive_integer),
       opt("material", V::string), opt("part_code", V::string)},
      directions);
  t["nail"] = element({opt("nail_type", V::string), opt("shaft_diameter", V::positive), opt("length", V::positive),
                       opt("cylinder_length", V::positive), opt("head_diameter", V::positive),
                       opt("head_height", V::positive), opt("shear_strength", V::positive),
                       opt("peel_strength", V::positive), opt("material", V::string), opt("part_code", V::string)},
                      directions);
  t["rotation_joint"] =
      element({opt("diameter", V::positive)}, {maybe("normal_direction", "direction"), choice({"rotav"}, 1, 1)});
  t["rotav"] = element(
      {opt("rotational_speed", V::positive), opt("compression_force", V::positive), opt("hardness", V::positive)});
}

// A seam weld's kind: its weld positions (with the kind's own attributes) and sheet parameters.
void seam_kind(Types& t, std::string_view kind, std::string_view position, std::vector<Attribute> position_attributes,
               std::string_view sheet) {
  t[kind] = element(
      {opt("base", V::positive_integer), one_of("technology", {"resistance", "arc", "laser", "friction", "brazing"})},
      {many("weld_position", 0, position), many("sheet_parameter", 0, sheet)});
  std::vector<Attribute> common{req("u", V::unit_interval), req("x", V::real), req("y", V::real), req("z", V::real),
                                opt("reference", V::boolean)};
  common.insert(common.end(), position_attributes.begin(), position_attributes.end());
  t[position] = element(common, {choice({"segment_list", "regular_segments"}, 0, 1)});
}

// <connection_1d> and its types: seam welds, adhesive lines, hemming, sequences of 0-D connections.
void one_d(Types& t) {
  t["connection_1d"] =
      element({opt("label", V::string), opt("ident", V::positive_integer), opt("quality_control", V::string)},
              {many("loc_list", 1, "loc_list_1d"), maybe("custom_attributes_list"),
               choice({"seamweld", "adhesive_line", "hemming", "sequence_connection_0d"}, 1, 1), maybe("contact_list"),
               maybe("appdata"), maybe("femdata"), maybe("stacking")});
  t["loc_list_1d"] = element({opt("index", V::positive_integer)}, {many("loc", 1, "loc_1d")});
  t["loc_1d"] = simple(V::point, {req("v", V::real)});
  t["seamweld"] = element({}, {choice({"butt_joint", "corner_weld", "edge_weld", "i_weld", "overlap_weld", "y_joint",
                                       "k_joint", "cruciform_joint", "flared_joint"},
                                      0, 1)});
  const Attribute filler = one_of("filler", {"yes", "no"}), shape = one_of("shape", {"straight", "convex", "concave"});
  const std::vector<Attribute> butt{opt("section", V::string), opt("width", V::positive), filler,
                                    opt("filler_material", V::string)};
  const std::vector<Attribute> fillet{opt("section", V::string),
                                      opt("thickness", V::positive),
                                      opt("angle", V::real),
                                      filler,
                                      opt("filler_material", V::string),
                                      shape,
                                      opt("penetration", V::unit_interval)};
  std::vector<Attribute> fillet_based = fillet;
  fillet_based.push_back(opt("base", V::positive_integer));
  seam_kind(t, "butt_joint", "butt_weld_position", butt, "sheet_parameter");
  seam_kind(t, "edge_weld", "butt_weld_position", butt, "sheet_parameter");
  seam_kind(t, "corner_weld", "corner_weld_position", fillet, "sheet_parameter");
  for (std::string_view kind : {"overlap_weld", "y_joint", "k_joint", "cruciform_joint"})
    seam_kind(t, kind, "fillet_weld_position", fillet_based, "sheet_parameter");
  seam_kind(t, "i_weld", "i_weld_position", {opt("width", V::positive), filler, opt("filler_material", V::string)},
            "flat_sheet_parameter");
  seam_kind(t, "flared_joint", "flared_weld_position", {opt("width", V::positive)}, "flat_sheet_parameter");
  t["flat_sheet_parameter"] =
      element({req("index", V::positive_integer), opt("gap", V::non_negative), opt("sheet_thickness", V::positive)});
  t["sheet_parameter"] = t["flat_sheet_parameter"];
  t["sheet_parameter"].attributes.push_back(opt("sheet_angle", V::real));
  t["regular_segments"] =
      element({req("num_segments", V::positive_integer), req("length", V::positive), req("spacing", V::positive),
               opt("first_spacing", V::non_negative), opt("last_spacing", V::non_negative),
               one_of("keep", {"spacing", "length", "density"}), opt("max_percentage_of_compensation", V::percentage),
               opt("max_absolute_compensation", V::non_negative)});
  t["segment_list"] = element({}, {many("segment")});
  t["segment"] = element({opt("from", V::non_negative), opt("to", V::positive)});
  t["adhesive_line"] = element({opt("base", V::positive_integer), opt("width", V::non_negative),
                                opt("thickness", V::non_negative), opt("material", V::string)});
  t["hemming"] = element({opt("folded_width", V::positive), opt("folded_part", V::positive_integer)},
                         {{{{"region", "region"}}, 0, 3}});
  t["region"] = element({{"label", V::choice, true, {"A", "B", "C"}},
                         opt("fill_percentage", V::percentage),
                         opt("top_index", V::positive_integer),
                         opt("bottom_index", V::positive_integer)},
                        {choice({"connection_1d", "connection_2d"}, 0, 1)});
  t["sequence_connection_0d"] = element(
      {req("spacing", V::non_negative), opt("margin", V::non_negative), one_of("priority", {"spacing", "margin"})},
      {choice({"spotweld", "gumdrop"}, 0, 1)});
}

// <connection_2d>: a face mesh, optionally of adhesive.
void two_d(Types& t) {
  t["connection_2d"] =
      element({opt("label", V::string), opt("ident", V::positive_integer), opt("quality_control", V::string)},
              {maybe("adhesive_face"), one("loc_list", "loc_list_2d"), one("face_list"), maybe("appdata"),
               maybe("femdata"), maybe("custom_attributes_list"), maybe("stacking")});
  t["loc_list_2d"] = element({}, {many("loc", 3, "loc_2d")});
  t["loc_2d"] = simple(V::point, {req("v", V::integer)});
  t["adhesive_face"] =
      element({opt("base", V::positive_integer), opt("thickness", V::non_negative), opt("material", V::string)});
  t["face_list"] = element({}, {many("face", 1)});
  t["face"] = element({req("v1", V::integer), req("v2", V::integer), req("v3", V::integer), opt("v4", V::integer)});
}

// <custom_attributes_list>: keyed strings, numbers and lists of them.
void custom(Types& t) {
  t["custom_attributes_list"] = element({}, {many("custom_attributes", 1)});
  t["custom_attributes"] =
      element({req("owner", V::non_empty), opt("for", V::non_empty)},
              {choice({"string", "real", "int", "string_list", "real_list", "int_list"}, 1, unbounded)});
  const Attribute key = req("key", V::non_empty);
  t["string"] = simple(V::string, {key});
  t["real"] = simple(V::empty_or_real, {key});
  t["int"] = simple(V::empty_or_integer, {key});
  t["string_list"] = element({key}, {many("value", 1, "string_value")});
  t["real_list"] = element({key}, {many("value", 1, "real_value")});
  t["int_list"] = element({key}, {many("value", 1, "int_value")});
  const Attribute index = req("index", V::positive_integer);
  t["string_value"] = simple(V::string, {index});
  t["real_value"] = simple(V::real, {index});
  t["int_value"] = simple(V::int32, {index});
}

const Types& types() {
  static const Types table = [] {
    Types t;
    head(t), groups(t), zero_d(t), one_d(t), two_d(t), custom(t);
    return t;
  }();
  return table;
}

constexpr std::string_view xsi_namespace = "http://www.w3.org/2001/XMLSchema-instance";

std::string quoted(std::string_view s) {
  constexpr std::size_t longest = 40;
  std::string out("'");
  return out.append(s.substr(0, longest)).append(s.size() > longest ? "...'" : "'");
}

std::string allowed(const ElementType& type) {
  std::string out;
  for (const Particle& p : type.children)
    for (const Option& o : p.options) out += (out.empty() ? "" : ", ") + std::string(o.element);
  return out.empty() ? "none" : out;
}

void check_attributes(const xmlNode* node, const ElementType& type, Diagnostics& d) {
  for (const xmlAttr* a = node->properties; a != nullptr; a = a->next) {
    const std::string_view attr = reinterpret_cast<const char*>(a->name);
    if (a->ns != nullptr) {
      const bool instance = reinterpret_cast<const char*>(a->ns->href) == xsi_namespace;
      if (!instance)
        d.error(node, "attribute '" + std::string(attr) + "' of another namespace is not allowed");
      else if (attr != "schemaLocation" && attr != "noNamespaceSchemaLocation" && attr != "type" && attr != "nil")
        d.error(node, "xsi:" + std::string(attr) + " is not an XML Schema instance attribute");
      continue;
    }
    const Attribute* rule = nullptr;
    for (const Attribute& r : type.attributes)
      if (r.name == attr) rule = &r;
    if (rule == nullptr) {
      d.error(node, "attribute '" + std::string(attr) + "' is not allowed");
      continue;
    }
    const std::string value = attribute(node, attr).value_or("");
    const std::string problem = check_value(rule->type, value, rule->choices);
    if (!problem.empty()) d.error(node, std::string(attr) + "=" + quoted(value) + ": " + problem);
  }
  for (const Attribute& r : type.attributes)
    if (r.required && !attribute(node, r.name)) d.error(node, "attribute '" + std::string(r.name) + "' is required");
}

void check_element(const xmlNode* node, const ElementType& type, Diagnostics& d);

void check_children(const xmlNode* node, const ElementType& type, Diagnostics& d) {
  std::vector<int> count(type.children.size(), 0);
  bool text_reported = false;
  for (const xmlNode* c = node->children; c != nullptr; c = c->next) {
    if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) {
      const std::string_view content = collapse(c->content != nullptr ? reinterpret_cast<const char*>(c->content) : "");
      if (!content.empty() && !text_reported) d.error(node, "text " + quoted(content) + " is not allowed here");
      text_reported = text_reported || !content.empty();
      continue;
    }
    if (!is_element(c) || type.open) continue;  // open content: any elements, not checked
    if (c->ns != nullptr) {
      d.error(c, "an element of namespace " + quoted(reinterpret_cast<const char*>(c->ns->href)) +
                     " is not allowed in <" + std::string(name(node)) + ">");
      continue;
    }
    std::size_t particle = type.children.size();
    const Option* option = nullptr;
    for (std::size_t p = 0; p < type.children.size() && option == nullptr; ++p)
      for (const Option& o : type.children[p].options)
        if (o.element == name(c)) particle = p, option = &o;
    if (option == nullptr) {
      d.error(c, "not allowed in <" + std::string(name(node)) + "> (allowed: " + allowed(type) + ")");
      continue;
    }
    const Particle& p = type.children[particle];
    if (++count[particle] > p.max && p.max != unbounded) {
      d.error(c, (p.max == 1 ? "more than one" : "more than " + std::to_string(p.max)) + " in <" +
                     std::string(name(node)) + ">");
      continue;
    }
    check_element(c, *element_type(option->type), d);
  }
  for (std::size_t p = 0; p < type.children.size(); ++p) {
    const Particle& rule = type.children[p];
    if (count[p] >= rule.min) continue;
    std::string names;
    for (const Option& o : rule.options) names += (names.empty() ? "<" : ", <") + std::string(o.element) + ">";
    const std::string what = rule.options.size() > 1 ? "one of " + names : names;
    d.error(node, rule.min == 1 ? "needs " + what
                                : "needs at least " + std::to_string(rule.min) + " " + what + " (has " +
                                      std::to_string(count[p]) + ")");
  }
}

void check_element(const xmlNode* node, const ElementType& type, Diagnostics& d) {
  check_attributes(node, type, d);
  if (!type.text) return check_children(node, type, d);
  for (const xmlNode* c : elements(node))
    d.error(c, "not allowed in <" + std::string(name(node)) + ">, which holds text only");
  const std::string value = text(node);
  const std::string problem = check_value(*type.text, value);
  if (!problem.empty()) d.error(node, "text " + quoted(collapse(value)) + ": " + problem);
}

}  // namespace

const ElementType* element_type(std::string_view type) {
  const auto it = types().find(type);
  return it == types().end() ? nullptr : &it->second;
}

void check_structure(const xmlNode* root, Diagnostics& d) {
  if (name(root) != "xmcf" || root->ns != nullptr)
    return d.error(root, "the root element must be <xmcf> (no namespace)");
  check_element(root, *element_type("xmcf"), d);
}

}  // namespace jointgen::xmcf
