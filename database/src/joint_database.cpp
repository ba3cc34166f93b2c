#include "database/joint_database.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include <toml++/toml.h>

#include "installation/locate.hpp"

#ifndef TWOSCALE_JOINT_DATABASE_BUILD_TREE
#error "TWOSCALE_JOINT_DATABASE_BUILD_TREE (the data files in the source tree) must be defined by the build"
#endif
#ifndef TWOSCALE_JOINT_DATABASE_INSTALLED
#error "TWOSCALE_JOINT_DATABASE_INSTALLED (the data files' folder in the installed data folder) must be defined by the build"
#endif

namespace database {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// Reads one file's entries, reporting what is wrong with its line and field path.
class FileReader {
 public:
  FileReader(std::string file, std::vector<DatabaseProblem>& problems) : file_(std::move(file)), problems_(problems) {}

  void read(std::vector<JointEntry>& entries) {
    toml::table root;
    try {
      root = toml::parse_file(file_);
    } catch (const toml::parse_error& e) {
      problem(static_cast<int>(e.source().begin.line), "", std::string(e.description()));
      return;
    }
    only(root, {"schema", "family", "joint"}, "");
    if (root["schema"].value<std::int64_t>() != 1) problem(line(root["schema"].node(), root), "schema", "must be 1 (this reader's schema)");
    const std::optional<JointFamily> family = family_from_string(root["family"].value_or(std::string()));
    if (!family) {
      problem(line(root["family"].node(), root), "family", "must be \"bolt\", \"screw\" or \"weld\"");
      return;
    }
    const toml::array* joints = root["joint"].as_array();
    if (!joints || joints->empty()) {
      problem(1, "joint", "no [[joint]] entries");
      return;
    }
    std::set<std::string> sizes;
    for (std::size_t k = 0; k < joints->size(); ++k) {
      const toml::table* t = (*joints)[k].as_table();
      const std::string at = "joint[" + std::to_string(k + 1) + "]";
      if (!t) {
        problem(line(&(*joints)[k], root), at, "must be a table");
        continue;
      }
      const std::size_t before = problems_.size();
      JointEntry e = entry(*t, *family, at);
      if (!sizes.insert(lower(e.size)).second) problem(line(t->get("size"), *t), at + ".size", "size " + e.size + " is listed twice");
      if (problems_.size() == before) entries.push_back(std::move(e));
    }
  }

 private:
  void problem(int line, const std::string& field, const std::string& message) { problems_.push_back({file_, line, field, message}); }
  static int line(const toml::node* n, const toml::node& fallback) {
    return static_cast<int>((n ? n->source() : fallback.source()).begin.line);
  }
  // Every key of `t` must be one of `allowed` (a misspelt key would silently take a default).
  void only(const toml::table& t, std::initializer_list<std::string_view> allowed, const std::string& at) {
    for (const auto& [key, node] : t)
      if (std::find(allowed.begin(), allowed.end(), key.str()) == allowed.end())
        problem(static_cast<int>(node.source().begin.line), at.empty() ? std::string(key.str()) : at + "." + std::string(key.str()),
                "unknown key");
  }
  const toml::table* table(const toml::table& t, std::string_view key, const std::string& at, bool required) {
    const toml::table* sub = t[key].as_table();
    if (!sub && (required || t.contains(key))) problem(line(t.get(key), t), at + "." + std::string(key), required ? "missing table" : "must be a table");
    return sub;
  }
  // A number > 0 (>= 0 with `zero_allowed`), required unless `fallback` is given.
  double number(const toml::table& t, std::string_view key, const std::string& at, std::optional<double> fallback = std::nullopt,
                bool zero_allowed = false) {
    const std::string field = at + "." + std::string(key);
    const toml::node* n = t.get(key);
    if (!n) {
      if (!fallback) problem(line(nullptr, t), field, "missing");
      return fallback.value_or(0.0);
    }
    const std::optional<double> v = n->value<double>();
    if (!v) {
      problem(line(n, t), field, "must be a number");
      return 0.0;
    }
    if (!(*v > 0.0 || (zero_allowed && *v == 0.0))) problem(line(n, t), field, zero_allowed ? "must not be negative" : "must be positive");
    return *v;
  }

