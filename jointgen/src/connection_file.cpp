#include "jointgen/connection_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <utility>

#include "xmcf_constraints.hpp"
#include "xmcf_schema.hpp"
#include "xmcf_tree.hpp"
#include "xmcf_values.hpp"

namespace jointgen {

namespace {

using database::JointFamily;

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string trim(std::string_view s) {
  return std::string(xmcf::collapse(s));
}

// A length as the database names sizes: "6", "5.5" (no trailing zeros; rounded to 1e-6 mm so
// that a converted unit does not show its rounding).
std::string format_length(double mm) {
  const double rounded = std::round(mm * 1e6) / 1e6;
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, rounded);
  return std::string(buffer, result.ptr);
}

std::string at_line(const std::string& file, long line) {
  return file + ":" + std::to_string(line);
}

std::optional<Point> unit(const Point& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 0.0) || !std::isfinite(n)) return std::nullopt;
  return Point{v[0] / n, v[1] / n, v[2] / n};
}

// --- xMCF ---------------------------------------------------------------------------------

// mm per the file's length unit (the schema's units/@length, default mm).
double length_scale(const xmlNode* root) {
  const xmlNode* units = xmcf::child(root, "units");
  const std::string length = units != nullptr ? xmcf::attribute(units, "length").value_or("mm") : "mm";
  if (length == "m") return 1000.0;
  if (length == "in") return 25.4;
  if (length == "ft") return 304.8;
  return 1.0;
}

// The group's shell parts: the pids of its connected_to entries (an assembly's all of them).
// An entry named otherwise (label, pname) cannot be matched to the deck: then no restriction.
std::vector<std::int64_t> group_parts(const xmlNode* group) {
  std::vector<std::int64_t> parts;
  std::vector<const xmlNode*> named = xmcf::select(group, "connected_to/part");
  for (const xmlNode* p : xmcf::select(group, "connected_to/assy/part")) named.push_back(p);
  for (const xmlNode* p : named) {
    const std::optional<std::string> pid = xmcf::attribute(p, "pid");
    const std::optional<long long> id = pid ? xmcf::parse_integer(*pid) : std::nullopt;
    if (!id) return {};
    if (std::find(parts.begin(), parts.end(), *id) == parts.end()) parts.push_back(*id);
  }
  return parts;
}

std::optional<Point> direction(const xmlNode* type) {
  const xmlNode* n = type != nullptr ? xmcf::child(type, "normal_direction") : nullptr;
  if (n == nullptr) return std::nullopt;
  Point v{};
  for (int k = 0; k < 3; ++k) {
    const std::optional<std::string> s = xmcf::attribute(n, std::string_view("xyz").substr(k, 1));
    const std::optional<double> c = s ? xmcf::parse_float(*s) : std::nullopt;
    if (!c) return std::nullopt;
    v[k] = *c;
  }
  return unit(v);
}

// The element that says what a connection is (the one child that is not its location or data).
const xmlNode* kind_element(const xmlNode* connection) {
  static constexpr std::string_view data[] = {
      "loc", "loc_list", "face_list", "appdata", "femdata", "contact_list", "custom_attributes_list", "stacking"};
  for (const xmlNode* c : xmcf::elements(connection))
    if (std::find(std::begin(data), std::end(data), xmcf::name(c)) == std::end(data)) return c;
  return nullptr;
}

// What kind of a kind (a rivet's blind, a seam weld's corner_weld, a sequence's spotweld), if said.
const xmlNode* subkind(const xmlNode* kind) {
  static constexpr std::string_view not_kinds[] = {"normal_direction", "tangential_direction", "washer", "region"};
  for (const xmlNode* c : xmcf::elements(kind))
    if (std::find(std::begin(not_kinds), std::end(not_kinds), xmcf::name(c)) == std::end(not_kinds)) return c;
  return nullptr;
}

std::string human(std::string_view element) {
  static const std::map<std::string_view, std::string_view> names{
      {"heat_stake", "heat stake"},       {"rotation_joint", "rotation joint"},
      {"seamweld", "seam weld"},          {"adhesive_line", "adhesive line"},
      {"adhesive_face", "adhesive face"}, {"sequence_connection_0d", "connection sequence"}};
  const auto it = names.find(element);
  return std::string(it != names.end() ? it->second : element);
}

std::string connection_label(const xmlNode* c) {
  const std::string label = xmcf::attribute(c, "label").value_or("");
  if (!label.empty()) return label;
  const std::optional<std::string> ident = xmcf::attribute(c, "ident");
  return ident ? "ident " + trim(*ident) : "";
}

struct XmcfMapper {
  std::string file;
  double scale = 1.0;
  ConnectionFile& out;

  void unsupported(const xmlNode* c, const xmlNode* kind, std::string detail, std::optional<Point> at = std::nullopt) {
    const std::string label = connection_label(c);
    if (!label.empty()) detail = "'" + label + "' " + detail;
    out.unsupported.push_back(
        {at_line(file, xmcf::line(c)), kind != nullptr ? human(xmcf::name(kind)) : "2-D connection", detail, at});
  }

