// jointgen: realises joints from the joint database in a user's shell deck.
//
//   jointgen database list | show NAME [--folder DIR]
//   jointgen add-bolt DECK --at X,Y,Z --type M6 [--id N] [--parts P1,P2] [--normal NX,NY,NZ]
//            [--tolerance MM] [--resolution coarse|medium|fine] [--shared-meshes] -o OUT
//   jointgen add-screw ... | add-weld ... (--type 6: the nugget diameter)
//   jointgen import DECK CONNECTIONS -o OUT      (xMCF 3.x or CSV id,type,size,x,y,z[,parts])
//   jointgen remove OUT --id N                   (OUT as jointgen wrote it; rewritten in place)
//   jointgen check OUT
//
// Exit codes: 0 every connection realized (check: everything holds), 1 some were not (the rest
// is written and the report says why; check: something no longer holds), 2 input errors (bad
// deck, data file, connection file, options, an OUT that cannot be written), nothing written;
// 130 / 143 stopped by SIGINT / SIGTERM while realising (nothing written: OUT and the joints
// folder as they were). Under a batch (process::kParentPidVariable set) a batch that dies takes
// jointgen with it.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "project_version.hpp"
#include "database/joint_database.hpp"
#include "jointgen/assembly.hpp"
#include "jointgen/assembly_check.hpp"
#include "jointgen/connection_file.hpp"
#include "keyword/deck_files.hpp"
#include "keyword/reader.hpp"
#include "process/interrupt_watch.hpp"
#include "process/parent_watch.hpp"

