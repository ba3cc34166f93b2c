#pragma once
// The files a deck was read from, asked the question a tool asks before it writes: would this
// output replace one of them? A tool must not write over its own input, nor over a file its
// input includes (the user's mesh replaced by the tool's output).

#include <filesystem>
#include <string>
#include <vector>

#include "keyword/deck.hpp"

namespace keyword {

/// The path (as the deck opened it) of the file of `deck` that `target` names: the main file or
/// any include it read, however the path is spelled (relative, through "..", a symbolic link or
/// a hard link). Empty when `target` is none of them, or does not exist.
std::string deck_file_at(const Deck& deck, const std::filesystem::path& target);

/// The files of `deck` (as the deck opened them) that lie inside `folder`, at any depth; empty
/// when there are none or `folder` does not exist.
std::vector<std::string> deck_files_under(const Deck& deck, const std::filesystem::path& folder);

}  // namespace keyword
