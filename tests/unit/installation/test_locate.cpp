// Where the tools find their run-time files: the environment variable alone when it is set, else
// the installed place beside the executable, else the build tree's (these tests run from the
// build tree's bin folder); when none holds the item, a message naming every place and the variable.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "installation/locate.hpp"
#include "../../support/deck_test_support.hpp"

namespace fs = std::filesystem;
using installation::InstalledItem;

namespace {

constexpr const char* kVariable = "TWOSCALE_LOCATE_TEST_FOLDER";

// Sets the test's variable for one test (unset: nullptr) and unsets it at the end.
class ScopedVariable {
 public:
  explicit ScopedVariable(const char* value) {
    if (value) ::setenv(kVariable, value, 1);
    else ::unsetenv(kVariable);
  }
  ~ScopedVariable() { ::unsetenv(kVariable); }
  ScopedVariable(const ScopedVariable&) = delete;
  ScopedVariable& operator=(const ScopedVariable&) = delete;
};

InstalledItem item(const fs::path& build_tree) {
  return {"the test data", "a folder of *.dat files", kVariable, "locate_test_data", build_tree,
          [](const fs::path& folder) { return installation::folder_has_files_ending(folder, ".dat"); }};
}

std::string not_found_message(const InstalledItem& what) {
  try {
    (void)installation::locate(what);
  } catch (const installation::NotFound& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Locate, TheVariableWinsOverTheBuildTree) {
  keyword::testing::TempDir build_tree, chosen;
  build_tree.write("a.dat", "");
  chosen.write("b.dat", "");
  ScopedVariable variable(chosen.path().c_str());
  EXPECT_EQ(installation::locate(item(build_tree.path())), chosen.path());
}

TEST(Locate, AVariableThatHoldsNothingIsTheOnlyPlaceNamed) {
  keyword::testing::TempDir build_tree, empty;
  build_tree.write("a.dat", "");
  empty.write("notes.txt", "");  // not a .dat file
  ScopedVariable variable(empty.path().c_str());
  const std::string message = not_found_message(item(build_tree.path()));
  EXPECT_EQ(message, "the test data (a folder of *.dat files) not found; looked in:\n  " + empty.path().string() + " (" + kVariable +
                         ")\nset " + kVariable + " to a folder of *.dat files");
}

TEST(Locate, TheBuildTreesExecutablesFallBackToTheBuildTree) {
  keyword::testing::TempDir build_tree;
  build_tree.write("a.dat", "");
  ScopedVariable variable(nullptr);
  EXPECT_EQ(installation::locate(item(build_tree.path())), build_tree.path());
}

TEST(Locate, NothingFoundNamesTheInstalledPlaceThenTheBuildTreeAndTheVariable) {
  keyword::testing::TempDir build_tree;
  ScopedVariable variable(nullptr);
  const fs::path installed = (installation::executable_folder() / ".." / "share" / "twoscale" / "locate_test_data").lexically_normal();
  const std::string message = not_found_message(item(build_tree.path()));
  EXPECT_EQ(message, "the test data (a folder of *.dat files) not found; looked in:\n  " + installed.string() + " (installed, beside " +
                         installation::executable_folder().string() + ")\n  " + build_tree.path().string() +
                         " (the build tree's)\nset " + kVariable + " to a folder of *.dat files");
}

TEST(Locate, AFolderHoldsFilesOfAnExtensionOnlyWhenOneIsAFile) {
  keyword::testing::TempDir folder;
  EXPECT_FALSE(installation::folder_has_files_ending(folder.path(), ".dat"));
  fs::create_directories(folder.path() / "sub.dat");
  EXPECT_FALSE(installation::folder_has_files_ending(folder.path(), ".dat"));
  folder.write("x.dat", "");
  EXPECT_TRUE(installation::folder_has_files_ending(folder.path(), ".dat"));
  EXPECT_FALSE(installation::folder_has_files_ending(folder.path() / "missing", ".dat"));
}
