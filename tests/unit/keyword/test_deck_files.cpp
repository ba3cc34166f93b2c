// deck_file_at / deck_files_under: the question a tool asks before it writes an output.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../../support/deck_test_support.hpp"
#include "keyword/deck_files.hpp"
#include "keyword/reader.hpp"

namespace {

using namespace keyword;
namespace fs = std::filesystem;

// main.k includes mesh/part.k, which includes nodes.k beside it.
struct IncludingDeck {
  keyword::testing::TempDir dir;
  Deck deck;
  IncludingDeck() {
    fs::create_directories(dir.path() / "mesh");
    std::ofstream(dir.path() / "main.k") << "*KEYWORD\n*INCLUDE\nmesh/part.k\n*END\n";
    std::ofstream(dir.path() / "mesh" / "part.k") << "*KEYWORD\n*INCLUDE\nnodes.k\n*END\n";
    std::ofstream(dir.path() / "mesh" / "nodes.k") << "*KEYWORD\n*NODE\n       1             0.0             0.0             0.0\n*END\n";
    std::ofstream(dir.path() / "other.k") << "*KEYWORD\n*END\n";
    Diagnostics d;
    deck = read_deck((dir.path() / "main.k").string(), d);
    EXPECT_FALSE(d.has_errors());
    EXPECT_EQ(deck.files().size(), 3u);
  }
};

TEST(DeckFiles, AnIncludeTwoLevelsDownIsFoundHoweverItsPathIsSpelled) {
  IncludingDeck t;
  const fs::path nodes = t.dir.path() / "mesh" / "nodes.k";
  EXPECT_FALSE(deck_file_at(t.deck, nodes).empty());
  EXPECT_FALSE(deck_file_at(t.deck, t.dir.path() / "mesh" / ".." / "mesh" / "nodes.k").empty());
  EXPECT_FALSE(deck_file_at(t.deck, t.dir.path() / "main.k").empty());
  fs::create_symlink(nodes, t.dir.path() / "link.k");
  EXPECT_FALSE(deck_file_at(t.deck, t.dir.path() / "link.k").empty()) << "a link to an include is the include";
  fs::create_hard_link(nodes, t.dir.path() / "hard.k");
  EXPECT_FALSE(deck_file_at(t.deck, t.dir.path() / "hard.k").empty()) << "so is a hard link";
}

TEST(DeckFiles, AFileTheDeckDidNotReadIsNotOneOfItsFiles) {
  IncludingDeck t;
  EXPECT_TRUE(deck_file_at(t.deck, t.dir.path() / "other.k").empty());
  EXPECT_TRUE(deck_file_at(t.deck, t.dir.path() / "missing.k").empty());
}

TEST(DeckFiles, TheFilesInsideAFolderAreListedAtAnyDepth) {
  IncludingDeck t;
  EXPECT_EQ(deck_files_under(t.deck, t.dir.path() / "mesh").size(), 2u);
  EXPECT_EQ(deck_files_under(t.deck, t.dir.path()).size(), 3u);
  fs::create_directories(t.dir.path() / "results");
  EXPECT_TRUE(deck_files_under(t.deck, t.dir.path() / "results").empty());
  EXPECT_TRUE(deck_files_under(t.deck, t.dir.path() / "absent").empty());
  // A folder whose name begins as the include folder's does is another folder.
  fs::create_directories(t.dir.path() / "mesh2");
  EXPECT_TRUE(deck_files_under(t.deck, t.dir.path() / "mesh2").empty());
}

}  // namespace
