#pragma once
// A block of hexahedra as *NODE and *ELEMENT_SOLID text for the verification decks.

#include <functional>
#include <string>

#include "deck_text.hpp"

namespace test_support {

// A block of nx x ny x nz hexahedra of edge h from the origin; node (i, j, k) has the id
// (k (ny + 1) + j) (nx + 1) + i + 1, element (i, j, k) the part part_of(i, j, k).
struct Block {
  int nx, ny, nz;
  double h;
  [[nodiscard]] int node(int i, int j, int k) const { return (k * (ny + 1) + j) * (nx + 1) + i + 1; }
  [[nodiscard]] int nodes() const { return (nx + 1) * (ny + 1) * (nz + 1); }
  [[nodiscard]] std::string mesh(const std::function<int(int, int, int)>& part_of) const {
    std::string d = "*NODE\n";
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) d += ifield(node(i, j, k), 8) + field(i * h, 16) + field(j * h, 16) + field(k * h, 16) + "\n";
    d += "*ELEMENT_SOLID\n";
    int id = 1;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          d += ifield(id++, 8) + ifield(part_of(i, j, k), 8);
          for (int face = 0; face < 2; ++face)
            d += ifield(node(i, j, k + face), 8) + ifield(node(i + 1, j, k + face), 8) + ifield(node(i + 1, j + 1, k + face), 8) +
                 ifield(node(i, j + 1, k + face), 8);
          d += "\n";
        }
    return d;
  }
};

}  // namespace test_support
