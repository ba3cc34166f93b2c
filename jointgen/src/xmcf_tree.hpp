#pragma once
// Read-only helpers over libxml2's tree for the xMCF reader and its rules: an element's child
// elements, its attributes (those without a namespace: xMCF's own), its text, its line, a small
// path selector ("connection_list/connection_0d/*") and the diagnostics that name file, line and
// element. Private to jointgen/src.
//
// Ownership: nodes belong to the libxml2 document, which must outlive every pointer taken here.

#include <libxml/tree.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace jointgen::xmcf {

/// A parsed document, freed with it.
using Document = std::unique_ptr<xmlDoc, void (*)(xmlDocPtr)>;

/// Parses `file` (no network access, nothing printed). On failure the document is null and
/// `problem` / `problem_line` say libxml2's first error.
Document parse_file(const std::string& file, std::string& problem, long& problem_line);

inline std::string_view name(const xmlNode* n) {
  return reinterpret_cast<const char*>(n->name);
}
inline bool is_element(const xmlNode* n) {
  return n->type == XML_ELEMENT_NODE;
}

/// The element children of `parent`, in document order (all, or those named `name`).
std::vector<const xmlNode*> elements(const xmlNode* parent);
std::vector<const xmlNode*> elements(const xmlNode* parent, std::string_view name);
/// The first child element named `name`, or null.
const xmlNode* child(const xmlNode* parent, std::string_view name);

/// The value of the attribute `name` without a namespace, if present.
std::optional<std::string> attribute(const xmlNode* n, std::string_view name);

/// The element's text (its text and CDATA children, concatenated; entities expanded).
std::string text(const xmlNode* n);

/// The line the element starts on.
long line(const xmlNode* n);

/// The elements reached from `from` along `path`: names separated by '/', '*' any element.
std::vector<const xmlNode*> select(const xmlNode* from, std::string_view path);

/// Collects "file:line: error: element: what" messages.
struct Diagnostics {
  std::string file;
  std::vector<std::string> errors;
  void error(const xmlNode* at, std::string_view what);
  void error(long at_line, std::string_view element, std::string_view what);
};

}  // namespace jointgen::xmcf
