#pragma once
// The joint database: the joint families (rigid bolt, flow-drill screw, spot weld) and their
// sizes, read from human-editable TOML files (database/data/*.toml, schema in database/README.md).
// Each entry says the fastener's geometry (or the weld nugget's), the meso patch around it, the
// particle spacing per resolution level, the SPG settings, how the fastener attaches and, for a
// weld, the nugget's material. jointgen builds meso-scale joint models from them.
//
// Units: mm, g/mm^3, MPa (the solver's consistent set with ms and N). Ownership: a database owns
// its entries; lookups return pointers into it, valid while it lives.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace database {

enum class JointFamily { bolt, screw, weld };
enum class Resolution { coarse, medium, fine };

[[nodiscard]] std::string_view to_string(JointFamily family);
[[nodiscard]] std::optional<JointFamily> family_from_string(std::string_view name);
[[nodiscard]] std::optional<Resolution> resolution_from_string(std::string_view name);

/// A rigid fastener (bolts and screws). A screw has no nut (nut_* = 0).
struct Fastener {
  double shank_diameter = 0.0, hole_diameter = 0.0;  ///< a screw's hole is its pilot in the sheets it threads
  double clearance_diameter = 0.0;  ///< screws: the top sheet's hole (0: the pilot, as the bottom sheet's)
  double head_diameter = 0.0, head_height = 0.0;
  double nut_diameter = 0.0, nut_height = 0.0;
  /// What touches the sheets: the head's and the nut's bearing faces (ISO 4017 / 4032 dw: a
  /// hexagon's face is smaller than its width across flats), their rims rounded to edge_radius.
  double bearing_diameter = 0.0, nut_bearing_diameter = 0.0, edge_radius = 0.0;
  double density = 0.0;  ///< for the rigid body's mass and inertia
};

/// A spot weld's nugget and its heat-affected ring.
struct Weld {
  double nugget_diameter = 0.0;
  double haz_width = 0.0;           ///< radial width of the heat-affected ring around the nugget
  double haz_failure_factor = 1.0;  ///< the ring's failure strain (FS) over the sheet's, in (0, 1]
  double nugget_fs = 0.0;           ///< the nugget's bond failure strain (FS); 0: the entry's spg.fs
};

/// The meso patch around the hole (or nugget), radii from the joint's axis.
struct Patch {
  double spg_radius = 0.0;     ///< MC-SPG particles inside, where the sheet tears
  double solid_radius = 0.0;   ///< one-point hexahedra from spg_radius to here
  double coupling_band = 0.0;  ///< width of the rim coupled to the shells, inside solid_radius
};

struct SpgSettings {
  double dx = 1.5;   ///< support over spacing (*SECTION_SOLID_SPG DX)
  int kernel = 0;    ///< *SECTION_SOLID_SPG KERNEL: 0 updated Lagrangian, 2 pseudo-Lagrangian
  double fs = 0.1;   ///< bond failure plastic strain (FS)
};

/// How the fastener holds the sheets.
struct Attachment {
  enum class Hole { tied, contact } hole = Hole::tied;  ///< hole surface tied to the fastener, or in contact with it
  bool head_contact = true;                            ///< head (and nut) bear on the sheets
  double thread_engagement = 0.0;                      ///< screws: thread length engaged in the bottom sheet
  double friction = 0.2;                               ///< Coulomb coefficient between fastener and sheets (contact), and between the sheets
  double preload = 0.0;                                ///< bolts in contact: clamp force (N; 0: none), reached over half of preload_time
  double preload_time = 0.02;                          ///< ms over which the preload is applied and held (*TWOSCALE_FASTENER_CONTACT TPRE)
};

/// A material for the joint's own parts (a weld's nugget), or to override the host sheet's.
struct Material {
  double density = 0.0, youngs_modulus = 0.0, poisson_ratio = 0.0, yield_stress = 0.0, tangent_modulus = 0.0;
};

struct JointEntry {
  JointFamily family = JointFamily::bolt;
  std::string size;         ///< "M6", or a weld's nugget diameter "6"
  std::string description;
  std::string source;       ///< "file:line" of the entry
  std::optional<Fastener> fastener;  ///< bolts and screws
  std::optional<Weld> weld;          ///< welds
  Patch patch;
  std::array<double, 3> spacing{};   ///< particle spacing per Resolution (coarse, medium, fine)
  SpgSettings spg;
  Attachment attachment;
  std::optional<Material> material;  ///< welds: the nugget's; others: overrides the sheet's when given

  /// "bolt-M6", "weld-6": how the command line names it.
  [[nodiscard]] std::string name() const;
  [[nodiscard]] double spacing_at(Resolution r) const { return spacing[static_cast<std::size_t>(r)]; }
};

/// A problem in a data file, where it is.
struct DatabaseProblem {
  std::string file;
  int line = 0;
  std::string field;  ///< dotted path, "joint[2].patch.spg_radius"
  std::string message;
  [[nodiscard]] std::string to_string() const;  ///< "file:line: error: field: message"
};

class JointDatabase {
 public:
  /// Reads every *.toml file of `folder` (in name order). An entry with a problem is left out
  /// and the problem reported; the database holds the rest.
  static JointDatabase load(const std::filesystem::path& folder, std::vector<DatabaseProblem>& problems);
  /// The folder of the data files: TWOSCALE_JOINT_DATABASE when set, else the installed one
  /// (<prefix>/share/twoscale/joint_database), else the source tree's for the build tree's
  /// executables. Throws installation::NotFound naming the places looked in.
  static std::filesystem::path default_folder();

  [[nodiscard]] const std::vector<JointEntry>& entries() const { return entries_; }
  [[nodiscard]] const JointEntry* find(JointFamily family, std::string_view size) const;
  /// By name(): "bolt-M6" (case-insensitive).
  [[nodiscard]] const JointEntry* find(std::string_view name) const;

 private:
  std::vector<JointEntry> entries_;
};

}  // namespace database
