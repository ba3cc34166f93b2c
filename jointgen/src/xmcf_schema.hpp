#pragma once
// The structure of xMCF 3.1.1 as a table: per element type its attributes (type, required,
// enumeration), its children (which elements, of which type, how many; a choice counts its
// members together) or its simple content, and the open content of <appdata>. check_structure
// walks a document against it from <xmcf> down. What the table cannot say (identity constraints,
// the schema's assertions) is in xmcf_constraints. Child order is not checked: the schema's
// groups are xs:all or sequences of a single element. Private to jointgen/src.

#include <optional>
#include <string_view>
#include <vector>

#include "xmcf_tree.hpp"
#include "xmcf_values.hpp"

namespace jointgen::xmcf {

inline constexpr int unbounded = -1;

struct Attribute {
  std::string_view name;
  Value type = Value::string;
  bool required = false;
  std::vector<std::string_view> choices;  ///< for Value::choice
};

/// An element allowed as a child: its name and the type that defines it in this place.
struct Option {
  std::string_view element, type;
};

/// One child element, or a choice among several, occurring min..max times in all.
struct Particle {
  std::vector<Option> options;
  int min = 0, max = 1;
};

struct ElementType {
  std::vector<Attribute> attributes;
  std::vector<Particle> children;
  std::optional<Value> text;  ///< simple content of this type (then no child elements)
  bool open = false;          ///< any child elements, of any namespace (appdata's): not checked
};

/// The type named `type` (e.g. "connection_0d", "loc_1d"), or null.
const ElementType* element_type(std::string_view type);

/// Checks `root` (which must be <xmcf>) and everything below it against the table.
void check_structure(const xmlNode* root, Diagnostics& d);

}  // namespace jointgen::xmcf
