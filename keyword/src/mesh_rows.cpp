#include "mesh_rows.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "keyword/fortran_number.hpp"

namespace keyword::detail {
namespace {

const CardSchema& schema_card(const char* keyword) { return SchemaRegistry::builtin().find(keyword)->cards.front(); }

// The two-card solid layout: EID PID, then N1..N10.
const CardSchema& solid_id_card() {
  static const CardSchema c = card("eid:i8 pid:i8");
  return c;
}
const CardSchema& solid_node_card() {
  static const CardSchema c = card("n1:i8 n2:i8 n3:i8 n4:i8 n5:i8 n6:i8 n7:i8 n8:i8 n9:i8 n10:i8");
  return c;
}

// Reads the fields of one row into `values` (blank: std::monostate). Returns false after reporting
// a bad field; sets `uses_parameters` when a field was a reference.
bool read_row(const Line& line, const CardSchema& schema, CardFormat format, const CardContext& context,
              std::vector<FieldSlice>& slices, Value* values, bool& uses_parameters) {
  split_card_checked(line, schema, format, is_free_format(line.text.substr(0, card_length(schema, format))), context, slices);
  bool ok = true;
  for (std::size_t i = 0; i < schema.fields.size(); ++i) {
    bool is_reference = false;
    ok &= read_field(slices[i], schema.fields[i], context, line.number, values[i], is_reference);
    uses_parameters |= is_reference;
  }
  return ok;
}

std::int64_t as_int(const Value& v) {
  if (auto* i = std::get_if<std::int64_t>(&v)) return *i;
  return 0;
}
double as_real(const Value& v) {
  if (auto* d = std::get_if<double>(&v)) return *d;
  return 0.0;
}
bool blank(const Value& v) { return std::holds_alternative<std::monostate>(v); }

SourceLocation where(const CardContext& context, const Line& line, int column) {
  return {*context.file, line.number, column};
}

// --- the fast path --------------------------------------------------------------------------
// A row in fixed columns with plain numbers is parsed straight from its text. Anything else (free
// format, parameter references, numbers the quick parsers refuse, bad input) goes through read_row,
// which applies the general rules and reports problems; for the rows both accept they agree.

enum class Quick : std::uint8_t { blank, value, other };

std::string_view column(std::string_view text, std::size_t begin, std::size_t end) {
  if (begin >= text.size()) return {};
  return text.substr(begin, end - begin);
}

bool is_reference(std::string_view t) { return t[0] == '&' || (t[0] == '-' && t.size() > 1 && t[1] == '&'); }

Quick quick_integer(std::string_view field, std::int64_t& value) {
  const std::string_view t = trim(field);
  if (t.empty()) return Quick::blank;
  if (is_reference(t)) return Quick::other;
  return parse_integer_trimmed(t, value) ? Quick::value : Quick::other;
}

Quick quick_real(std::string_view field, double& value) {
  const std::string_view t = trim(field);
  if (t.empty()) return Quick::blank;
  if (is_reference(t)) return Quick::other;
  return parse_real_trimmed(t, value) ? Quick::value : Quick::other;
}

// Huge pages for the big arrays, where the kernel offers them on request: one fault per 2 MiB
// instead of one per 4 KiB while the arrays fill.
template <class T>
void advise_huge_pages(const std::vector<T>& v) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t(1) << 21;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const auto end = begin + v.capacity() * sizeof(T);
  const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1), last = end & ~(huge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)v;
#endif
}

// Room for `extra` more rows, growing by half at least: a deck of a thousand included tables
// (one per joint) would otherwise copy its arrays once per table (145 s for 1,000 bolts' 7
// million nodes instead of seconds).
template <class T>
void reserve_rows(std::vector<T>& v, std::size_t extra) {
  if (v.capacity() >= v.size() + extra) return;
  v.reserve(std::max(v.size() + extra, v.capacity() + v.capacity() / 2));
  advise_huge_pages(v);
}

}  // namespace

