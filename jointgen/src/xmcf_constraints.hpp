#pragma once
// The rules of xMCF 3.1.1 that a table of element types cannot hold: the schema's identity
// constraints (unique ids, idents and indices; references to a connection group's part indices;
// a 2-D connection's faces referring to its vertices) and its assertions (time needs a date,
// head height plus sink size above zero, max grip not below min grip, stacking levels covering
// the connected parts, angles within range, ...). Run after check_structure; values that do not
// parse are skipped here (check_structure has reported them). Private to jointgen/src.

#include "xmcf_tree.hpp"

namespace jointgen::xmcf {

/// Checks the document under `root` (<xmcf>) against the identity constraints and assertions.
void check_constraints(const xmlNode* root, Diagnostics& d);

}  // namespace jointgen::xmcf
