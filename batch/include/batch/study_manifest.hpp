#pragma once
// DIR/cases.json: the study as the batch resolved it (base inputs, crush settings, joint names and
// every case with its resolution, end time, speed, joints and parameters), written when a batch
// starts. `twoscale report DIR` and report.py read it back, so that a report needs nothing but
// DIR. Units as in study.hpp (ms, mm/ms). Ownership: plain values.

#include <filesystem>
#include <string>

#include "batch/study.hpp"

namespace batch {

/// One case's definition as resolved, as canonical JSON text (keys sorted): what its inputs hash
/// starts from.
[[nodiscard]] std::string case_definition_text(const CaseDefinition& c);

/// Writes `study` to `folder`/cases.json (through a temporary name). Returns "" or what went wrong.
[[nodiscard]] std::string write_manifest(const Study& study, const std::filesystem::path& folder);

/// Reads `folder`/cases.json back. Returns "" or what is wrong (then `study` is unusable).
[[nodiscard]] std::string read_manifest(const std::filesystem::path& folder, Study& study);

/// `folder`/cases.json.
[[nodiscard]] std::filesystem::path manifest_path(const std::filesystem::path& folder);

}  // namespace batch
