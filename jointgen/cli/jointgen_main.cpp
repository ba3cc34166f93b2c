// jointgen: realises joints from the joint database in a user's shell deck.
//
//   jointgen database list [--folder DIR]           every entry: name, family, size, description
//   jointgen database show NAME [--folder DIR]      one entry in full (NAME as listed: bolt-M6, weld-6)
//
// Exit codes: 0 done, 2 input error (a data file's problems as file:line: error: field: message,
// an unknown entry), 1 anything else.

#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "database/joint_database.hpp"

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kInputError;
  }
  std::vector<database::DatabaseProblem> problems;
  const database::JointDatabase joints = database::JointDatabase::load(folder, problems);
  for (const auto& p : problems) std::cerr << p.to_string() << '\n';
  if (!problems.empty()) return kInputError;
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