  void zero_d(const xmlNode* c, const std::vector<std::int64_t>& parts) {
    const xmlNode* kind = kind_element(c);
    const xmlNode* loc = xmcf::child(c, "loc");
    if (kind == nullptr || loc == nullptr) return;  // refused by check_structure already
    const std::optional<Point> p = xmcf::parse_point(xmcf::text(loc));
    if (!p) return;
    const Point at{(*p)[0] * scale, (*p)[1] * scale, (*p)[2] * scale};
    const std::string where = format_length(at[0]) + " " + format_length(at[1]) + " " + format_length(at[2]);
    Connection joint;
    const std::string_view type = xmcf::name(kind);
    const xmlNode* fastener = nullptr;  // a threaded connection's bolt or screw
    if (type == "threaded_connection")
      fastener = xmcf::child(kind, "bolt") != nullptr ? xmcf::child(kind, "bolt") : xmcf::child(kind, "screw");
    const std::optional<double> diameter = xmcf::parse_float(xmcf::attribute(kind, "diameter").value_or(""));
    const bool sized = diameter && *diameter > 0.0 && std::isfinite(*diameter);
    if (type == "spotweld") {
      joint.family = JointFamily::weld;
      if (sized) joint.size = format_length(*diameter * scale);
    } else if (fastener != nullptr) {
      joint.family = xmcf::name(fastener) == "bolt" ? JointFamily::bolt : JointFamily::screw;
      if (sized) joint.size = std::string("M").append(format_length(*diameter * scale));
    } else {
      const xmlNode* sub = subkind(kind);
      std::string detail;
      if (sub != nullptr) detail.append("(").append(xmcf::name(sub)).append(") ");
      return unsupported(c, kind, detail.append("at ").append(where).append(" mm"), at);
    }
    if (!std::isfinite(at[0]) || !std::isfinite(at[1]) || !std::isfinite(at[2])) {
      out.errors.push_back(at_line(file, xmcf::line(loc)) + ": error: loc: the location must be finite (" +
                           trim(xmcf::text(loc)) + ")");
      return;
    }
    const std::optional<std::string> ident = xmcf::attribute(c, "ident");
    joint.id = ident ? xmcf::parse_integer(*ident).value_or(0) : 0;
    joint.at = at;
    joint.normal = direction(kind);
    joint.parts = parts;
    joint.source = at_line(file, xmcf::line(c));
    joint.label = connection_label(c);
    out.connections.push_back(std::move(joint));
  }

  void other(const xmlNode* c) {
    const xmlNode* kind = kind_element(c);
    const xmlNode* sub = kind != nullptr ? subkind(kind) : nullptr;
    std::string detail;
    if (sub != nullptr) detail.append("(").append(xmcf::name(sub)).append(") ");
    if (xmcf::name(c) == "connection_1d") {
      const std::size_t points = xmcf::select(c, "loc_list/loc").size();
      detail += std::to_string(points) + " point" + (points == 1 ? "" : "s");
    } else {
      const std::size_t faces = xmcf::select(c, "face_list/face").size();
      detail += std::to_string(faces) + " face" + (faces == 1 ? "" : "s");
    }
    unsupported(c, kind, detail);
  }

  void document(const xmlNode* root) {
    scale = length_scale(root);
    for (const xmlNode* group : xmcf::elements(root, "connection_group")) {
      const std::vector<std::int64_t> parts = group_parts(group);
      for (const xmlNode* c : xmcf::select(group, "connection_list/*")) {
        if (xmcf::name(c) == "connection_0d")
          zero_d(c, parts);
        else
          other(c);
      }
    }
  }
};

// --- CSV ----------------------------------------------------------------------------------

