#pragma once
// Where the tools find the files they read at run time (the joint database, the report's plot
// script): an environment variable, else the installed data folder beside the running executable
// (<prefix>/bin/../share/twoscale), else, for an executable of the build tree, the source tree.

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace installation {

/// A file or folder read at run time, and the places it may be.
struct InstalledItem {
  std::string what;                   ///< for messages: "the joint database"
  std::string holds;                  ///< what a usable place is, for messages: "a folder of *.toml files"
  std::string variable;               ///< environment variable that, when set, is the only place looked in
  std::filesystem::path installed;    ///< relative to the installed data folder: "joint_database"
  std::filesystem::path build_tree;   ///< where the build tree's executables find it (absolute)
  std::function<bool(const std::filesystem::path&)> usable;  ///< whether a place holds the item
};

/// No usable place: the message names the item, every place looked in and the variable.
class NotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The variable's value when it is set (and then only it), else the installed location, else the
/// build tree's when the running executable is one of the build tree's. Throws NotFound.
[[nodiscard]] std::filesystem::path locate(const InstalledItem& item);

/// The folder of the running executable (/proc/self/exe's); empty when it cannot be read.
[[nodiscard]] std::filesystem::path executable_folder();

/// A usable test for InstalledItem: a folder holding at least one file ending in `extension`.
[[nodiscard]] bool folder_has_files_ending(const std::filesystem::path& folder, const std::string& extension);

}  // namespace installation
