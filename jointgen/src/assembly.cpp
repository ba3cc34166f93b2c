#include "jointgen/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "jointgen/deck_domains.hpp"
#include "jointgen/fastener_joint.hpp"
#include "jointgen/shell_surface.hpp"
#include "jointgen/weld_joint.hpp"
#include "joint_writer.hpp"
#include "mesh_library.hpp"

namespace jointgen {
namespace fs = std::filesystem;
namespace {

// The deck's largest ids, plus one: where the joints' nodes, elements, parts, sections,
// materials, sets and meso domains start.
FreeIds free_ids(const keyword::Deck& deck, std::vector<std::int64_t>& domains) {
  FreeIds f;
  for (std::int64_t id : deck.mesh().nodes.id) f.node = std::max(f.node, id + 1);
  for (std::int64_t id : deck.mesh().shells.id) f.element = std::max(f.element, id + 1);
  for (std::int64_t id : deck.mesh().solids.id) f.element = std::max(f.element, id + 1);
  for (const keyword::KeywordBlock& b : deck.blocks()) {
    if (!b.known()) {
      // A keyword the schema does not know (one of LS-DYNA's hundreds of *MAT_ cards): its id is
      // the first field of its first card (after the title line of *PART).
      const bool part = b.name.starts_with("PART");
      std::int64_t* next = part ? &f.part : b.name.starts_with("MAT_") ? &f.material : b.name.starts_with("SECTION_") ? &f.section
                                      : b.name.starts_with("SET_") ? &f.set : nullptr;
      int skip = part || b.name.ends_with("_TITLE") ? 1 : 0;
      for (const keyword::Line& l : b.lines) {
        if (!next || l.kind != keyword::LineKind::card || skip-- > 0) continue;
        const std::string field(l.text.substr(0, 10));
        char* end = nullptr;
        const long long id = std::strtoll(field.c_str(), &end, 10);
        if (end != field.c_str()) *next = std::max<std::int64_t>(*next, id + 1);
        break;
      }
      continue;
    }
    const std::string& name = b.resolved.schema->name;
    for (const keyword::CardRecord& c : b.cards) {
      auto take = [&](const char* field, std::int64_t& next) {
        if (c.schema().field_index(field) < 0) return false;
        next = std::max(next, c.integer(field) + 1);
        return true;
      };
      if (name == "PART") take("pid", f.part);
      if (name.starts_with("SECTION_")) take("secid", f.section);
      if (name.starts_with("MAT_")) take("mid", f.material);
      if (name.starts_with("SET_")) take("sid", f.set);
      if (name == "DEFINE_TRANSFORMATION") take("tranid", f.transformation);
      if (name == "TWOSCALE_MESO_DOMAIN" && take("did", f.domain)) domains.push_back(c.integer("did"));
    }
  }
  return f;
}

constexpr std::int64_t kLargestId = 99'999'999;

std::string path_from(const fs::path& folder, const fs::path& file) {
  return fs::absolute(file).lexically_normal().lexically_relative(fs::absolute(folder).lexically_normal()).generic_string();
}

}  // namespace

Assembly::Assembly(const keyword::Deck& deck, const fs::path& deck_path, const database::JointDatabase& joints, AssemblyOptions options,
                   const fs::path& out, std::vector<std::string>& problems)
    : joints_(joints), options_(std::move(options)), deck_path_(deck_path), out_(out) {
  search_ = std::make_unique<FlangeSearch>(shell_surface(deck, problems));
  for (const keyword::KeywordBlock& b : deck.blocks())
    if (b.known() && b.resolved.schema->name == "PART")
      for (const keyword::CardRecord& c : b.cards)
        if (c.schema().field_index("pid") >= 0) material_of_part_[c.integer("pid")] = c.integer("mid");
  free_ = free_ids(deck, taken_domains_);
  for (const DomainInDeck& d : domains_in_deck(deck)) placed_.push_back({d.centre, d.radius, d.id, true});
  staging_ = joints_folder(out_).string() + ".tmp";
  fs::remove_all(staging_);
  fs::create_directories(staging_);
  if (options_.shared_meshes) library_ = std::make_unique<MeshLibrary>(staging_);
}

std::size_t Assembly::mesh_files() const { return library_ ? library_->written() : 0; }

Assembly::~Assembly() {
  std::error_code ignored;
  if (!written_) fs::remove_all(staging_, ignored);
}

const ConnectionRecord& Assembly::add(const Connection& c) {
  ConnectionRecord& r = records_.emplace_back();
  r.id = c.id, r.type = std::string(database::to_string(c.family)), r.size = c.size, r.at = c.at, r.source = c.source, r.label = c.label;
  auto fail = [&](const std::string& why) -> const ConnectionRecord& {
    r.status = "failed", r.detail += why;
    return r;
  };
  if (r.id == 0) {  // the next free id no connection asks for: kept by a failed one too, so ids in the report stay unique
    while (std::find(taken_domains_.begin(), taken_domains_.end(), free_.domain) != taken_domains_.end() ||
           std::find(reserved_.begin(), reserved_.end(), free_.domain) != reserved_.end())
      ++free_.domain;
    r.id = free_.domain++;
  } else if (r.id < 1 || r.id > kLargestId) {
    return fail(fmt::format("id {} is outside 1-{} (the 8 and 10 columns its keywords give it)", r.id, kLargestId));
  } else if (std::find(taken_domains_.begin(), taken_domains_.end(), r.id) == taken_domains_.end()) {
    reserved_.erase(std::remove(reserved_.begin(), reserved_.end(), r.id), reserved_.end());
  }
  if (r.size.empty()) {
    r.size = options_.default_size.at(c.family);
    r.detail = "no size given: " + r.size + " used; ";
  }
  const database::JointEntry* entry = joints_.find(c.family, r.size);
  if (!entry) {
    std::string sizes;
    for (const database::JointEntry& e : joints_.entries())
      if (e.family == c.family) sizes += (sizes.empty() ? "" : ", ") + e.size;
    return fail("no " + r.type + " of size " + r.size + " in the joint database (it has " + (sizes.empty() ? "none" : sizes) + ")");
  }
  if (std::find(taken_domains_.begin(), taken_domains_.end(), r.id) != taken_domains_.end())
    return fail("id " + std::to_string(r.id) + " is taken by another joint or meso domain");
  taken_domains_.push_back(r.id);  // taken from here on, realised or not
  FlangeQuery query;
  query.at = c.at, query.normal = c.normal, query.tolerance = options_.tolerance, query.angle = options_.angle, query.parts = c.parts;
  query.patch_radius = entry->patch.solid_radius, query.layers = 2;
  const FlangeResult flanges = search_->find(query);
  for (const FlangeLayer& l : flanges.layers) r.layers.push_back(l.part);
  if (!flanges.error.empty()) return fail(flanges.error);
  for (std::size_t k = 0; k < 3; ++k) r.axis[k] = flanges.axis[k] + 0.0;  // no -0 in the report
  const Point centre = flanges.layers.front().point;
  for (const Placed& other : placed_) {
    const double d = std::hypot(centre[0] - other.centre[0], centre[1] - other.centre[1], centre[2] - other.centre[2]);
    if (d < entry->patch.solid_radius + other.radius)
      return fail(fmt::format("its patch (radius {:g} mm) overlaps {} {}'s, {:.3g} mm away", entry->patch.solid_radius,
                              other.in_deck ? "the deck's meso domain" : "joint", other.id, d));
  }
  FreeIds ids = free_;
  JointKeywords joint;
  try {
    const double spacing = entry->spacing_at(options_.resolution);
    joint = entry->family == database::JointFamily::weld ? realise_weld(*entry, flanges.layers, spacing, material_of_part_, r.id, ids, meshes_)
                                                         : realise_fastener(*entry, flanges.layers, spacing, material_of_part_, r.id, ids, meshes_);
  } catch (const std::exception& e) {
    return fail(e.what());
  } catch (const std::string& e) {  // gmsh throws its messages as strings
    return fail("gmsh: " + e);
  }
  if (ids.node - 1 > kLargestId || ids.element - 1 > kLargestId)
    return fail(fmt::format("its node or element ids pass {}, the most *NODE and *ELEMENT_SOLID's 8 columns hold", kLargestId));
  std::string text = "*KEYWORD\n";
  if (library_) {
    const std::string& mesh = library_->file_for(joint.mesh);
    text += mesh_instance(mesh, joint.frame, joint.first, ids.transformation++);
    r.mesh = joints_folder(out_).filename().string() + "/" + mesh;
  } else {
    append_mesh(joint.mesh, joint.frame, joint.first, text);
  }
  text.append(joint.keywords).append("*END\n");
  free_ = ids;
  free_.domain = std::max(free_.domain, r.id + 1);
  placed_.push_back({centre, entry->patch.solid_radius, r.id});
  r.status = "realized";
  r.detail += fmt::format("{} nodes, {} hexahedra, {} coupling points", joint.nodes, joint.hexahedra, joint.coupling_points);
  r.include = joints_folder(out_).filename().string() + "/joint_" + std::to_string(r.id) + ".k";
  r.first_node = joint.first.node, r.last_node = ids.node - 1, r.first_element = joint.first.element, r.last_element = ids.element - 1;
  std::ofstream file(staging_ / ("joint_" + std::to_string(r.id) + ".k"));
  file << text;
  if (!file) throw std::runtime_error("cannot write the joint file in " + staging_.string());
  return r;
}

void Assembly::add_unsupported(const UnsupportedConnection& u) {
  ConnectionRecord& r = records_.emplace_back();
  r.type = u.kind, r.status = "unsupported", r.detail = u.detail.empty() ? "jointgen does not realise " + u.kind : u.detail, r.source = u.source;
  if (u.at) r.at = *u.at;
}

std::string master_deck(const ConnectionReport& report) {
  std::string text = fmt::format("*KEYWORD\n$ written by jointgen: {} connections realized, {} failed, {} unsupported (see the connections report)\n",
                                 report.count("realized"), report.count("failed"), report.count("unsupported"));
  text += "$ the user's deck, untouched\n*INCLUDE\n" + report.deck + "\n";
  // Joints that include a shared mesh name it beside themselves: the folder is where it is found.
  for (const ConnectionRecord& r : report.records)
    if (r.status == "realized" && !r.mesh.empty()) {
      text += "$ the joints' shared meshes\n*INCLUDE_PATH_RELATIVE\n" + fs::path(r.mesh).parent_path().generic_string() + "\n";
      break;
    }
  for (const ConnectionRecord& r : report.records)
    if (r.status == "realized") text += fmt::format("$ {} {} {}\n*INCLUDE\n{}\n", r.type, r.size, r.id, r.include);
  return text + "*END\n";
}

void write_all_or_nothing(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<fs::path> written;  // only what this call created
  auto undo = [&] {
    std::error_code ignored;
    for (const fs::path& p : written) fs::remove(p, ignored);
  };
  for (const auto& [path, text] : files) {
    const fs::path temporary = path.string() + ".tmp";
    std::ofstream f(temporary);
    if (f) written.push_back(temporary);
    f << text;
    f.close();
    if (!f) {
      undo();
      throw std::runtime_error("cannot write " + temporary.string());
    }
  }
  for (const auto& [path, text] : files) fs::rename(path.string() + ".tmp", path);
}

void Assembly::write() {
  if (written_) throw std::logic_error("Assembly::write: called twice");
  ConnectionReport report;
  report.deck = path_from(out_.parent_path().empty() ? fs::path(".") : out_.parent_path(), deck_path_);
  report.tolerance = options_.tolerance, report.angle = options_.angle;
  report.records = records_;
  // Every file under its temporary name first; then the renames, OUT last.
  const fs::path csv = report_csv_path(out_), json = report_json_path(out_), master = out_.string() + ".tmp";
  try {
    write_report_csv(report, csv.string() + ".tmp");
    write_report_json(report, json.string() + ".tmp");
    std::ofstream f(master);
    f << master_deck(report);
    f.close();
    if (!f) throw std::runtime_error("cannot write " + master.string());
  } catch (...) {
    std::error_code ignored;
    for (const fs::path& p : {fs::path(csv.string() + ".tmp"), fs::path(json.string() + ".tmp"), fs::path(master)}) fs::remove(p, ignored);
    throw;
  }
  const fs::path joints = joints_folder(out_), old = joints.string() + ".old";
  fs::remove_all(old);
  if (fs::exists(joints)) fs::rename(joints, old);
  fs::rename(staging_, joints);
  fs::remove_all(old);
  fs::rename(csv.string() + ".tmp", csv);
  fs::rename(json.string() + ".tmp", json);
  fs::rename(master, out_);
  written_ = true;
}

}  // namespace jointgen
