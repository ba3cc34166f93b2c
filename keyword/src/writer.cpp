#include "keyword/writer.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include "keyword/card_parser.hpp"
#include "keyword/fortran_number.hpp"

namespace keyword {
namespace {

void pad_left(std::string& out, std::string_view text, int width) {
  for (int i = static_cast<int>(text.size()); i < width; ++i) out += ' ';
  out += text;
}

void pad_right(std::string& out, std::string_view text, int width) {
  out += text;
  for (int i = static_cast<int>(text.size()); i < width; ++i) out += ' ';
}

void trim_trailing(std::string& s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
}

std::string integer_text(std::int64_t v) { return std::to_string(v); }

// The narrowest format at least as wide as `format` in which every integer of the block fits.
CardFormat format_fitting(const KeywordBlock& block, const Deck& deck, CardFormat format) {
  auto fits = [](std::int64_t v, int width) { return static_cast<int>(integer_text(v).size()) <= width; };
  auto widest_needed = [&](std::int64_t v, int width, CardFormat f) {
    if (fits(v, field_width(width, f))) return f;
    if (f == CardFormat::standard && fits(v, field_width(width, CardFormat::i10))) return CardFormat::i10;
    return CardFormat::long_format;
  };
  auto widen = [](CardFormat a, CardFormat b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; };
  CardFormat result = format;
  if (block.table != MeshTable::none && block.cards.empty()) {
    // Mesh rows are all 8-wide integers: the extreme values decide.
    std::int64_t lo = 0, hi = 0;
    auto take = [&](std::int64_t v) { lo = std::min(lo, v), hi = std::max(hi, v); };
    const MeshArrays& m = deck.mesh();
    const std::size_t first = block.table_first, last = block.table_first + block.table_count;
    if (block.table == MeshTable::nodes) {
      for (std::size_t r = first; r < last; ++r) take(m.nodes.id[r]);
    } else {
      const ElementArrays& e = block.table == MeshTable::shells ? m.shells : m.solids;
      const std::size_t n = static_cast<std::size_t>(e.nodes_per_element);
      for (std::size_t r = first; r < last; ++r) {
        take(e.id[r]), take(e.part[r]);
        for (std::size_t k = 0; k < n; ++k) take(e.nodes[r * n + k]);
      }
    }
    return widen(widest_needed(lo, 8, result), widest_needed(hi, 8, result));
  }
  for (const CardRecord& c : block.cards)
    for (const auto& [field, reference] : c.references())
      if (static_cast<int>(reference.size()) > field_width(c.schema().fields[static_cast<std::size_t>(field)].width, result))
        result = CardFormat::long_format;  // "-&thickness" needs more than 10 columns
  for (const CardRecord& c : block.cards)
    for (std::size_t i = 0; i < c.values().size(); ++i)
      if (auto* v = std::get_if<std::int64_t>(&c.values()[i])) result = widen(result, widest_needed(*v, c.schema().fields[i].width, result));
  return result;
}

class DeckWriter {
 public:
  DeckWriter(const Deck& deck, const WriteOptions& options) : deck_(deck), options_(options) {}

  std::string run() {
    if (options_.flatten) {
      write_flat();
    } else {
      write_file(options_.file);
      const auto& files = deck_.files();
      const auto f = static_cast<std::size_t>(options_.file);
      if (f < files.size() && !files[f].has_final_newline && !out_.empty()) out_.pop_back();
    }
    return std::move(out_);
  }

 private:
  void write_file(int file) {
    const CardFormat default_format = deck_.files().empty() ? CardFormat::standard
                                                            : deck_.files()[static_cast<std::size_t>(file)].format;
    for (const KeywordBlock& b : deck_.blocks())
      if (b.file == file) write_block(b, default_format);
  }

  // Blocks are written against the main file's format (its *KEYWORD line comes first); blocks of
  // included files in another format carry a suffix.
  void write_flat() {
    const CardFormat main_format = deck_.files().empty() ? CardFormat::standard : deck_.files().front().format;
    bool keyword_written = false;
    const KeywordBlock* last_end = nullptr;
    for (const KeywordBlock& b : deck_.blocks()) {
      const std::string& n = b.name;
      if (n == "KEYWORD") {
        if (!keyword_written && b.file == 0) write_block(b, main_format);
        keyword_written = true;
        continue;
      }
      if (n == "END") {
        if (b.file == 0) last_end = &b;
        continue;
      }
      if (is_include_or_parameter(n)) continue;
      if (!keyword_written) {
        out_ += main_format == CardFormat::long_format ? "*KEYWORD LONG=Y\n"
                : main_format == CardFormat::i10        ? "*KEYWORD I10=Y\n"
                                                        : "*KEYWORD\n";
        keyword_written = true;
      }
      write_block(b, main_format);
    }
    if (last_end) write_block(*last_end, main_format);
    else out_ += "*END\n";
  }

  static const char* suffix(CardFormat format) {
    return format == CardFormat::long_format ? " +" : format == CardFormat::i10 ? " %" : " -";
  }

