#pragma once
// The deck model: every keyword block of every file in reading order, kept losslessly (header,
// cards, comments, original text) so that a deck can be written back unchanged, plus the parsed
// values of the keywords the schema knows and flat arrays for the mesh tables.
//
// Ownership: a Deck owns all its text and arrays; views (std::string_view, spans) it hands out are
// valid as long as the Deck is alive and not modified.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "keyword/parameters.hpp"
#include "keyword/schema.hpp"

namespace keyword {

/// Field widths in use: standard (8/10/16/20 as the card says), I10 (all fields at least 10) and
/// long (all fields at least 20).
enum class CardFormat : std::uint8_t { standard, i10, long_format };

/// The width a field of small-format width `width` has in `format`.
int field_width(int width, CardFormat format);

/// The keywords that bring in other files or define parameters, which a flattened deck replaces by
/// their effect: *INCLUDE, *INCLUDE_PATH(_RELATIVE), *INCLUDE_TRANSFORM, *PARAMETER(_LOCAL),
/// *PARAMETER_EXPRESSION(_LOCAL), *PARAMETER_DUPLICATION.
/// (The other include variants, *INCLUDE_BINARY and the like, are not followed, so they are not
/// among them.)
bool is_include_or_parameter(std::string_view name);

enum class LineKind : std::uint8_t { card, comment };

struct Line {
  std::string_view text;  ///< without line terminator; CR stripped
  int number = 0;         ///< 1-based line number in its file
  LineKind kind = LineKind::card;
};

struct SourceFile {
  std::string path;      ///< as opened (absolute or relative to the working directory)
  CardFormat format = CardFormat::standard;  ///< the format its blocks default to
  int parent = -1;       ///< including file index, -1 for the main file
  int instance = 0;      ///< parameter-visibility instance
  bool has_final_newline = true;
  /// Index into Deck::blocks() of the *INCLUDE_TRANSFORM that read this file, -1 for other
  /// files. A file included from a transformed one has -1 here and inherits its parent's.
  int include_transform = -1;
};

/// The mesh tables, structure of arrays, in reading order. Node coordinates are interleaved xyz.
struct NodeArrays {
  std::vector<std::int64_t> id;
  std::vector<double> xyz;  ///< 3 per node
  std::vector<std::int8_t> tc, rc;
  [[nodiscard]] std::size_t size() const { return id.size(); }
};

struct ElementArrays {
  int nodes_per_element = 4;  ///< 4 for shells (N3 = N4 for triangles), 8 for solids
  std::vector<std::int64_t> id, part;
  std::vector<std::int64_t> nodes;  ///< nodes_per_element per element; 0 where blank
  /// Shells only: 4 corner thicknesses per element from *ELEMENT_SHELL_THICKNESS, 0 meaning "from
  /// the section". Empty when no element of the deck carries its own thickness.
  std::vector<double> thickness;
  [[nodiscard]] std::size_t size() const { return id.size(); }
};

struct MeshArrays {
  NodeArrays nodes;
  ElementArrays shells{4, {}, {}, {}, {}};
  ElementArrays solids{8, {}, {}, {}, {}};
};

enum class MeshTable : std::uint8_t { none, nodes, shells, solids };

/// One keyword and everything that belongs to it: the comments before it, its header line, its
/// data lines (cards and interleaved comments), and what was parsed from them.
struct KeywordBlock {
  std::string name;         ///< upper case, without '*', suffix and trailing text: "PART"
  std::string header;       ///< the keyword line as read ("*NODE %"); rebuilt when empty
  CardFormat format = CardFormat::standard;
  bool format_suffix = false;  ///< the header carried '+', '-' or '%'
  int file = 0;             ///< index into Deck::files()
  int line = 0;             ///< line of the header
  std::vector<Line> preamble;  ///< comment lines right before the header
  std::vector<Line> lines;     ///< data lines; empty for mesh tables read without text
  bool has_text = true;        ///< `lines` hold the original text (false: synthesised block)
  bool verbatim = false;       ///< opaque (encrypted or unknown): always written back as read
  bool uses_parameters = false;
  ParameterScope parameter_scope;  ///< the parameters its references could see when it was read
  bool modified = false;       ///< changed after reading: the writer re-emits it canonically
  /// Its values carry the offsets, unit factors and transformation of the *INCLUDE_TRANSFORM its
  /// file was read through, so they differ from its text: a flattened deck writes the values, a
  /// write of its own file the text.
  bool transformed = false;
  ResolvedName resolved;       ///< schema and options; empty schema for unknown keywords
  std::vector<CardRecord> cards;  ///< parsed cards of known keywords, in order
  MeshTable table = MeshTable::none;
  std::size_t table_first = 0, table_count = 0;  ///< rows in Deck::mesh() for mesh tables

  [[nodiscard]] bool known() const { return resolved.schema != nullptr; }
};

class Deck {
 public:
  Deck();

  [[nodiscard]] const std::vector<SourceFile>& files() const { return files_; }
  [[nodiscard]] const std::vector<KeywordBlock>& blocks() const { return blocks_; }
  [[nodiscard]] std::vector<KeywordBlock>& blocks() { return blocks_; }
  [[nodiscard]] const MeshArrays& mesh() const { return mesh_; }
  [[nodiscard]] MeshArrays& mesh() { return mesh_; }
  [[nodiscard]] const ParameterTable& parameters() const { return parameters_; }
  [[nodiscard]] ParameterTable& parameters() { return parameters_; }
  /// The title from *TITLE, or empty.
  [[nodiscard]] std::string title() const;

  /// All blocks whose name is `name` (upper case, without '*'), in reading order.
  [[nodiscard]] std::vector<const KeywordBlock*> find(std::string_view name) const;
  /// Blocks of known keywords whose schema base name is `base` (e.g. "SECTION_SHELL" also finds
  /// *SECTION_SHELL_TITLE).
  [[nodiscard]] std::vector<const KeywordBlock*> find_schema(std::string_view base) const;

  // Building (used by the reader and by tools that create decks).
  int add_file(SourceFile file);
  SourceFile& file(int index) { return files_.at(static_cast<std::size_t>(index)); }
  KeywordBlock& add_block(KeywordBlock block);
  /// Copies `text` into storage the deck owns and returns a view of it.
  std::string_view store(std::string_view text);

 private:
  std::vector<SourceFile> files_;
  std::vector<KeywordBlock> blocks_;
  MeshArrays mesh_;
  ParameterTable parameters_;
  std::vector<std::unique_ptr<char[]>> text_chunks_;  // stable storage behind Line::text
  std::size_t chunk_used_ = 0, chunk_size_ = 0;
};

}  // namespace keyword
