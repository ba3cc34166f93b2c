// jointgen: realises joints from the joint database in a user's shell deck.
//
//   jointgen database list [--folder DIR]           every entry: name, family, size, description
//   jointgen database show NAME [--folder DIR]      one entry in full (NAME as listed: bolt-M6, weld-6)
//   jointgen add-bolt DECK --at X,Y,Z --type M6 [--id N] [--parts P1,P2] [--normal NX,NY,NZ]
//            [--tolerance MM] [--resolution coarse|medium|fine] -o OUT
//   jointgen add-screw ...                          the same with a flow-drill screw
//
// Exit codes: 0 done, 2 input error (a data file's problems as file:line: error: field: message,
// an unknown entry), 1 anything else.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "database/joint_database.hpp"
#include "jointgen/fastener_joint.hpp"
#include "jointgen/shell_surface.hpp"
#include "keyword/reader.hpp"

namespace {
constexpr int kInputError = 2;

void show(const database::JointEntry& e) {
  std::printf("%s (%s)\n  %s\n  source %s\n", e.name().c_str(), std::string(database::to_string(e.family)).c_str(), e.description.c_str(),
              e.source.c_str());
  if (e.fastener) {
    const database::Fastener& f = *e.fastener;
    std::printf("  fastener: shank %.3g mm, hole %.3g mm, head %.3g x %.3g mm", f.shank_diameter, f.hole_diameter, f.head_diameter, f.head_height);
    if (f.nut_height > 0.0) std::printf(", nut %.3g x %.3g mm", f.nut_diameter, f.nut_height);
    std::printf(", rigid, density %.4g g/mm^3\n", f.density);
  }
  if (e.weld)
    std::printf("  weld: nugget %.3g mm, heat-affected ring %.3g mm wide with %.3g times the sheet's failure strain\n",
                e.weld->nugget_diameter, e.weld->haz_width, e.weld->haz_failure_factor);
  std::printf("  patch: SPG ring to r = %.3g mm, solid ring to r = %.3g mm, coupling band %.3g mm\n", e.patch.spg_radius,
              e.patch.solid_radius, e.patch.coupling_band);
  std::printf("  particle spacing: coarse %.3g, medium %.3g, fine %.3g mm\n", e.spacing[0], e.spacing[1], e.spacing[2]);
  std::printf("  SPG: DX %.3g, KERNEL %d, FS %.3g\n", e.spg.dx, e.spg.kernel, e.spg.fs);
  std::printf("  attachment: hole %s, head contact %s, thread engagement %.3g mm\n",
              e.attachment.hole == database::Attachment::Hole::tied ? "tied" : "in contact", e.attachment.head_contact ? "yes" : "no",
              e.attachment.thread_engagement);
  if (e.material)
    std::printf("  material%s: density %.4g, E %.6g, nu %.3g, yield %.6g, Et %.6g\n", e.weld ? " (nugget)" : " (overrides the sheet's)",
                e.material->density, e.material->youngs_modulus, e.material->poisson_ratio, e.material->yield_stress,
                e.material->tangent_modulus);
  else
    std::printf("  material: the host sheet's\n");
}
}  // namespace

// The deck's largest ids, plus one: where a joint's nodes, elements, parts, sections, materials,
// sets and meso domains start.
jointgen::FreeIds free_ids(const keyword::Deck& deck) {
  jointgen::FreeIds f;
  for (std::int64_t id : deck.mesh().nodes.id) f.node = std::max(f.node, id + 1);
  for (std::int64_t id : deck.mesh().shells.id) f.element = std::max(f.element, id + 1);
  for (std::int64_t id : deck.mesh().solids.id) f.element = std::max(f.element, id + 1);
  for (const keyword::KeywordBlock& b : deck.blocks()) {
    if (!b.known()) continue;
    const std::string& name = b.resolved.schema->name;
    for (const keyword::CardRecord& c : b.cards) {
      auto take = [&](const char* field, std::int64_t& next) {
        if (c.schema().field_index(field) >= 0) next = std::max(next, c.integer(field) + 1);
      };
      if (name == "PART") take("pid", f.part);
      if (name.starts_with("SECTION_")) take("secid", f.section);
      if (name.starts_with("MAT_")) take("mid", f.material);
      if (name.starts_with("SET_")) take("sid", f.set);
      if (name == "TWOSCALE_MESO_DOMAIN") take("did", f.domain);
    }
  }
  return f;
}

std::optional<std::array<double, 3>> triple(const std::string& text) {
  std::array<double, 3> v{};
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &extra) != 3) return std::nullopt;
  return v;
}

