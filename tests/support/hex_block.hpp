#pragma once
// A block of hexahedra as *NODE and *ELEMENT_SOLID text for the verification decks.

#include <functional>
#include <string>

#include "deck_text.hpp"

namespace test_support {

// A block of nx x ny x nz hexahedra of edge h from the corner (x0, y0, z0) (default the origin);
// node (i, j, k) has the id (k (ny + 1) + j) (nx + 1) + i + first_node, the elements ids from
// first_element in the same order, element (i, j, k) the part part_of(i, j, k).
struct Block {
  int nx, ny, nz;
  double h;
  double x0 = 0.0, y0 = 0.0, z0 = 0.0;
  int first_node = 1, first_element = 1;
  [[nodiscard]] int node(int i, int j, int k) const { return (k * (ny + 1) + j) * (nx + 1) + i + first_node; }
  [[nodiscard]] int nodes() const { return (nx + 1) * (ny + 1) * (nz + 1); }
  [[nodiscard]] std::string mesh(const std::function<int(int, int, int)>& part_of) const {
    std::string d = "*NODE\n";
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
          d += ifield(node(i, j, k), 8) + field(x0 + i * h, 16) + field(y0 + j * h, 16) + field(z0 + k * h, 16) + "\n";
    d += "*ELEMENT_SOLID\n";
    int id = first_element;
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