  bool canonical(const KeywordBlock& b) const {
    if (b.verbatim || b.name.empty()) return false;
    if (!b.known() && b.table == MeshTable::none) return false;
    // Values with an include's transform applied: the flattened deck needs them, the include's
    // own file its text (its *INCLUDE_TRANSFORM still applies the transform when read again).
    if (b.transformed) return options_.flatten || !b.has_text;
    if (!b.has_text || b.modified) return true;
    if (options_.style == WriteOptions::Style::preserve) return false;
    // Mesh arrays hold values, not references: keep such tables as read unless flattening.
    if (b.table != MeshTable::none && b.cards.empty() && b.uses_parameters && !options_.flatten) return false;
    return true;
  }

  void write_block(const KeywordBlock& b, CardFormat default_format) {
    const bool rewrite = canonical(b);
    for (const Line& c : b.preamble)
      if (!(rewrite && c.text.starts_with("$#"))) line(c.text);
    if (!rewrite) {
      if (!b.header.empty()) {
        // A block read in another format than the file it now sits in keeps it through a suffix.
        if (!b.name.empty() && b.name != "KEYWORD" && b.name != "END" && !b.format_suffix && b.format != default_format)
          line(std::string(b.header) + suffix(b.format));
        else
          line(b.header);
      }
      for (const Line& l : b.lines) {
        if (options_.flatten && b.uses_parameters && l.kind == LineKind::card) line(substitute_references(deck_, b, l.text));
        else line(l.text);
      }
      return;
    }
    const CardFormat format = format_fitting(b, deck_, b.format);
    std::string header = "*" + b.name;
    if (format != default_format) header += suffix(format);
    line(header);
    if (b.table != MeshTable::none && b.cards.empty()) write_mesh(b, format);
    else write_cards(b, format);
  }

  // Comments of `b` that come before source line `before` and were not written yet.
  void comments_before(const KeywordBlock& b, std::size_t& next_line, int before) {
    for (; next_line < b.lines.size(); ++next_line) {
      const Line& l = b.lines[next_line];
      if (before > 0 && l.number >= before) break;
      if (l.kind == LineKind::comment && !l.text.starts_with("$#")) line(l.text);
    }
  }

  void write_cards(const KeywordBlock& b, CardFormat format) {
    std::size_t next_line = 0;
    // A `$#` header before the first card of each layout: tables of pairs (parts, thickness
    // shells) are not doubled in size by repeated headers.
    std::vector<const CardSchema*> headed;
    for (const CardRecord& c : b.cards) {
      comments_before(b, next_line, c.line());
      if (std::find(headed.begin(), headed.end(), &c.schema()) == headed.end()) {
        line(format_card_header(c.schema(), format));
        headed.push_back(&c.schema());
      }
      line(format_card(c, format, options_.flatten));
    }
    comments_before(b, next_line, 0);
  }

  void write_mesh(const KeywordBlock& b, CardFormat format) {
    const MeshArrays& m = deck_.mesh();
    const bool nodes = b.table == MeshTable::nodes;
    const ElementArrays& e = b.table == MeshTable::shells ? m.shells : m.solids;
    const CardSchema& schema = SchemaRegistry::builtin().find(nodes ? "NODE" : "ELEMENT_SHELL")->cards.front();
    line(format_card_header(schema, format));
    // Map source card lines to rows so that comments inside the table stay where they were.
    std::size_t n_card_lines = 0;
    for (const Line& l : b.lines)
      if (l.kind == LineKind::card && !is_blank(l.text)) ++n_card_lines;
    const std::size_t lines_per_row = (b.table_count > 0 && n_card_lines == 2 * b.table_count) ? 2 : 1;
    std::size_t row = 0, card_lines_seen = 0;
    std::string text;
    auto emit_row = [&](std::size_t r) {
      text.clear();
      const int iw = field_width(8, format), rw = field_width(16, format);
      if (nodes) {
        pad_left(text, integer_text(m.nodes.id[r]), iw);
        for (int k = 0; k < 3; ++k) pad_left(text, format_real(m.nodes.xyz[3 * r + static_cast<std::size_t>(k)], rw), rw);
        pad_left(text, integer_text(m.nodes.tc[r]), iw);
        pad_left(text, integer_text(m.nodes.rc[r]), iw);
      } else {
        pad_left(text, integer_text(e.id[r]), iw);
        pad_left(text, integer_text(e.part[r]), iw);
        for (int k = 0; k < e.nodes_per_element; ++k) {
          // Written even when 0: a short solid row would read as the ten-node layout's id card.
          pad_left(text, integer_text(e.nodes[r * static_cast<std::size_t>(e.nodes_per_element) + static_cast<std::size_t>(k)]), iw);
        }
      }
      trim_trailing(text);
      line(text);
    };
    const std::size_t end = b.table_first + b.table_count;
    for (const Line& l : b.lines) {
      if (l.kind == LineKind::comment) {
        if (!l.text.starts_with("$#")) line(l.text);
      } else if (!is_blank(l.text) && ++card_lines_seen % lines_per_row == 0 && b.table_first + row < end) {
        emit_row(b.table_first + row++);
      }
    }
    for (; b.table_first + row < end; ++row) emit_row(b.table_first + row);  // rows without kept text
  }