namespace {
namespace fs = std::filesystem;
constexpr int kSomeNotRealized = 1, kInputError = 2;

void show(const database::JointEntry& e) {
  std::printf("%s (%s)\n  %s\n  source %s\n", e.name().c_str(), std::string(database::to_string(e.family)).c_str(), e.description.c_str(),
              e.source.c_str());
  if (e.fastener) {
    const database::Fastener& f = *e.fastener;
    std::printf("  fastener: shank %.3g mm, hole %.3g mm, head %.3g x %.3g mm", f.shank_diameter, f.hole_diameter, f.head_diameter, f.head_height);
    if (f.nut_height > 0.0) std::printf(", nut %.3g x %.3g mm", f.nut_diameter, f.nut_height);
    std::printf(", rigid, density %.4g g/mm^3\n", f.density);
    std::printf("  bearing faces: head %.3g mm", f.bearing_diameter);
    if (f.nut_height > 0.0) std::printf(", nut %.3g mm", f.nut_bearing_diameter);
    std::printf(", edge radius %.3g mm\n", f.edge_radius);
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

std::optional<std::array<double, 3>> triple(const std::string& text) {  // X,Y,Z, finite
  std::array<double, 3> v{};
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &extra) != 3) return std::nullopt;
  if (!std::all_of(v.begin(), v.end(), [](double c) { return std::isfinite(c); })) return std::nullopt;
  return v;
}

// What of `deck`'s own files (the deck and what it includes) writing OUT would replace: OUT
// itself, its report, or a file in the joints folder that is written anew. Empty when none.
std::string overwritten_input(const keyword::Deck& deck, const fs::path& out) {
  for (const fs::path& written : {out, jointgen::report_csv_path(out), jointgen::report_json_path(out)})
    if (const std::string read = keyword::deck_file_at(deck, written); !read.empty())
      return written.string() + " is " + (read == deck.files().front().path ? "the input deck" : "a file the deck includes (" + read + ")");
  const fs::path joints = jointgen::joints_folder(out);
  if (const std::vector<std::string> inside = keyword::deck_files_under(deck, joints); !inside.empty())
    return "the deck includes " + inside.front() + ", in " + joints.string() + ", which is written anew";
  return {};
}

struct Placement {  // what every command that realises joints is told
  std::string deck, out, resolution = "medium", folder;
  double tolerance = 5.0;
  bool shared_meshes = false;
};

// Reads the deck, realises `connections` (and records `unsupported`), writes OUT; prints one line
// per connection and a summary. A SIGINT or SIGTERM taken between two connections stops it with
// nothing written (the assembly's staging folder goes with it).
int realise(const Placement& p, const database::JointDatabase& joints, const std::vector<jointgen::Connection>& connections,
            const std::vector<jointgen::UnsupportedConnection>& unsupported, const process::InterruptWatch& interrupts) {
  if (fs::is_directory(p.out)) {
    std::cerr << "error: -o " << p.out << " is a folder\n";
    return kInputError;
  }
  const auto resolution = database::resolution_from_string(p.resolution);
  if (!resolution) {
    std::cerr << "error: --resolution takes coarse, medium or fine, not '" << p.resolution << "'\n";
    return kInputError;
  }
  keyword::Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck(p.deck, diagnostics);
  for (const auto& d : diagnostics.all()) std::cerr << keyword::to_string(d) << '\n';
  if (diagnostics.has_errors()) return kInputError;
  if (const std::string problem = overwritten_input(deck, p.out); !problem.empty()) {
    std::cerr << "error: " << problem << ": give another name for -o (nothing written)\n";
    return kInputError;
  }
  if (deck.mesh().shells.size() == 0) {  // an empty deck is the user's mistake, not a joint that failed
    std::cerr << p.deck << ": error: the deck has no shells (*ELEMENT_SHELL): nothing to join, nothing written\n";
    return kInputError;
  }
  jointgen::AssemblyOptions options;
  options.resolution = *resolution, options.tolerance = p.tolerance, options.shared_meshes = p.shared_meshes;
  std::vector<std::string> problems;
  jointgen::Assembly assembly(deck, p.deck, joints, options, p.out, problems);
  for (const std::string& problem : problems) std::cerr << p.deck << ": warning: " << problem << " (not a flange)\n";
  std::vector<std::int64_t> asked_ids;
  for (const jointgen::Connection& c : connections)
    if (c.id != 0) asked_ids.push_back(c.id);
  assembly.reserve(asked_ids);
  std::size_t realized = 0;
  std::size_t done = 0;
  for (const jointgen::Connection& c : connections) {
    if (const int signal = interrupts.take(); signal != 0) {
      std::cerr << "interrupted: " << (signal == SIGINT ? "SIGINT" : "SIGTERM") << " after " << done << " of " << connections.size()
                << " connections: nothing written\n";
      return 128 + signal;
    }
    ++done;
    const jointgen::ConnectionRecord& r = assembly.add(c);
    realized += r.status == "realized";
    if (r.status != "realized")
      std::cerr << (c.source.empty() ? "" : c.source + ": ") << "error: " << r.type << " " << r.size << " " << r.id << ": " << r.detail << '\n';
    else if (connections.size() <= 20)
      std::printf("%s %s %lld: sheets of parts %lld and %lld, %s\n", r.type.c_str(), r.size.c_str(), static_cast<long long>(r.id),
                  static_cast<long long>(r.layers[0]), static_cast<long long>(r.layers[1]), r.detail.c_str());
  }
  for (const auto& u : unsupported) {
    assembly.add_unsupported(u);
    std::cerr << u.source << ": warning: " << u.kind << ": unsupported type, not realized\n";
  }
  assembly.write();
  const std::size_t asked = connections.size() + unsupported.size();
  std::printf("%zu of %zu connections realized (%zu meshes made, %zu reused", realized, asked, assembly.meshes().meshed(),
              assembly.meshes().reused());
  if (p.shared_meshes) std::printf("; %zu mesh files shared", assembly.mesh_files());
  std::printf("); written to %s, report %s\n", p.out.c_str(), jointgen::report_csv_path(p.out).string().c_str());
  return realized == asked ? 0 : kSomeNotRealized;
}

int remove_joint(const std::string& out, std::int64_t id) {
  jointgen::ConnectionReport report;
  try {
    report = jointgen::read_report_json(jointgen::report_json_path(out));
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kInputError;
  }
  auto it = std::find_if(report.records.begin(), report.records.end(), [&](const auto& r) { return r.id == id && r.status == "realized"; });
  if (it == report.records.end()) {
    std::cerr << "error: " << out << " holds no realized joint " << id << '\n';
    return kInputError;
  }
  const fs::path joints = jointgen::joints_folder(out);
  const fs::path file = (fs::path(out).parent_path() / it->include).lexically_normal();
  if (file.parent_path() != joints.lexically_normal()) {
    std::cerr << "error: the report names " << file << " for joint " << id << ", not a file in " << joints << '\n';
    return kInputError;
  }
  const std::string mesh = it->mesh;
  report.records.erase(it);
  // Its shared mesh goes too when no other joint includes it (and only from the joints folder).
  const fs::path mesh_file = (fs::path(out).parent_path() / mesh).lexically_normal();
  const bool mesh_unused = !mesh.empty() && mesh_file.parent_path() == joints.lexically_normal() &&
                           std::none_of(report.records.begin(), report.records.end(), [&](const auto& r) { return r.mesh == mesh; });
  // The report and OUT under temporary names first, then renamed; the joint's file last (and the
  // shared mesh it included, when no other joint does).
  const fs::path csv = jointgen::report_csv_path(out), json = jointgen::report_json_path(out);
  jointgen::write_report_csv(report, csv.string() + ".tmp");
  jointgen::write_report_json(report, json.string() + ".tmp");
  jointgen::write_all_or_nothing({{out, jointgen::master_deck(report)}});
  fs::rename(csv.string() + ".tmp", csv), fs::rename(json.string() + ".tmp", json);
  fs::remove(file);
  if (mesh_unused) fs::remove(mesh_file);
  std::printf("joint %lld removed from %s (%zu realized remain)\n", static_cast<long long>(id), out.c_str(), report.count("realized"));
  return 0;
}

int check(const std::string& out, const database::JointDatabase& joints) {
  const jointgen::CheckResult r = jointgen::check_assembly(out, joints);
  for (const std::string& e : r.input_errors) std::cerr << e << '\n';
  if (!r.input_errors.empty()) return kInputError;
  for (const std::string& p : r.problems) std::cerr << out << ": " << p << '\n';
  std::printf("%s: %zu joints checked, %zu problems\n", out.c_str(), r.joints_checked, r.problems.size());
  return r.problems.empty() ? 0 : kSomeNotRealized;
}

}  // namespace