std::vector<std::string> split(std::string_view line, char separator) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(separator, start);
    fields.push_back(trim(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

std::optional<double> number(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> whole(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<JointFamily> csv_family(std::string_view type) {
  const std::string t = lower(type);
  if (t == "bolt") return JointFamily::bolt;
  if (t == "screw") return JointFamily::screw;
  if (t == "weld" || t == "spotweld" || t == "spot_weld") return JointFamily::weld;
  return std::nullopt;
}

// The database's name of a size: M<d> for a fastener (a bare number means M<d>), the nugget
// diameter for a weld; "" stays "" (not given). nullopt: not a size of that family.
std::optional<std::string> csv_size(JointFamily family, std::string_view text) {
  if (text.empty()) return std::string();
  const bool metric = text.front() == 'M' || text.front() == 'm';
  if (metric && family == JointFamily::weld) return std::nullopt;
  const std::optional<double> d = number(metric ? text.substr(1) : text);
  if (!d || !(*d > 0.0)) return std::nullopt;
  return (family == JointFamily::weld ? "" : "M") + format_length(*d);
}

class CsvReader {
 public:
  CsvReader(std::string file, ConnectionFile& out) : file_(std::move(file)), out_(out) {}

  void row(long line, const std::vector<std::string>& f) {
    const std::size_t before = out_.errors.size();
    if (f.size() < 6)
      return error(line, "columns", std::to_string(f.size()) + " given; a row is id,type,size,x,y,z[,parts...]");
    Connection c;
    if (!f[0].empty()) {
      const std::optional<std::int64_t> id = whole(f[0]);
      if (!id || *id < 0)
        error(line, "id", "'" + f[0] + "' is not a joint id (an integer > 0; 0 or empty: assigned)");
      else if (*id > 0) {
        const auto [it, fresh] = ids_.emplace(*id, line);
        if (!fresh)
          error(line, "id", std::to_string(*id) + " is used on line " + std::to_string(it->second) + " already");
        c.id = *id;
      }
    }
    const std::optional<JointFamily> family = csv_family(f[1]);
    if (!family)
      error(line, "type", "'" + f[1] + "' is not bolt, screw or weld (spotweld, spot_weld)");
    else {
      c.family = *family;
      const std::optional<std::string> size = csv_size(*family, f[2]);
      if (!size)
        error(line, "size",
              "'" + f[2] + "' is not a " + std::string(database::to_string(*family)) +
                  (*family == JointFamily::weld ? " size (the nugget diameter in mm, e.g. 6)" : " size (e.g. M6)"));
      else
        c.size = *size;
    }
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> v = number(f[3 + k]);
      if (!v)
        error(line, std::string(1, "xyz"[k]), "'" + f[3 + k] + "' is not a number");
      else
        c.at[k] = *v;
    }
    for (std::size_t k = 6; k < f.size(); ++k)
      for (const std::string& semi : split(f[k], ';'))
        for (const std::string& token : split(semi, ' ')) {
          if (token.empty()) continue;
          const std::optional<std::int64_t> pid = whole(token);
          if (!pid || *pid <= 0)
            error(line, "parts", "'" + token + "' in column " + std::to_string(k + 1) + " is not a part id");
          else if (std::find(c.parts.begin(), c.parts.end(), *pid) == c.parts.end())
            c.parts.push_back(*pid);
        }
    if (out_.errors.size() != before) return;
    c.source = at_line(file_, line);
    out_.connections.push_back(std::move(c));
  }

  void error(long line, std::string_view column, const std::string& what) {
    out_.errors.push_back(at_line(file_, line) + ": error: " + std::string(column) + ": " + what);
  }

 private:
  std::string file_;
  ConnectionFile& out_;
  std::map<std::int64_t, long> ids_;  // id -> line
};

}  // namespace

ConnectionFile read_xmcf(const std::filesystem::path& file) {
  ConnectionFile out;
  const std::string where = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    out.errors.push_back(where + ": error: cannot read the file (not found or not a regular file)");
    return out;
  }
  std::string problem;
  long problem_line = 1;
  const xmcf::Document doc = xmcf::parse_file(where, problem, problem_line);
  if (doc == nullptr) {
    out.errors.push_back(at_line(where, problem_line) + ": error: xml: " + problem);
    return out;
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr) {
    out.errors.push_back(where + ":1: error: xmcf: the document has no root element");
    return out;
  }
  xmcf::Diagnostics d{where, {}};
  xmcf::check_structure(root, d);
  xmcf::check_constraints(root, d);
  out.errors = std::move(d.errors);
  if (!out.errors.empty()) return out;
  XmcfMapper{where, 1.0, out}.document(root);
  if (!out.errors.empty()) out.connections.clear(), out.unsupported.clear();  // refused as a whole
  return out;
}

ConnectionFile read_connection_csv(const std::filesystem::path& file) {
  ConnectionFile out;
  const std::string where = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    out.errors.push_back(where + ": error: cannot read the file");
    return out;
  }
  CsvReader reader(where, out);
  std::string text;
  long line = 0;
  bool first = true;
  while (std::getline(in, text)) {
    ++line;
    if (line == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // a UTF-8 byte order mark
    if (const std::size_t hash = text.find('#'); hash != std::string::npos) text.erase(hash);
    const std::string row = trim(text);
    if (row.empty()) continue;
    const std::vector<std::string> fields = split(row, ',');
    if (std::exchange(first, false) && lower(fields[0]).rfind("id", 0) == 0) continue;  // the header
    reader.row(line, fields);
  }
  if (!out.errors.empty()) out.connections.clear();  // refused as a whole
  return out;
}

ConnectionFile read_connections(const std::filesystem::path& file) {
  const std::string extension = lower(file.extension().string());
  if (extension == ".xml" || extension == ".xmcf") return read_xmcf(file);
  if (extension == ".csv") return read_connection_csv(file);
  ConnectionFile out;
  out.errors.push_back(file.string() + ": error: '" + file.extension().string() +
                       "' is not a connection file's extension (.xml or .xmcf: xMCF; .csv: CSV)");
  return out;
}

}  // namespace jointgen