  void line(std::string_view text) {
    out_ += text;
    out_ += '\n';
  }

  const Deck& deck_;
  const WriteOptions& options_;
  std::string out_;
};

}  // namespace

std::string substitute_references(const Deck& deck, const KeywordBlock& block, std::string_view text) {
  std::string s(text);
  const std::size_t width = block.format == CardFormat::long_format ? 20 : 10;
  const bool free_format = is_free_format(s);
  auto separator = [&](std::size_t p) { return s[p] == ' ' || s[p] == ',' || s[p] == '\t'; };
  for (std::size_t p = s.find('&'); p != std::string::npos; p = s.find('&', p + 1)) {
    const bool negate = p > 0 && s[p - 1] == '-';
    const std::size_t start = negate ? p - 1 : p;
    if (start > 0 && !separator(start - 1)) continue;  // not at a field start ("R&D")
    std::size_t end = p + 1;
    while (end < s.size() && (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '_')) ++end;
    const Parameter* param = deck.parameters().find(std::string_view(s).substr(p + 1, end - p - 1), block.parameter_scope);
    if (!param) continue;
    std::string value;
    if (auto* d = std::get_if<double>(&param->value)) value = format_real(negate ? -*d : *d, static_cast<int>(width));
    else if (auto* i = std::get_if<std::int64_t>(&param->value)) value = integer_text(negate ? -*i : *i);
    else value = std::get<std::string>(param->value);
    if (free_format) {
      s.replace(start, end - start, value);
      p = start + value.size() - 1;
      continue;
    }
    // The field the reference sits in; text before the reference inside that field is kept.
    std::size_t field_start = (start / width) * width;
    std::size_t left = start;
    while (left > field_start && s[left - 1] == ' ') --left;
    if (left > field_start) field_start = left;
    const std::size_t field_end = std::max((start / width + 1) * width, end);
    std::string field;
    pad_left(field, value, static_cast<int>(field_end - field_start));
    if (s.size() < field_end) s.resize(field_end, ' ');
    s.replace(field_start, field_end - field_start, field);
    p = field_end - 1;
  }
  trim_trailing(s);
  return s;
}

std::string format_card(const CardRecord& card, CardFormat format, bool flatten) {
  std::string out;
  const auto& fields = card.schema().fields;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const int w = field_width(fields[i].width, format);
    const Value& v = card.values()[i];
    std::string text;
    if (!flatten) {
      for (const auto& [index, reference] : card.references())
        if (index == static_cast<int>(i)) text = reference;
    }
    if (text.empty()) {
      if (auto* n = std::get_if<std::int64_t>(&v)) text = integer_text(*n);
      else if (auto* d = std::get_if<double>(&v)) text = format_real(*d, w);
      else if (auto* s = std::get_if<std::string>(&v)) text = *s;
    }
    if (fields[i].type == FieldType::text && !std::holds_alternative<std::monostate>(v) && text.size() <= static_cast<std::size_t>(w) &&
        i + 1 == fields.size())
      out += text;  // a trailing text field (title, heading) is written as is, left-aligned
    else if (fields[i].type == FieldType::text)
      pad_right(out, text, w);
    else
      pad_left(out, text, w);
  }
  trim_trailing(out);
  return out;
}

std::string format_card_header(const CardSchema& card, CardFormat format) {
  std::string out = "$#";
  for (std::size_t i = 0; i < card.fields.size(); ++i) {
    int w = field_width(card.fields[i].width, format) - (i == 0 ? 2 : 0);
    std::string name = card.fields[i].name;
    if (static_cast<int>(name.size()) > w) name.resize(static_cast<std::size_t>(w > 0 ? w : 0));
    pad_left(out, name, w);
  }
  trim_trailing(out);
  return out;
}

std::string write_deck(const Deck& deck, const WriteOptions& options) { return DeckWriter(deck, options).run(); }

void write_deck_file(const Deck& deck, const std::string& path, const WriteOptions& options) {
  namespace fs = std::filesystem;
  const std::string text = write_deck(deck, options);
  std::error_code ec;
  // Through a symbolic link, the file it points at is replaced, not the link.
  fs::path target(path);
  if (fs::is_symlink(target, ec)) target = fs::weakly_canonical(target, ec);
  std::string name = target.filename().string();
  name.insert(0, 1, '.').append(".tmp").append(std::to_string(::getpid()));
  const fs::path temporary = target.parent_path() / name;
  std::FILE* f = std::fopen(temporary.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot create " + temporary.string() + ": " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 &&
                       ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": write failed (disk full?)");
  }
  // An existing file keeps its permissions.
  if (const auto status = fs::status(target, ec); !ec && fs::exists(status))
    fs::permissions(temporary, status.permissions(), ec);
  fs::rename(temporary, target, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot rename " + temporary.string() + ": " + ec.message());
  }
}

}  // namespace keyword