MeshTable mesh_table_of(std::string_view name) {
  if (name == "NODE") return MeshTable::nodes;
  if (name == "ELEMENT_SHELL") return MeshTable::shells;
  if (name == "ELEMENT_SOLID") return MeshTable::solids;
  return MeshTable::none;
}

void MeshRowReader::begin(MeshArrays& mesh, MeshTable table, CardFormat format, std::string_view hint,
                          std::uint64_t bytes_left) {
  mesh_ = &mesh;
  table_ = table;
  format_ = format;
  bytes_left_ = bytes_left;
  reserved_ = false;
  solid_ids_pending_ = false;
  eight_node_shells_ = false;
  std::string h(hint);
  std::transform(h.begin(), h.end(), h.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  ten_node_format_ = h.find("ten nodes") != std::string::npos;
  const CardSchema& row = schema_card(table == MeshTable::nodes ? "NODE" : "ELEMENT_SHELL");
  columns_.assign(1, 0);
  for (const auto& f : row.fields) columns_.push_back(columns_.back() + static_cast<std::size_t>(field_width(f.width, format)));
  card_length_ = card_length(row, format);
  first_row_ = table == MeshTable::nodes ? mesh.nodes.size()
               : table == MeshTable::shells ? mesh.shells.size() : mesh.solids.size();
}

std::size_t MeshRowReader::finish(const CardContext& context) {
  if (solid_ids_pending_) {
    context.diagnostics->error({*context.file, pending_line_, 1}, "*ELEMENT_SOLID", "n1",
                               "element " + std::to_string(pending_eid_) + " has its id card but no node card");
    solid_ids_pending_ = false;
  }
  return table_ == MeshTable::nodes ? mesh_->nodes.size()
         : table_ == MeshTable::shells ? mesh_->shells.size() : mesh_->solids.size();
}

bool MeshRowReader::add(const Line& line, const CardContext& context) {
  if (is_blank(line.text)) return false;
  if (!reserved_ && bytes_left_ > 0) {
    // Size the arrays once from what is left of the file: rows are about as long as the first one.
    // Pages of a reservation that is never filled are never touched, so they cost no memory.
    reserved_ = true;
    const std::size_t rows = static_cast<std::size_t>(bytes_left_ / (line.text.size() + 1)) + 1;
    if (table_ == MeshTable::nodes) {
      NodeArrays& n = mesh_->nodes;
      reserve_rows(n.id, rows), reserve_rows(n.xyz, 3 * rows), reserve_rows(n.tc, rows), reserve_rows(n.rc, rows);
    } else {
      ElementArrays& e = table_ == MeshTable::shells ? mesh_->shells : mesh_->solids;
      reserve_rows(e.id, rows), reserve_rows(e.part, rows);
      reserve_rows(e.nodes, rows * static_cast<std::size_t>(e.nodes_per_element));
    }
  }
  switch (table_) {
    case MeshTable::nodes: return add_node(line, context);
    case MeshTable::shells: return add_element(line, context, mesh_->shells);
    case MeshTable::solids: return add_element(line, context, mesh_->solids);
    case MeshTable::none: break;
  }
  return false;
}

// A comma inside a field makes that field fail the quick parse, so only the columns after the
// last field (up to the card length) need a look to tell a fixed row from a free-format one.
bool MeshRowReader::fixed_columns(std::string_view text) const {
  const std::size_t tail = columns_.back();
  if (text.size() <= tail) return true;
  return std::memchr(text.data() + tail, ',', std::min(text.size(), card_length_) - tail) == nullptr;
}

bool MeshRowReader::quick_node(std::string_view text) {
  if (!fixed_columns(text)) return false;
  std::int64_t id = 0, tc = 0, rc = 0;
  double xyz[3] = {0.0, 0.0, 0.0};
  if (quick_integer(column(text, columns_[0], columns_[1]), id) != Quick::value) return false;
  for (std::size_t k = 0; k < 3; ++k)
    if (quick_real(column(text, columns_[k + 1], columns_[k + 2]), xyz[k]) == Quick::other) return false;
  if (quick_integer(column(text, columns_[4], columns_[5]), tc) == Quick::other ||
      quick_integer(column(text, columns_[5], columns_[6]), rc) == Quick::other)
    return false;
  if (tc < 0 || tc > 7 || rc < 0 || rc > 7) return false;
  NodeArrays& n = mesh_->nodes;
  n.id.push_back(id);
  n.xyz.insert(n.xyz.end(), xyz, xyz + 3);
  n.tc.push_back(static_cast<std::int8_t>(tc));
  n.rc.push_back(static_cast<std::int8_t>(rc));
  return true;
}

bool MeshRowReader::quick_element(std::string_view text, ElementArrays& elements) {
  if (!fixed_columns(text)) return false;
  std::int64_t v[10] = {};
  for (std::size_t k = 0; k < 10; ++k) {
    const Quick q = quick_integer(column(text, columns_[k], columns_[k + 1]), v[k]);
    if (q == Quick::other || (k < 2 && q == Quick::blank) || v[k] < 0) return false;
  }
  elements.id.push_back(v[0]);
  elements.part.push_back(v[1]);
  const int corners = elements.nodes_per_element;
  elements.nodes.insert(elements.nodes.end(), v + 2, v + 2 + corners);
  if (corners == 4) {
    eight_node_shells_ |= (v[6] | v[7] | v[8] | v[9]) != 0;
    // A triangle repeats N3 as N4; a blank N4 after a given N3 means the same.
    if (elements.nodes.back() == 0) elements.nodes.back() = v[4];
    if (!elements.thickness.empty()) elements.thickness.insert(elements.thickness.end(), 4, 0.0);
  }
  return true;
}

bool MeshRowReader::add_node(const Line& line, const CardContext& context) {
  if (quick_node(line.text)) return false;
  static const CardSchema& schema = schema_card("NODE");
  Value v[6];
  bool uses_parameters = false;
  if (!read_row(line, schema, format_, context, slices_, v, uses_parameters)) return uses_parameters;
  if (blank(v[0])) {
    context.diagnostics->error(where(context, line, 1), "*NODE", "nid", "node id is blank", std::string(trim(line.text)));
    return uses_parameters;
  }
  const std::int64_t tc = as_int(v[4]), rc = as_int(v[5]);
  if (tc < 0 || tc > 7 || rc < 0 || rc > 7) {
    context.diagnostics->error(where(context, line, tc < 0 || tc > 7 ? slices_[4].column : slices_[5].column), "*NODE",
                               tc < 0 || tc > 7 ? "tc" : "rc", "constraint code must be 0..7",
                               std::string(trim(tc < 0 || tc > 7 ? slices_[4].text : slices_[5].text)));
    return uses_parameters;
  }
  NodeArrays& n = mesh_->nodes;
  n.id.push_back(as_int(v[0]));
  n.xyz.push_back(as_real(v[1]));
  n.xyz.push_back(as_real(v[2]));
  n.xyz.push_back(as_real(v[3]));
  n.tc.push_back(static_cast<std::int8_t>(tc));
  n.rc.push_back(static_cast<std::int8_t>(rc));
  return uses_parameters;
}

bool MeshRowReader::add_element(const Line& line, const CardContext& context, ElementArrays& elements) {
  static const CardSchema& schema = schema_card("ELEMENT_SHELL");
  const bool shell = elements.nodes_per_element == 4;
  const bool maybe_two_cards = !shell && (ten_node_format_ || solid_ids_pending_ || elements.size() == first_row_);
  if (!maybe_two_cards && quick_element(line.text, elements)) return false;
  const char* keyword = shell ? "*ELEMENT_SHELL" : "*ELEMENT_SOLID";
  bool uses_parameters = false;
  Value v[10];
  std::int64_t eid = 0, pid = 0;
  const Value* node_values = v + 2;
  if (!shell && (ten_node_format_ || (elements.size() == first_row_ && !solid_ids_pending_ &&
                                      !is_free_format(line.text) &&
                                      trim(line.text).size() <= 2 * static_cast<std::size_t>(field_width(8, format_))))) {
    // Two-card layout (LS-PrePost's "ten nodes format"): EID PID, then the node card.
    ten_node_format_ = true;
    if (!solid_ids_pending_) {
      if (read_row(line, solid_id_card(), format_, context, slices_, v, uses_parameters)) {
        if (blank(v[0]) || blank(v[1])) {
          context.diagnostics->error(where(context, line, blank(v[0]) ? 1 : slices_[1].column), keyword,
                                     blank(v[0]) ? "eid" : "pid", blank(v[0]) ? "element id is blank" : "part id is blank",
                                     std::string(trim(line.text)));
          return uses_parameters;
        }
        pending_eid_ = as_int(v[0]);
        pending_pid_ = as_int(v[1]);
        pending_line_ = line.number;
        solid_ids_pending_ = true;
      }
      return uses_parameters;
    }
    solid_ids_pending_ = false;
    if (!read_row(line, solid_node_card(), format_, context, slices_, v, uses_parameters)) return uses_parameters;
    eid = pending_eid_;
    pid = pending_pid_;
    node_values = v;
  } else {
    if (!read_row(line, schema, format_, context, slices_, v, uses_parameters)) return uses_parameters;
    if (blank(v[0]) || blank(v[1])) {
      context.diagnostics->error(where(context, line, blank(v[0]) ? 1 : slices_[1].column), keyword,
                                 blank(v[0]) ? "eid" : "pid", blank(v[0]) ? "element id is blank" : "part id is blank",
                                 std::string(trim(line.text)));
      return uses_parameters;
    }
    eid = as_int(v[0]);
    pid = as_int(v[1]);
  }
  // Connectivity is kept as given (0 where blank); whether an element has enough nodes is the
  // model's question, not the reader's. Negative labels cannot be node ids at all.
  const int corners = elements.nodes_per_element;
  for (int i = 0; i < corners; ++i)
    if (as_int(node_values[i]) < 0) {
      const FieldSlice& slice = slices_[static_cast<std::size_t>(node_values - v + i)];
      context.diagnostics->error(where(context, line, slice.column), keyword, std::string("n").append(std::to_string(i + 1)),
                                 "node id must not be negative", std::string(trim(slice.text)));
      return uses_parameters;
    }
  elements.id.push_back(eid);
  elements.part.push_back(pid);
  for (int i = 0; i < corners; ++i) elements.nodes.push_back(as_int(node_values[i]));
  if (shell) eight_node_shells_ |= (as_int(v[6]) | as_int(v[7]) | as_int(v[8]) | as_int(v[9])) != 0;
  // A triangle repeats N3 as N4; a blank N4 after a given N3 means the same.
  if (shell && elements.nodes.back() == 0) elements.nodes.back() = elements.nodes[elements.nodes.size() - 2];
  if (shell && !elements.thickness.empty()) elements.thickness.insert(elements.thickness.end(), 4, 0.0);
  return uses_parameters;
}

std::size_t append_thickness_shells(const KeywordBlock& block, ElementArrays& shells, const CardContext&) {
  std::size_t count = 0;
  if (shells.thickness.size() < 4 * shells.size()) shells.thickness.resize(4 * shells.size(), 0.0);
  for (std::size_t i = 0; i < block.cards.size(); ++i) {
    const CardRecord& row = block.cards[i];
    if (row.schema().field_index("eid") < 0) continue;
    shells.id.push_back(row.integer("eid"));
    shells.part.push_back(row.integer("pid"));
    for (const char* n : {"n1", "n2", "n3", "n4"}) shells.nodes.push_back(row.integer(n));
    if (shells.nodes.back() == 0) shells.nodes.back() = shells.nodes[shells.nodes.size() - 2];
    const bool has_thickness = i + 1 < block.cards.size() && block.cards[i + 1].schema().field_index("thic1") >= 0;
    for (const char* t : {"thic1", "thic2", "thic3", "thic4"})
      shells.thickness.push_back(has_thickness ? block.cards[i + 1].real(t) : 0.0);
    ++count;
  }
  return count;
}

}  // namespace keyword::detail
