// Model builder: controls and output requests. *CONTROL_SHELL, *CONTROL_BULK_VISCOSITY,
// *CONTROL_HOURGLASS, *CONTROL_TERMINATION, *CONTROL_TIMESTEP and the *DATABASE_HISTORY_NODE(_SET)
// nodes (the *DATABASE_* intervals are read in the second pass, model_builder.cpp).

#include "builder.hpp"

namespace solver::detail {

// *CONTROL_SHELL: INTGRD (card 2) picks Lobatto through the thickness; ISTUPD (card 1) turns
// the thickness update on. Options that change the element and are not supported stop the run.
void Builder::control_shell(const KeywordBlock& b) {
  for (const CardRecord& c : b.cards) {
    if (c.schema().field_index("intgrd") >= 0) lobatto_ = c.integer("intgrd") == 1;
    if (c.schema().field_index("istupd") >= 0) {
      model_.thickness_update = c.integer("istupd") >= 1;
      if (c.integer("bwc") == 1) error(b, c, "bwc", "the Belytschko-Wong-Chiang warping stiffness (BWC=1) is not supported");
      if (c.integer("proj") != 0) error(b, c, "proj", "warping projection (PROJ) is not supported");
    }
  }
}

void Builder::bulk_viscosity(const KeywordBlock& b) {
  const CardRecord& c = b.cards.front();
  bulk_quadratic_ = c.real("q1"), bulk_linear_ = c.real("q2");
  if (c.integer("type") != 1 && c.integer("type") != 0)
    diagnostics_.warning(at(b, c), label(b), "type", "TYPE=" + std::to_string(c.integer("type")) + ": runs as the standard form (1) on solids");
}

void Builder::control_hourglass(const KeywordBlock& b) {
  const CardRecord& c = b.cards.front();
  default_hourglass_ = {hourglass_form(b, c, "ihq"), c.real("qh")};
}

void Builder::termination(const KeywordBlock& b) {
  const CardRecord& c = b.cards.front();
  model_.end_time = c.real("endtim");
  model_.end_cycle = c.integer("endcyc");
  termination_ = &b;
  if (!(model_.end_time >= 0.0)) error(b, c, "endtim", "the termination time must be a positive time (0: none, with ENDCYC)");
  if (model_.end_cycle < 0) error(b, c, "endcyc", "the cycle count must not be negative (0: none)");
  if (c.real("dtmin") != 0.0 || c.real("endeng") != 0.0)
    diagnostics_.warning(at(b, c), label(b), "dtmin", "DTMIN and ENDENG are not supported: ignored");
}

void Builder::timestep(const KeywordBlock& b) {
  const CardRecord& c = b.cards.front();
  const double tssfac = c.real("tssfac");
  if (!(tssfac >= 0.0)) error(b, c, "tssfac", "the time step scale factor must be a positive number (0: the default 0.9)");
  model_.time_step_scale = tssfac > 0.0 ? tssfac : 0.9;
  model_.mass_scaling_step = c.real("dt2ms");
  if (c.integer("isdo") != 0) error(b, c, "isdo", "only ISDO=0 (shell length from area and longest side) is supported");
  if (c.integer("lctm") != 0) error(b, c, "lctm", "a time-step limit curve (LCTM) is not supported");
  if (c.integer("ms1st") != 0) error(b, c, "ms1st", "mass scaling on the first step only (MS1ST) is not supported");
  for (const CardRecord& card : b.cards) {
    if (card.schema().field_index("dt2msf") < 0) continue;
    for (const char* field : {"dt2msf", "dt2mslc", "imscl"})
      if (card.has(field) && card.real(field) != 0.0)
        error(b, card, field, std::string(field) + " (mass scaling options) is not supported");
  }
}

double Builder::output_interval(const KeywordBlock& b) {
  const CardRecord& c = b.cards.front();
  const double dt = c.real("dt");
  if (!(dt >= 0.0)) error(b, c, "dt", "the output interval must be a positive time");
  else if (dt == 0.0) diagnostics_.warning(at(b, c), label(b), "dt", "an interval of 0: nothing of it is written");
  return dt > 0.0 ? dt : 0.0;
}

void Builder::history(const KeywordBlock& b, bool sets) {
  for (const CardRecord& c : b.cards)
    for (int k = 1; k <= 8; ++k) {
      const std::string field = numbered("id", static_cast<std::size_t>(k));
      if (!c.has(field)) continue;
      if (sets) {
        if (const auto* nodes = nodes_of_set(b, c, field.c_str()))
          model_.output.history_nodes.insert(model_.output.history_nodes.end(), nodes->begin(), nodes->end());
      } else if (const int n = node_of(b, c, field.c_str()); n >= 0) {
        model_.output.history_nodes.push_back(n);
      }
    }
}

}  // namespace solver::detail