int main(int argc, char** argv) {
  process::InterruptWatch interrupts;  // before gmsh starts any thread: every thread inherits the mask
  CLI::App app{"jointgen: bolts, flow-drill screws and spot welds from the joint database, in a shell deck"};
  app.set_version_flag("--version", std::string("jointgen ") + project::version() + " (commit " + project::commit() + ")");
  app.require_subcommand(1);
  std::string folder, name;  // folder: empty until a command needs the database (none given: the installed one)
  auto* db = app.add_subcommand("database", "the joint database");
  db->require_subcommand(1);
  db->add_option("--folder", folder, "folder of the data files (default: the installed database)");
  auto* list = db->add_subcommand("list", "every entry");
  auto* show_command = db->add_subcommand("show", "one entry in full");
  show_command->add_option("name", name, "entry name as listed (bolt-M6, screw-M5, weld-6)")->required();
  Placement place;
  auto placement_options = [&](CLI::App* c) {
    c->add_option("deck", place.deck, "the shell deck")->required()->check(CLI::ExistingFile);
    c->add_option("--tolerance", place.tolerance, "how far along the axis the sheets are looked for (mm)")->check(CLI::PositiveNumber);
    c->add_option("--resolution", place.resolution, "coarse, medium or fine particle spacing");
    c->add_option("--folder", folder, "folder of the joint database");
    c->add_flag("--shared-meshes", place.shared_meshes,
                "write each distinct joint mesh once and every joint as an *INCLUDE_TRANSFORM of it (small output for many identical joints)");
  };
  std::string at, type, normal, connections_file;
  std::int64_t id = 0;
  std::vector<std::int64_t> parts;
  std::map<CLI::App*, database::JointFamily> adders;
  for (const auto& [command, family] : {std::pair{"add-bolt", database::JointFamily::bolt}, std::pair{"add-screw", database::JointFamily::screw},
                                        std::pair{"add-weld", database::JointFamily::weld}}) {
    auto* add = app.add_subcommand(command, "realise one " + std::string(database::to_string(family)) + " in a shell deck");
    placement_options(add);
    add->add_option("--at", at, "X,Y,Z near the joint's axis")->required();
    add->add_option("--type", type, "size as in the database (M6; a weld's nugget diameter, 6)")->required();
    add->add_option("--id", id, "joint id (its meso domain); default the next free");
    add->add_option("--parts", parts, "only these shell parts")->delimiter(',');
    add->add_option("--normal", normal, "NX,NY,NZ: the axis, from the head into the sheets (default the nearest shell's normal)");
    add->add_option("-o,--output", place.out, "the deck to write")->required();
    adders[add] = family;
  }
  auto* import = app.add_subcommand("import", "realise every connection of an xMCF or CSV file");
  placement_options(import);
  import->add_option("connections", connections_file, "xMCF 3.x (.xml) or CSV (id,type,size,x,y,z[,parts])")->required()->check(CLI::ExistingFile);
  import->add_option("-o,--output", place.out, "the deck to write")->required();
  std::string target;
  auto* remove = app.add_subcommand("remove", "take a joint out of a deck jointgen wrote");
  remove->add_option("deck", target, "the deck jointgen wrote")->required()->check(CLI::ExistingFile);
  remove->add_option("--id", id, "the joint")->required();
  auto* check_command = app.add_subcommand("check", "re-verify a deck jointgen wrote");
  check_command->add_option("deck", target, "the deck jointgen wrote")->required()->check(CLI::ExistingFile);
  check_command->add_option("--folder", folder, "folder of the joint database");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kInputError;
  }
  const bool realises = import->parsed() || std::any_of(adders.begin(), adders.end(), [](const auto& a) { return a.first->parsed(); });
  // remove rewrites OUT and its report in place: a signal waits till it is done (milliseconds), so
  // that they never disagree; database and check write nothing: a signal ends them as it would.
  if (!realises && !remove->parsed()) interrupts.release();
  process::stop_with_parent();           // under a batch: a batch killed takes jointgen with it
  auto dispatch = [&]() -> int {
    if (remove->parsed()) return remove_joint(target, id);
    if (folder.empty()) folder = database::JointDatabase::default_folder().string();  // none found: throws, exit 2 below
    std::vector<database::DatabaseProblem> problems;
    const database::JointDatabase joints = database::JointDatabase::load(folder, problems);
    for (const auto& p : problems) std::cerr << p.to_string() << '\n';
    if (!problems.empty()) return kInputError;
    for (const auto& [command, family] : adders) {
      if (!command->parsed()) continue;
      jointgen::Connection c;
      c.id = id, c.family = family, c.size = type, c.parts = parts;
      if (id < 0 || id > 99'999'999) {
        std::cerr << "error: --id " << id << ": a joint id lies in 1-99999999 (0 or none: the next free)\n";
        return kInputError;
      }
      const auto position = triple(at);
      c.normal = normal.empty() ? std::nullopt : triple(normal);
      if (!position || (!normal.empty() && !c.normal)) {
        std::cerr << "error: --at and --normal take X,Y,Z\n";
        return kInputError;
      }
      if (!joints.find(family, type)) {
        std::cerr << "error: no " << database::to_string(family) << " of size " << type << " in the joint database (jointgen database list)\n";
        return kInputError;
      }
      c.at = *position, c.source = "--at " + at;
      return realise(place, joints, {c}, {}, interrupts);
    }
    if (import->parsed()) {
      const jointgen::ConnectionFile file = jointgen::read_connections(connections_file);
      for (const std::string& e : file.errors) std::cerr << e << '\n';
      if (!file.errors.empty()) return kInputError;
      return realise(place, joints, file.connections, file.unsupported, interrupts);
    }
    if (check_command->parsed()) return check(target, joints);
    if (list->parsed()) {
      for (const auto& e : joints.entries())
        std::printf("%-10s %-6s %-5s %s\n", e.name().c_str(), std::string(to_string(e.family)).c_str(), e.size.c_str(), e.description.c_str());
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
  };
  try {
    return dispatch();
  } catch (const std::exception& e) {  // OUT in a folder that cannot be written (nothing is replaced), no joint database
    std::cerr << "error: " << e.what() << '\n';
    return kInputError;
  }
}