// add-bolt / add-screw: finds the flanges, builds the joint, writes OUT (the deck included, then
// the joint's keywords).
int add_fastener(database::JointFamily family, const database::JointDatabase& joints, const std::string& deck_path,
                 const std::string& at_text, const std::string& type, std::int64_t id, const std::vector<std::int64_t>& parts,
                 const std::string& normal_text, double tolerance, const std::string& resolution_text, const std::string& out) {
  const database::JointEntry* entry = joints.find(family, type);
  if (!entry) {
    std::cerr << "error: no " << database::to_string(family) << " of size " << type << " in the joint database (jointgen database list)\n";
    return kInputError;
  }
  const auto at = triple(at_text);
  const auto normal = normal_text.empty() ? std::optional<std::array<double, 3>>{} : triple(normal_text);
  const auto resolution = database::resolution_from_string(resolution_text);
  if (!at || (!normal_text.empty() && !normal) || !resolution) {
    std::cerr << "error: --at and --normal take X,Y,Z; --resolution coarse, medium or fine\n";
    return kInputError;
  }
  keyword::Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck(deck_path, diagnostics);
  for (const auto& d : diagnostics.all()) std::cerr << keyword::to_string(d) << '\n';
  if (diagnostics.has_errors()) return kInputError;
  std::vector<std::string> problems;
  jointgen::FlangeSearch search(jointgen::shell_surface(deck, problems));
  for (const std::string& p : problems) std::cerr << deck_path << ": warning: " << p << " (not a flange)\n";
  jointgen::FlangeQuery query;
  query.at = *at, query.normal = normal, query.tolerance = tolerance, query.parts = parts;
  query.patch_radius = entry->patch.solid_radius, query.layers = 2;
  const jointgen::FlangeResult flanges = search.find(query);
  if (!flanges.error.empty()) {
    std::cerr << "error: " << entry->name() << " " << id << " at " << at_text << ": " << flanges.error << '\n';
    return kInputError;
  }
  std::map<std::int64_t, std::int64_t> material_of_part;
  for (const keyword::KeywordBlock& b : deck.blocks())
    if (b.known() && b.resolved.schema->name == "PART")
      for (const keyword::CardRecord& c : b.cards)
        if (c.schema().field_index("pid") >= 0) material_of_part[c.integer("pid")] = c.integer("mid");
  jointgen::FreeIds ids = free_ids(deck);
  if (id <= 0) id = ids.domain;
  const jointgen::FastenerJoint joint =
      jointgen::realise_fastener(*entry, flanges.layers, entry->spacing_at(*resolution), material_of_part, id, ids);
  // Written to a temporary name and renamed: nothing half-written.
  const std::filesystem::path target(out), temporary = target.string() + ".tmp";
  {
    std::ofstream file(temporary);
    file << "*KEYWORD\n$ " << entry->name() << " " << id << " added by jointgen to " << deck_path << "\n*INCLUDE\n"
         << std::filesystem::absolute(deck_path).string() << "\n" << joint.keywords << "*END\n";
    if (!file) {
      std::cerr << "error: cannot write " << temporary << '\n';
      return 1;
    }
  }
  std::filesystem::rename(temporary, target);
  std::printf("%s %lld: sheets of parts %lld and %lld at %s, %zu nodes, %zu hexahedra, %zu coupling points; written to %s\n",
              entry->name().c_str(), static_cast<long long>(id), static_cast<long long>(flanges.layers[0].part),
              static_cast<long long>(flanges.layers[1].part), at_text.c_str(), joint.nodes, joint.hexahedra, joint.coupling_points,
              out.c_str());
  return 0;
}

int main(int argc, char** argv) {
  CLI::App app{"jointgen: bolts, flow-drill screws and spot welds from the joint database, in a shell deck"};
  app.require_subcommand(1);
  auto* db = app.add_subcommand("database", "the joint database");
  db->require_subcommand(1);
  std::string folder = database::JointDatabase::default_folder().string(), name;
  db->add_option("--folder", folder, "folder of the data files (default: the installed database)");
  auto* list = db->add_subcommand("list", "every entry");
  auto* show_command = db->add_subcommand("show", "one entry in full");
  show_command->add_option("name", name, "entry name as listed (bolt-M6, screw-M5, weld-6)")->required();
  std::string deck, at, type, normal, resolution = "medium", out;
  std::int64_t id = 0;
  std::vector<std::int64_t> parts;
  double tolerance = 5.0;
  std::vector<CLI::App*> adders;
  for (const char* family : {"add-bolt", "add-screw"}) {
    auto* add = app.add_subcommand(family, std::string("realise a ") + (family[4] == 'b' ? "bolt" : "flow-drill screw") + " in a shell deck");
    add->add_option("deck", deck, "the shell deck")->required()->check(CLI::ExistingFile);
    add->add_option("--at", at, "X,Y,Z near the joint's axis")->required();
    add->add_option("--type", type, "size as in the database (M6)")->required();
    add->add_option("--id", id, "joint id (its meso domain); default the next free");
    add->add_option("--parts", parts, "only these shell parts")->delimiter(',');
    add->add_option("--normal", normal, "NX,NY,NZ: the axis (default the nearest shell's normal)");
    add->add_option("--tolerance", tolerance, "how far along the axis the sheets are looked for (mm)")->check(CLI::PositiveNumber);
    add->add_option("--resolution", resolution, "coarse, medium or fine particle spacing");
    add->add_option("--folder", folder, "folder of the joint database");
    add->add_option("-o,--output", out, "the deck to write")->required();
    adders.push_back(add);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kInputError;
  }
  std::vector<database::DatabaseProblem> problems;
  const database::JointDatabase joints = database::JointDatabase::load(folder, problems);
  for (const auto& p : problems) std::cerr << p.to_string() << '\n';
  if (!problems.empty()) return kInputError;
  if (adders[0]->parsed() || adders[1]->parsed())
    return add_fastener(adders[0]->parsed() ? database::JointFamily::bolt : database::JointFamily::screw, joints, deck, at, type, id,
                        parts, normal, tolerance, resolution, out);
  if (list->parsed()) {
    for (const auto& e : joints.entries()) std::printf("%-10s %-6s %-5s %s\n", e.name().c_str(), std::string(to_string(e.family)).c_str(), e.size.c_str(), e.description.c_str());
    return 0;
  }
  if (show_command->parsed()) {
    const database::JointEntry* e = joints.find(name);
    if (!e) {
      std::cerr << "error: no joint '" << name << "' in " << folder << " (jointgen database list shows them)\n";
      return kInputError;
    }
    show(*e);
  }
  return 0;
}
