// Model builder core: build_model, the order in which the builder reads the deck (nodes, a first
// pass for what others refer to, the elements, a second pass for the rest, then the links between
// them), which keywords each pass takes, and where a problem is reported (file:line, keyword).
// The keywords themselves are read in model_builder/*.cpp, one concept each (see builder.hpp).

#include "solver/model_builder.hpp"

#include <algorithm>

#include "model_builder/builder.hpp"

namespace solver {
namespace detail {
namespace {

// Keywords that only ask for output or tune performance: not supported ones are ignored with a
// warning. Anything else the builder does not know would change the physics: an error.
bool ignorable(const std::string& name) {
  static const char* prefixes[] = {"DATABASE_", "CONTROL_ENERGY", "CONTROL_OUTPUT", "CONTROL_CPU", "CONTROL_PARALLEL",
                                   "CONTROL_MPP"};
  return std::any_of(std::begin(prefixes), std::end(prefixes), [&](const char* p) { return name.starts_with(p); });
}

// The includes the keyword library follows (an include it does not follow, *INCLUDE_BINARY say,
// would leave its content out: an error) and *DEFINE_TRANSFORMATION, which it applies to the
// files of *INCLUDE_TRANSFORM.
bool structural(const std::string& name) {
  return name.empty() || name == "KEYWORD" || name == "END" || name == "TITLE" || name == "COMMENT" ||
         keyword::is_include_or_parameter(name) || name.starts_with("PARAMETER") || name == "DEFINE_TRANSFORMATION" ||
         name == "DEFINE_TRANSFORMATION_TITLE";
}

// A keyword without the cards its values start with: the reader accepts "*MAT_ELASTIC" followed at
// once by the next keyword, and every reader below takes the first card after the option cards as
// given. A keyword of repeated cards may have none of them, not the cards before them.
bool lacks_cards(const KeywordBlock& b) {
  if (!b.resolved.schema || b.table != keyword::MeshTable::none) return false;
  const keyword::KeywordSchema& schema = *b.resolved.schema;
  std::size_t needed = schema.repeats() ? static_cast<std::size_t>(schema.repeat_from) : 1;
  for (const auto* option : b.resolved.options) needed += option->cards.size();
  return b.cards.size() < needed;
}

}  // namespace

Model Builder::run() {
  model_.title = deck_.title();
  nodes();
  for (const KeywordBlock& b : deck_.blocks()) first_pass(b);  // sets, curves, sections, materials
  resolve_yield_curves();
  shells();
  solids();
  // A corner that names no node is reported and stands in as node index 0; without any node
  // there is no index 0, and everything below walks the elements' nodes.
  if (model_.n_nodes() == 0 && (model_.n_shells() > 0 || model_.n_solids() > 0)) return std::move(model_);
  for (const KeywordBlock& b : deck_.blocks()) second_pass(b);  // parts, loads, controls, output
  link_parts();
  link_rigid_bodies();
  link_fastener_contacts();
  link_two_scale();
  if (model_.n_shells() == 0 && model_.n_solids() == 0)
    diagnostics_.error(deck_start(1), "*ELEMENT_SHELL", "", "the deck has no elements (shells or solids): nothing to compute");
  if (!termination_)
    diagnostics_.error(deck_start(1), "*CONTROL_TERMINATION", "endtim", "the deck has no *CONTROL_TERMINATION: no termination time");
  else if (model_.end_time == 0.0 && model_.end_cycle == 0)
    error(*termination_, termination_->cards.front(), "endtim", "neither a termination time (ENDTIM) nor a cycle count (ENDCYC)");
  return std::move(model_);
}

// --- locations ------------------------------------------------------------------------------

keyword::SourceLocation Builder::at(const KeywordBlock& b, int line) const {
  return {deck_.files()[static_cast<std::size_t>(b.file)].path, line ? line : b.line, 1};
}

keyword::SourceLocation Builder::block_of(keyword::MeshTable table, std::size_t row) const {
  for (const KeywordBlock& b : deck_.blocks())
    if (b.table == table && row >= b.table_first && row < b.table_first + b.table_count) return at(b);
  return deck_start();
}

keyword::SourceLocation Builder::deck_start(int line) const {
  return {deck_.files().empty() ? std::string() : deck_.files()[0].path, line, line > 0 ? 1 : 0};
}

void Builder::error(const KeywordBlock& b, const CardRecord& c, const char* field, const std::string& message) {
  diagnostics_.error(at(b, c), label(b), field, message);
}

// --- first pass: what others refer to -------------------------------------------------------
void Builder::first_pass(const KeywordBlock& b) {
  if (!b.resolved.schema || lacks_cards(b)) return;  // the second pass names a keyword without cards
  const std::string& base = b.resolved.schema->name;
  if (base == "SET_NODE_LIST") node_set(b);
  else if (base == "SET_PART_LIST") part_set(b);
  else if (base == "DEFINE_CURVE") curve(b);
  else if (base == "SECTION_SHELL") section(b);
  else if (base == "SECTION_SOLID" || base == "SECTION_SOLID_SPG") solid_section(b);
  else if (base == "MAT_ELASTIC" || base == "MAT_PLASTIC_KINEMATIC" || base == "MAT_PIECEWISE_LINEAR_PLASTICITY" ||
           base == "MAT_RIGID")
    material(b);
  else if (base == "HOURGLASS") hourglass(b);
  else if (base == "CONTROL_SHELL") control_shell(b);
  else if (base == "CONTROL_BULK_VISCOSITY") bulk_viscosity(b);
  else if (base == "CONTROL_HOURGLASS") control_hourglass(b);
}

// --- second pass ----------------------------------------------------------------------------
void Builder::second_pass(const KeywordBlock& b) {
  if (structural(b.name) || b.table != keyword::MeshTable::none) return;
  if (lacks_cards(b)) {
    if (ignorable(b.name)) diagnostics_.warning(at(b), label(b), "", "has none of its cards: ignored (output or tuning only)");
    else diagnostics_.error(at(b), label(b), "", "has none of its cards: its first card is missing, so there is nothing to read");
    return;
  }
  const std::string base = b.resolved.schema ? b.resolved.schema->name : std::string();
  if (base == "PART") parts(b);
  else if (base == "BOUNDARY_SPC_NODE" || base == "BOUNDARY_SPC_SET") spc(b);
  else if (base == "BOUNDARY_PRESCRIBED_MOTION_NODE" || base == "BOUNDARY_PRESCRIBED_MOTION_SET" ||
           base == "BOUNDARY_PRESCRIBED_MOTION_RIGID")
    prescribed(b);
  else if (base == "INITIAL_VELOCITY") initial_velocity(b);
  else if (base == "INITIAL_VELOCITY_NODE") initial_velocity_node(b);
  else if (base == "CONTROL_TERMINATION") termination(b);
  else if (base == "CONTROL_TIMESTEP") timestep(b);
  else if (base == "CONTACT_AUTOMATIC_SINGLE_SURFACE" || base == "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE") contact(b);
  else if (base == "CONTROL_TWOSCALE") control_two_scale(b);
  else if (base == "TWOSCALE_MESO_DOMAIN") pending_meso_domains_.push_back(&b);
  else if (base == "TWOSCALE_COUPLING_SHELL") pending_couplings_.push_back(&b);
  else if (base == "TWOSCALE_FASTENER_CONTACT") pending_fastener_contacts_.push_back(&b);
  else if (base == "DATABASE_GLSTAT") model_.output.glstat = output_interval(b);
  else if (base == "DATABASE_NODOUT") model_.output.nodout = output_interval(b);
  else if (base == "DATABASE_BNDOUT") model_.output.bndout = output_interval(b);
  else if (base == "DATABASE_BINARY_D3PLOT") model_.output.d3plot = output_interval(b);
  else if (base == "DATABASE_HISTORY_NODE" || base == "DATABASE_HISTORY_NODE_SET") history(b, base.ends_with("_SET"));
  else if (base == "CONSTRAINED_EXTRA_NODES_SET" || base == "CONSTRAINED_EXTRA_NODES_NODE" ||
           base == "CONSTRAINED_NODAL_RIGID_BODY")
    pending_rigid_.push_back(&b);  // once the parts are known
  else if (base == "SET_NODE_LIST" || base == "SET_PART_LIST" || base == "DEFINE_CURVE" || base == "SECTION_SHELL" ||
           base == "SECTION_SOLID" || base == "SECTION_SOLID_SPG" ||
           base == "MAT_ELASTIC" || base == "MAT_PLASTIC_KINEMATIC" || base == "MAT_PIECEWISE_LINEAR_PLASTICITY" ||
           base == "MAT_RIGID" ||
           base == "HOURGLASS" || base == "CONTROL_BULK_VISCOSITY" ||
           base == "CONTROL_SHELL" || base == "CONTROL_HOURGLASS" || base == "ELEMENT_SHELL_THICKNESS") {
    // read in the first pass
  } else if (ignorable(b.name)) {
    diagnostics_.warning(at(b), label(b), "", "not supported by the solver: ignored (output or tuning only)");
  } else {
    diagnostics_.error(at(b), label(b), "", "not supported by the solver: it would change the model, so the run stops here");
  }
}

}  // namespace detail

Model build_model(const keyword::Deck& deck, keyword::Diagnostics& diagnostics) {
  return detail::Builder(deck, diagnostics).run();
}

}  // namespace solver
