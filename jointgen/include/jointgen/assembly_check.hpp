#pragma once
// `jointgen check OUT`: re-verifies a deck jointgen wrote, as it stands now. Reads OUT with every
// include (keyword errors are input errors) and its report, and checks that
//  - OUT is the master deck its report describes (not edited since, no include missing);
//  - no node or element id is defined twice across the user's deck and the joints, and no two
//    meso domains overlap (deck_domains.hpp);
//  - every realized joint's file is there, its meso domain is in the deck and so are the first
//    and last of its recorded node and solid ids;
//  - the flange search, run again on the user's deck as it is now (with the tolerance and angle
//    the joints were made with), finds the same sheets for every realized joint.
//
// Ownership: returns its findings by value. Units: the deck's.

#include <filesystem>
#include <string>
#include <vector>

#include "database/joint_database.hpp"

namespace jointgen {

struct CheckResult {
  std::vector<std::string> input_errors;  ///< OUT or its report cannot be read (exit 2)
  std::vector<std::string> problems;      ///< what no longer holds (exit 1), one line each
  std::size_t joints_checked = 0;
};

CheckResult check_assembly(const std::filesystem::path& out, const database::JointDatabase& joints);

}  // namespace jointgen
