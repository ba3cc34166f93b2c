#pragma once
// A two-scale model cut into the models its domains advance: the macro model (every element not
// in a meso domain) and one model per *TWOSCALE_MESO_DOMAIN. Each is a complete Model (its nodes
// renumbered from 0, its elements, every part and property, the constraints, loads and history
// nodes that touch its nodes), so that a Domain runs it as it would a single-scale deck; the maps
// lead back to the whole model for couplings and output.

#include <vector>

#include "solver/model.hpp"

namespace solver {

/// One domain's model and where its pieces came from in the whole model.
struct DomainModel {
  Model model;
  std::vector<int> node;        ///< per node of `model`: its index in the whole model
  std::vector<int> prescribed;  ///< per prescribed motion of `model`: its index in the whole model
};

struct TwoScaleModel {
  DomainModel macro;              ///< its model left empty when macro_is_whole
  bool macro_is_whole = false;    ///< no meso domain: the whole model is the macro model
  std::vector<DomainModel> meso;  ///< in Model::meso_domains order
  /// Per node of the whole model: -1 macro, else the meso domain; and its index there.
  std::vector<int> domain_of_node, local_node;
};

/// Precondition: `whole` was built without errors (build_model checked that the domains share no
/// node and that every rigid body lies in one domain). A model without meso domains is not
/// copied: the maps are the identity and `macro_is_whole` says to use `whole` itself.
TwoScaleModel split_two_scale(const Model& whole);

}  // namespace solver
