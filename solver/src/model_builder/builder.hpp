#pragma once
// Private to the solver library: the builder behind build_model (solver/model_builder.hpp). One
// class whose members are defined by concept, one source file each:
//   model_builder.cpp             the run order, the two passes over the deck, error locations
//   model_builder/mesh.cpp        nodes, shell and solid elements, node and part sets
//   model_builder/materials.cpp   *DEFINE_CURVE and the *MAT_* keywords (yield curves)
//   model_builder/sections.cpp    *SECTION_SHELL, *SECTION_SOLID and *SECTION_SOLID_SPG
//   model_builder/parts.cpp       *PART and *HOURGLASS: parts linked to sections, materials, elements
//   model_builder/boundary.cpp    *BOUNDARY_SPC, *BOUNDARY_PRESCRIBED_MOTION, *INITIAL_VELOCITY
//   model_builder/rigid_bodies.cpp  rigid bodies: *MAT_RIGID parts, *CONSTRAINED_* nodes
//   model_builder/contacts.cpp    *CONTACT_AUTOMATIC_SINGLE_SURFACE
//   model_builder/controls.cpp    *CONTROL_* settings and the *DATABASE_HISTORY nodes
//   model_builder/two_scale.cpp   *TWOSCALE_MESO_DOMAIN, *TWOSCALE_COUPLING_SHELL, *CONTROL_TWOSCALE

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "keyword/deck.hpp"
#include "keyword/diagnostics.hpp"
#include "solver/model.hpp"

namespace solver::detail {

using keyword::CardRecord;
using keyword::Diagnostics;
using keyword::KeywordBlock;

// "n3" for prefix "n" and index 3 (appending, which also keeps GCC 12's -Wrestrict quiet).
inline std::string numbered(const char* prefix, std::size_t index) { return std::string(prefix).append(std::to_string(index)); }

class Builder {
 public:
  Builder(const keyword::Deck& deck, Diagnostics& diagnostics) : deck_(deck), diagnostics_(diagnostics) {}

  Model run();

 private:
  // --- locations and errors (model_builder.cpp) -----------------------------------------------
  keyword::SourceLocation at(const KeywordBlock& b, int line = 0) const;
  keyword::SourceLocation at(const KeywordBlock& b, const CardRecord& c) const { return at(b, c.line()); }
  // The location of the block that holds row `row` of a mesh table.
  keyword::SourceLocation block_of(keyword::MeshTable table, std::size_t row) const;
  // The first file of the deck, for problems of the whole model; at `line` 1 for a keyword the
  // deck lacks (where it would go).
  keyword::SourceLocation deck_start(int line = 0) const;
  static std::string label(const KeywordBlock& b) { return "*" + b.name; }
  void error(const KeywordBlock& b, const CardRecord& c, const char* field, const std::string& message);

  // The first card after the option cards (_TITLE, _ID).
  static const CardRecord* main_card(const KeywordBlock& b) {
    std::size_t skip = 0;
    for (const auto* option : b.resolved.options) skip += option->cards.size();
    return skip < b.cards.size() ? &b.cards[skip] : &b.cards.front();
  }
  static std::size_t index_of(const KeywordBlock& b, const CardRecord& c) { return static_cast<std::size_t>(&c - b.cards.data()); }

  // --- the two passes (model_builder.cpp) -----------------------------------------------------
  void first_pass(const KeywordBlock& b);   // what others refer to: sets, curves, sections, materials
  void second_pass(const KeywordBlock& b);  // parts, loads, controls, output

  // --- nodes, elements, sets (mesh.cpp) -------------------------------------------------------
  void nodes();
  static std::uint8_t constraint_bits(int code);
  int corner_node(keyword::MeshTable table, std::size_t e, std::size_t k);
  void shells();
  void unique_element_ids(keyword::MeshTable table);
  void solids();
  void node_set(const KeywordBlock& b);
  void part_set(const KeywordBlock& b);
  const std::vector<int>* nodes_of_set(const KeywordBlock& b, const CardRecord& c, const char* field);
  int node_of(const KeywordBlock& b, const CardRecord& c, const char* field);

  // --- curves and materials (materials.cpp) ---------------------------------------------------
  void curve(const KeywordBlock& b);
  void material(const KeywordBlock& b);
  std::uint8_t rigid_constraints(const KeywordBlock& b);
  Material piecewise(const KeywordBlock& b, const CardRecord& c, double rho, double E, double nu);
  void check_yield_curve(const KeywordBlock& b, const CardRecord& c, const PiecewiseLinearMaterial& m);
  void resolve_yield_curves();

