#pragma once
// Keyword text of the cards the particle verification decks share: an SPG section, a part, steel.

#include <string>

#include "deck_text.hpp"

namespace test_support {

constexpr double steel_density = 7.85e-3, steel_modulus = 210000.0, steel_poisson = 0.3;  // g/mm^3, MPa

/// *SECTION_SOLID_SPG `secid` (ELFORM 47, ITB 3) with DX = DY = DZ = `dilation`, the KERNEL and
/// SMSTEP given (0: its default) and FS `fs` (IDAM 1).
inline std::string spg_section(int secid, double dilation, int kernel, int smstep, double fs) {
  return "*SECTION_SOLID_SPG\n" + ifield(secid) + ifield(47) + "\n" + field(dilation) + field(dilation) + field(dilation) +
         ifield(0) + ifield(kernel) + field(0.0) + ifield(smstep) + "\n" + ifield(1) + field(fs) + field(0.0) + ifield(3) + "\n";
}

/// *PART `pid` of section `secid` and material `mid`.
inline std::string part(int pid, int secid, int mid) {
  return "*PART\npart " + std::to_string(pid) + "\n" + ifield(pid) + ifield(secid) + ifield(mid) + "\n";
}

/// *MAT_PLASTIC_KINEMATIC `mid`: steel with the yield stress and tangent modulus given (MPa).
inline std::string steel(int mid, double yield, double tangent) {
  return "*MAT_PLASTIC_KINEMATIC\n" + ifield(mid) + field(steel_density) + field(steel_modulus) + field(steel_poisson) +
         field(yield) + field(tangent) + "\n";
}

}  // namespace test_support
