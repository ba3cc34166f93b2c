#pragma once
// A run's results folder is the run's alone. Each run lists the files it writes there in a
// manifest (kManifestName: one file name per line, written before the files themselves, so that
// a run stopped at any moment has one); the next run into the folder removes exactly those files
// and nothing else. Results an earlier run left without a manifest (copied in, or from a version
// that wrote none) are not removed unless the user says so (`--overwrite`): the new run refuses
// rather than leave stale histories beside fresh ones.
//
// Ownership: plain functions on paths; no state. Under MPI only rank 0 calls them, before any
// rank writes into the folder.

#include <filesystem>
#include <string>
#include <vector>

namespace solver {

/// The manifest's file name, inside the results folder.
inline constexpr const char* kManifestName = "manifest.txt";

/// The names of the files a run writes (solver/README.md says what each holds); besides them the
/// field output: fields.h5 / .xdmf and, per meso domain, fields_meso_<id>.h5 / .xdmf.
namespace run_file {
inline constexpr const char *messages = "messages.log", *glstat = "glstat.csv", *nodout = "nodout.csv", *bndout = "bndout.csv",
                            *domains = "domains.csv", *jntforc = "jntforc.csv";
}

/// Whether `name` (a file name, no folder) is one a run writes: messages.log, the histories
/// (glstat.csv, nodout.csv, bndout.csv, domains.csv, jntforc.csv), the fields (fields.h5,
/// fields.xdmf, fields_meso_<id>.h5 / .xdmf, their temporary twins) or the manifest.
bool is_run_output(const std::string& name);

struct FolderPreparation {
  bool ok = true;
  std::string error;                 ///< why the folder cannot take the run (ok false)
  std::vector<std::string> removed;  ///< file names of the earlier run removed
};

/// Makes `folder` ready for a run: creates it when missing; removes the files an earlier run's
/// manifest lists (plain file names only, never a path out of the folder) and the manifest;
/// without a manifest, removes the files is_run_output() names when `overwrite` is set, and
/// refuses (ok false, the files named) when it is not. Nothing else in the folder is touched.
FolderPreparation prepare_results_folder(const std::filesystem::path& folder, bool overwrite);

/// Writes `folder`'s manifest: `names` (file names inside it), one per line after a comment line
/// naming what the file is. Throws std::runtime_error when it cannot be written.
void write_manifest(const std::filesystem::path& folder, const std::vector<std::string>& names);

}  // namespace solver
