#include "xmcf_tree.hpp"

#include <libxml/parser.h>

namespace jointgen::xmcf {

namespace {

struct FirstError {
  std::string message;
  long line = 0;
};

// libxml2 reports each error here (its user data is the parser context, which carries ours);
// the first one is kept, the later ones mostly follow from it.
void keep_first(void* context, xmlErrorPtr error) {
  auto* first = static_cast<FirstError*>(static_cast<xmlParserCtxtPtr>(context)->_private);
  if (first == nullptr || error == nullptr || !first->message.empty() || error->level < XML_ERR_ERROR) return;
  first->message = error->message != nullptr ? error->message : "not well-formed XML";
  while (!first->message.empty() && (first->message.back() == '\n' || first->message.back() == ' '))
    first->message.pop_back();
  first->line = error->line;
}

}  // namespace

Document parse_file(const std::string& file, std::string& problem, long& problem_line) {
  Document doc(nullptr, xmlFreeDoc);
  const std::unique_ptr<xmlParserCtxt, void (*)(xmlParserCtxtPtr)> context(xmlNewParserCtxt(), xmlFreeParserCtxt);
  if (context == nullptr) {
    problem = "out of memory", problem_line = 1;
    return doc;
  }
  FirstError first;
  context->_private = &first;
  context->sax->serror = keep_first;
  const int options = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_BIG_LINES;
  doc.reset(xmlCtxtReadFile(context.get(), file.c_str(), nullptr, options));
  if (doc != nullptr && context->wellFormed) return doc;
  doc.reset();
  problem = first.message.empty() ? "not well-formed XML" : first.message;
  problem_line = first.line > 0 ? first.line : 1;
  return doc;
}

std::vector<const xmlNode*> elements(const xmlNode* parent) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = parent->children; c != nullptr; c = c->next)
    if (is_element(c)) out.push_back(c);
  return out;
}

std::vector<const xmlNode*> elements(const xmlNode* parent, std::string_view wanted) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = parent->children; c != nullptr; c = c->next)
    if (is_element(c) && name(c) == wanted) out.push_back(c);
  return out;
}

const xmlNode* child(const xmlNode* parent, std::string_view wanted) {
  for (const xmlNode* c = parent->children; c != nullptr; c = c->next)
    if (is_element(c) && name(c) == wanted) return c;
  return nullptr;
}

std::optional<std::string> attribute(const xmlNode* n, std::string_view wanted) {
  for (const xmlAttr* a = n->properties; a != nullptr; a = a->next) {
    if (a->ns != nullptr || reinterpret_cast<const char*>(a->name) != wanted) continue;
    xmlChar* value = xmlNodeListGetString(n->doc, a->children, 1);
    std::string out = value != nullptr ? reinterpret_cast<const char*>(value) : "";
    xmlFree(value);
    return out;
  }
  return std::nullopt;
}

std::string text(const xmlNode* n) {
  std::string out;
  for (const xmlNode* c = n->children; c != nullptr; c = c->next) {
    if (c->type != XML_TEXT_NODE && c->type != XML_CDATA_SECTION_NODE && c->type != XML_ENTITY_REF_NODE) continue;
    xmlChar* content = xmlNodeGetContent(c);
    if (content != nullptr) out += reinterpret_cast<const char*>(content);
    xmlFree(content);
  }
  return out;
}

long line(const xmlNode* n) {
  return xmlGetLineNo(n);
}

std::vector<const xmlNode*> select(const xmlNode* from, std::string_view path) {
  std::vector<const xmlNode*> current{from};
  while (!path.empty()) {
    const std::size_t slash = path.find('/');
    const std::string_view step = path.substr(0, slash);
    path = slash == std::string_view::npos ? std::string_view() : path.substr(slash + 1);
    std::vector<const xmlNode*> next;
    for (const xmlNode* n : current)
      for (const xmlNode* c : elements(n))
        if (step == "*" || name(c) == step) next.push_back(c);
    current = std::move(next);
  }
  return current;
}

void Diagnostics::error(const xmlNode* at, std::string_view what) {
  error(line(at), name(at), what);
}

void Diagnostics::error(long at_line, std::string_view element, std::string_view what) {
  errors.push_back(file + ":" + std::to_string(at_line) + ": error: " + std::string(element) + ": " +
                   std::string(what));
}

}  // namespace jointgen::xmcf