  // --- sections (sections.cpp) ----------------------------------------------------------------
  void section(const KeywordBlock& b);
  void solid_section(const KeywordBlock& b);
  int spg_section(const KeywordBlock& b, const CardRecord& kernel, const CardRecord& failure);

  // --- parts and hourglass control (parts.cpp) ------------------------------------------------
  void hourglass(const KeywordBlock& b);
  HourglassForm hourglass_form(const KeywordBlock& b, const CardRecord& c, const char* field);
  void parts(const KeywordBlock& b);
  void link_parts();
  void link_elements(const std::unordered_map<std::int64_t, int>& part_index, keyword::MeshTable table, std::vector<int>& element_part);

  // --- boundary conditions and initial conditions (boundary.cpp) ------------------------------
  void spc(const KeywordBlock& b);
  void prescribed(const KeywordBlock& b);
  void initial_velocity(const KeywordBlock& b);
  void initial_velocity_node(const KeywordBlock& b);

  // --- rigid bodies (rigid_bodies.cpp) --------------------------------------------------------
  void link_rigid_bodies();

  // --- contacts (contacts.cpp) ----------------------------------------------------------------
  void contact(const KeywordBlock& b);
  void link_contacts(const std::unordered_map<std::int64_t, int>& part_index);
  void link_fastener_contacts();  // after the rigid bodies: each names one by its part

  // --- controls and output (controls.cpp) -----------------------------------------------------
  void control_shell(const KeywordBlock& b);
  void bulk_viscosity(const KeywordBlock& b);
  void control_hourglass(const KeywordBlock& b);
  void termination(const KeywordBlock& b);
  void timestep(const KeywordBlock& b);
  void history(const KeywordBlock& b, bool sets);
  /// A *DATABASE_ keyword's DT: negative or not a number an error, zero a warning (no output).
  double output_interval(const KeywordBlock& b);

  // --- two scales (two_scale.cpp) ------------------------------------------------------------
  void control_two_scale(const KeywordBlock& b);
  void link_two_scale();
  std::vector<int> parts_of_set(const KeywordBlock& b, const CardRecord& c, const char* field,
                                const std::unordered_map<std::int64_t, int>& part_index);

  // --- state ----------------------------------------------------------------------------------
  struct PendingYieldCurve {
    std::size_t material;
    std::int64_t curve;
    const KeywordBlock* block;
    const CardRecord* card;
  };

  struct PendingPart {
    Part part;
    const KeywordBlock* block;
    const CardRecord* card;
  };

  const keyword::Deck& deck_;
  Diagnostics& diagnostics_;
  Model model_;
  std::unordered_map<std::int64_t, int> node_index_, section_index_, solid_section_index_, material_index_, curve_index_;
  std::vector<int> solid_section_spg_;  // per solid section: index into Model::spg_sections, -1 for hexahedra
  std::unordered_map<std::int64_t, std::vector<int>> node_sets_;
  std::unordered_map<std::int64_t, std::vector<std::int64_t>> part_sets_;
  struct PartHourglass {
    Hourglass hourglass;
    bool inherits_form = false;  // IHQ = 0: the *CONTROL_HOURGLASS type
  };
  std::unordered_map<std::int64_t, PartHourglass> hourglass_;
  std::vector<int> section_nip_;
  std::vector<const KeywordBlock*> section_blocks_;
  std::vector<PendingPart> pending_parts_;
  std::vector<PendingYieldCurve> pending_yield_curves_;
  std::vector<const KeywordBlock*> pending_contacts_, pending_fastener_contacts_;
  std::vector<const KeywordBlock*> contact_blocks_;  // the block of each of model_.contacts
  std::vector<const KeywordBlock*> pending_meso_domains_, pending_couplings_;
  std::vector<std::int64_t> part_hourglass_;
  bool lobatto_ = false;
  Hourglass default_hourglass_;  // LS-DYNA's: IHQ = 1 (viscous), QM = 0.1
  std::vector<std::uint8_t> rigid_fixed_;         // per material: *MAT_RIGID constraint bits
  std::vector<const KeywordBlock*> pending_rigid_;  // extra nodes and nodal rigid bodies
  struct PendingRigidMotion {
    std::size_t motion;  // index into model_.prescribed
    const KeywordBlock* block;
    const CardRecord* card;
  };
  std::vector<PendingRigidMotion> pending_rigid_motions_;
  double bulk_quadratic_ = 1.5, bulk_linear_ = 0.06;  // *CONTROL_BULK_VISCOSITY Q1, Q2
  const KeywordBlock* termination_ = nullptr;          // the *CONTROL_TERMINATION read, if any
};

}  // namespace solver::detail