  JointEntry entry(const toml::table& t, JointFamily family, const std::string& at) {
    JointEntry e;
    e.family = family;
    e.source = file_ + ":" + std::to_string(t.source().begin.line);
    const bool weld = family == JointFamily::weld;
    only(t, {"size", "description", weld ? "weld" : "fastener", "patch", "spacing", "spg", "attachment", "material"}, at);
    if (const auto size = t["size"].value<std::string>(); size && !size->empty()) e.size = *size;
    else problem(line(t.get("size"), t), at + ".size", "missing (a text such as \"M6\")");
    e.description = t["description"].value_or(std::string());
    if (weld) {
      if (const toml::table* w = table(t, "weld", at, true)) {
        const std::string here = at + ".weld";
        only(*w, {"nugget_diameter", "haz_width", "haz_failure_factor", "nugget_fs"}, here);
        Weld v;
        v.nugget_diameter = number(*w, "nugget_diameter", here);
        v.haz_width = number(*w, "haz_width", here, 0.0, true);
        v.haz_failure_factor = number(*w, "haz_failure_factor", here, 1.0);
        v.nugget_fs = number(*w, "nugget_fs", here, 0.0, true);
        if (v.haz_failure_factor > 1.0) problem(line(w->get("haz_failure_factor"), *w), here + ".haz_failure_factor", "must lie in (0, 1]");
        e.weld = v;
      }
    } else if (const toml::table* f = table(t, "fastener", at, true)) {
      const std::string here = at + ".fastener";
      only(*f, {"shank_diameter", "hole_diameter", "clearance_diameter", "head_diameter", "head_height", "nut_diameter", "nut_height",
                "bearing_diameter", "nut_bearing_diameter", "edge_radius", "density"},
           here);
      Fastener v;
      v.shank_diameter = number(*f, "shank_diameter", here), v.hole_diameter = number(*f, "hole_diameter", here);
      v.head_diameter = number(*f, "head_diameter", here), v.head_height = number(*f, "head_height", here);
      const bool nut = family == JointFamily::bolt;
      v.nut_diameter = nut ? number(*f, "nut_diameter", here) : 0.0, v.nut_height = nut ? number(*f, "nut_height", here) : 0.0;
      if (!nut && (f->contains("nut_diameter") || f->contains("nut_height")))
        problem(line(f->get(f->contains("nut_diameter") ? "nut_diameter" : "nut_height"), *f), here, "a screw has no nut");
      v.density = number(*f, "density", here);
      if (nut && f->contains("clearance_diameter"))
        problem(line(f->get("clearance_diameter"), *f), here + ".clearance_diameter", "a bolt's clearance hole is its hole_diameter");
      else if (!nut) v.clearance_diameter = number(*f, "clearance_diameter", here, 0.0, true);
      if (v.head_diameter <= v.hole_diameter) problem(line(f->get("head_diameter"), *f), here + ".head_diameter", "must exceed the hole diameter");
      // The bearing faces: by default the whole head and nut; never wider than them, always wider
      // than the hole, with room for the rounded rim.
      v.bearing_diameter = number(*f, "bearing_diameter", here, v.head_diameter);
      if (!nut && f->contains("nut_bearing_diameter"))
        problem(line(f->get("nut_bearing_diameter"), *f), here + ".nut_bearing_diameter", "a screw has no nut");
      v.nut_bearing_diameter = nut ? number(*f, "nut_bearing_diameter", here, v.nut_diameter) : 0.0;
      v.edge_radius = number(*f, "edge_radius", here, 0.0, true);
      const auto check_face = [&](const char* key, double diameter, double outer, double height) {
        const toml::node* given = f->contains(key) ? f->get(key) : f->get("head_diameter");
        if (diameter > outer || diameter <= v.hole_diameter)
          problem(line(given, *f), here + "." + key, "must exceed the hole diameter and not the part's own diameter");
        else if (v.edge_radius > std::min(0.5 * (diameter - v.shank_diameter), height))
          problem(line(f->get("edge_radius"), *f), here + ".edge_radius",
                  std::string("must not exceed the width of the ") + key + "'s face nor the part's height");
      };
      check_face("bearing_diameter", v.bearing_diameter, v.head_diameter, v.head_height);
      if (nut) check_face("nut_bearing_diameter", v.nut_bearing_diameter, v.nut_diameter, v.nut_height);
      e.fastener = v;
    }
    // The patch: the SPG ring outside the hole (or nugget), the solid ring outside it, the band inside that.
    const double inner = e.fastener ? 0.5 * std::max(e.fastener->hole_diameter, e.fastener->clearance_diameter)
                                    : e.weld ? 0.5 * e.weld->nugget_diameter : 0.0;
    if (const toml::table* p = table(t, "patch", at, true)) {
      const std::string here = at + ".patch";
      only(*p, {"spg_radius", "solid_radius", "coupling_band"}, here);
      e.patch = {number(*p, "spg_radius", here), number(*p, "solid_radius", here), number(*p, "coupling_band", here)};
      if (e.patch.spg_radius <= inner) problem(line(p->get("spg_radius"), *p), here + ".spg_radius", "must exceed the hole's (or nugget's) radius");
      if (e.patch.solid_radius <= e.patch.spg_radius) problem(line(p->get("solid_radius"), *p), here + ".solid_radius", "must exceed spg_radius");
      if (e.patch.coupling_band >= e.patch.solid_radius - e.patch.spg_radius)
        problem(line(p->get("coupling_band"), *p), here + ".coupling_band", "must be narrower than the solid ring (solid_radius - spg_radius)");
    }
    if (const toml::table* s = table(t, "spacing", at, true)) {
      const std::string here = at + ".spacing";
      only(*s, {"coarse", "medium", "fine"}, here);
      e.spacing = {number(*s, "coarse", here), number(*s, "medium", here), number(*s, "fine", here)};
      if (!(e.spacing[0] >= e.spacing[1] && e.spacing[1] >= e.spacing[2])) problem(line(s->get("medium"), *s), here, "must not grow from coarse to fine");
    }
    if (const toml::table* s = table(t, "spg", at, false)) {
      const std::string here = at + ".spg";
      only(*s, {"dx", "kernel", "fs"}, here);
      e.spg.dx = number(*s, "dx", here, 1.5), e.spg.fs = number(*s, "fs", here, 0.1);
      e.spg.kernel = static_cast<int>((*s)["kernel"].value_or(std::int64_t{0}));
      if (e.spg.dx < 1.0 || e.spg.dx > 3.0) problem(line(s->get("dx"), *s), here + ".dx", "must lie in [1, 3] (support over spacing)");
      if (e.spg.kernel != 0 && e.spg.kernel != 2)
        problem(line(s->get("kernel"), *s), here + ".kernel", "must be 0 or 2 (*SECTION_SOLID_SPG KERNEL; the solver refuses the Eulerian 1)");
    }
    if (const toml::table* a = table(t, "attachment", at, false)) {
      const std::string here = at + ".attachment";
      only(*a, {"hole", "head_contact", "thread_engagement", "friction", "preload", "preload_time"}, here);
      const std::string hole = (*a)["hole"].value_or(std::string("tied"));
      if (hole == "contact") e.attachment.hole = Attachment::Hole::contact;
      else if (hole != "tied") problem(line(a->get("hole"), *a), here + ".hole", "must be \"tied\" or \"contact\"");
      e.attachment.head_contact = (*a)["head_contact"].value_or(true);
      e.attachment.thread_engagement = number(*a, "thread_engagement", here, 0.0, true);
      e.attachment.friction = number(*a, "friction", here, 0.2, true);
      e.attachment.preload = number(*a, "preload", here, 0.0, true);
      e.attachment.preload_time = number(*a, "preload_time", here, 0.02, true);
      if (e.attachment.preload > 0.0 && (family != JointFamily::bolt || e.attachment.hole != Attachment::Hole::contact || !e.attachment.head_contact))
        problem(line(a->get("preload"), *a), here + ".preload", "a preload needs a bolt in contact with its head and nut (hole = \"contact\")");
      if (e.attachment.preload > 0.0 && !(e.attachment.preload_time > 0.0))
        problem(line(a->get("preload_time"), *a), here + ".preload_time", "a preload needs a positive time to apply it over");
      if (family == JointFamily::screw && e.attachment.thread_engagement <= 0.0)
        problem(line(a->get("thread_engagement"), *a), here + ".thread_engagement", "a screw engages a thread: give its length");
      // In contact the shank must start clear of the hole it passes through (the top sheet's, for a screw).
      if (e.attachment.hole == Attachment::Hole::contact && e.fastener) {
        const Fastener& f = *e.fastener;
        const double passage = family == JointFamily::screw ? f.clearance_diameter : f.hole_diameter;
        if (passage <= f.shank_diameter)
          problem(line(a->get("hole"), *a), here + ".hole",
                  family == JointFamily::screw ? "a screw in contact needs a top-sheet clearance_diameter wider than its shank"
                                               : "a bolt in contact needs a hole_diameter wider than its shank");
      }
    }
    if (const toml::table* m = table(t, "material", at, weld)) {
      const std::string here = at + ".material";
      only(*m, {"density", "youngs_modulus", "poisson_ratio", "yield_stress", "tangent_modulus"}, here);
      Material v;
      v.density = number(*m, "density", here), v.youngs_modulus = number(*m, "youngs_modulus", here);
      v.poisson_ratio = number(*m, "poisson_ratio", here), v.yield_stress = number(*m, "yield_stress", here);
      v.tangent_modulus = number(*m, "tangent_modulus", here, 0.0, true);
      if (v.poisson_ratio >= 0.5) problem(line(m->get("poisson_ratio"), *m), here + ".poisson_ratio", "must be below 0.5");
      e.material = v;
    }
    return e;
  }

