#include "keyword/deck.hpp"

#include <cstring>

namespace keyword {
namespace {
constexpr std::size_t kChunkSize = std::size_t(1) << 20;
}

Deck::Deck() = default;

bool is_include_or_parameter(std::string_view name) {
  return name == "INCLUDE" || name == "INCLUDE_PATH" || name == "INCLUDE_PATH_RELATIVE" || name == "INCLUDE_TRANSFORM" ||
         name == "PARAMETER" ||
         name == "PARAMETER_LOCAL" || name == "PARAMETER_EXPRESSION" || name == "PARAMETER_EXPRESSION_LOCAL" ||
         name == "PARAMETER_DUPLICATION";
}

int Deck::add_file(SourceFile file) {
  files_.push_back(std::move(file));
  return static_cast<int>(files_.size()) - 1;
}

KeywordBlock& Deck::add_block(KeywordBlock block) {
  blocks_.push_back(std::move(block));
  return blocks_.back();
}

std::string_view Deck::store(std::string_view text) {
  if (text.empty()) return {};
  if (text.size() > kChunkSize / 4) {
    // Large text gets a chunk of its own, placed before the chunk being filled (which stays last).
    auto chunk = std::make_unique_for_overwrite<char[]>(text.size());
    std::memcpy(chunk.get(), text.data(), text.size());
    const char* data = chunk.get();
    text_chunks_.insert(text_chunks_.end() - (chunk_size_ > 0 ? 1 : 0), std::move(chunk));
    return {data, text.size()};
  }
  if (chunk_used_ + text.size() > chunk_size_) {
    text_chunks_.push_back(std::make_unique_for_overwrite<char[]>(kChunkSize));
    chunk_used_ = 0;
    chunk_size_ = kChunkSize;
  }
  char* destination = text_chunks_.back().get() + chunk_used_;
  std::memcpy(destination, text.data(), text.size());
  chunk_used_ += text.size();
  return {destination, text.size()};
}

std::vector<const KeywordBlock*> Deck::find(std::string_view name) const {
  std::vector<const KeywordBlock*> out;
  for (const auto& b : blocks_)
    if (b.name == name) out.push_back(&b);
  return out;
}

std::vector<const KeywordBlock*> Deck::find_schema(std::string_view base) const {
  std::vector<const KeywordBlock*> out;
  const KeywordSchema* wanted = SchemaRegistry::builtin().find(base);
  if (!wanted) return out;
  for (const auto& b : blocks_)
    if (b.resolved.schema == wanted) out.push_back(&b);
  return out;
}

std::string Deck::title() const {
  for (const auto& b : blocks_)
    if (b.name == "TITLE" && !b.cards.empty()) return b.cards.front().text("title");
  return {};
}

}  // namespace keyword