  std::string file_;
  std::vector<DatabaseProblem>& problems_;
};

}  // namespace

std::string_view to_string(JointFamily family) {
  switch (family) {
    case JointFamily::bolt: return "bolt";
    case JointFamily::screw: return "screw";
    case JointFamily::weld: return "weld";
  }
  return "?";
}

std::optional<JointFamily> family_from_string(std::string_view name) {
  const std::string n = lower(name);
  if (n == "bolt") return JointFamily::bolt;
  if (n == "screw") return JointFamily::screw;
  if (n == "weld") return JointFamily::weld;
  return std::nullopt;
}

std::optional<Resolution> resolution_from_string(std::string_view name) {
  const std::string n = lower(name);
  if (n == "coarse") return Resolution::coarse;
  if (n == "medium") return Resolution::medium;
  if (n == "fine") return Resolution::fine;
  return std::nullopt;
}

std::string JointEntry::name() const { return std::string(to_string(family)) + "-" + size; }

std::string DatabaseProblem::to_string() const {
  return file + ":" + std::to_string(line) + ": error: " + (field.empty() ? "" : field + ": ") + message;
}

JointDatabase JointDatabase::load(const std::filesystem::path& folder, std::vector<DatabaseProblem>& problems) {
  JointDatabase db;
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& item : std::filesystem::directory_iterator(folder, ec))
    if (item.path().extension() == ".toml") files.push_back(item.path());
  if (ec) {
    problems.push_back({folder.string(), 0, "", "cannot read the folder: " + ec.message()});
    return db;
  }
  if (files.empty()) {
    problems.push_back({folder.string(), 0, "", "no *.toml file: not a joint database"});
    return db;
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) FileReader(file.string(), problems).read(db.entries_);
  return db;
}

std::filesystem::path JointDatabase::default_folder() {
  return installation::locate({"the joint database", "a folder of *.toml files", "TWOSCALE_JOINT_DATABASE", TWOSCALE_JOINT_DATABASE_INSTALLED,
                               TWOSCALE_JOINT_DATABASE_BUILD_TREE,
                               [](const std::filesystem::path& folder) { return installation::folder_has_files_ending(folder, ".toml"); }});
}

const JointEntry* JointDatabase::find(JointFamily family, std::string_view size) const {
  const std::string s = lower(size);
  for (const JointEntry& e : entries_)
    if (e.family == family && lower(e.size) == s) return &e;
  return nullptr;
}

const JointEntry* JointDatabase::find(std::string_view name) const {
  const std::string n = lower(name);
  for (const JointEntry& e : entries_)
    if (lower(e.name()) == n) return &e;
  return nullptr;
}

}  // namespace database
