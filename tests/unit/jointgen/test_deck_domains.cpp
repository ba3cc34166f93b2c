// domains_in_deck: the room the deck's meso domains take, by hand: a unit cube of one hexahedron
// (centre (0.5, 0.5, 0.5), its corners sqrt(3)/2 from it) and a second one 10 mm along x.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "jointgen/deck_domains.hpp"
#include "keyword/reader.hpp"

namespace {

std::string cube(int first_node, int element, int part, double x0) {
  std::string s = "*NODE\n";
  for (int c = 0; c < 8; ++c) {
    char row[80];
    std::snprintf(row, sizeof row, "%8d%16g%16g%16g\n", first_node + c, x0 + ((c % 4 == 1 || c % 4 == 2) ? 1.0 : 0.0),
                  c % 4 >= 2 ? 1.0 : 0.0, c < 4 ? 0.0 : 1.0);
    s += row;
  }
  char row[120];
  std::snprintf(row, sizeof row, "*ELEMENT_SOLID\n%8d%8d%8d%8d%8d%8d%8d%8d%8d%8d\n", element, part, first_node, first_node + 1, first_node + 2,
                first_node + 3, first_node + 4, first_node + 5, first_node + 6, first_node + 7);
  return s + row;
}

TEST(DeckDomains, EachMesoDomainIsTheSphereRoundItsSolids) {
  const std::string text = "*KEYWORD\n" + cube(1, 1, 5, 0.0) + cube(11, 2, 6, 10.0) +
                           "*SET_PART_LIST\n         1\n         5\n*SET_PART_LIST\n         2\n         6\n"
                           "*TWOSCALE_MESO_DOMAIN\n         7         1\n*TWOSCALE_MESO_DOMAIN\n         8         2\n"
                           "*TWOSCALE_MESO_DOMAIN\n         9        99\n*END\n";
  keyword::Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck_text(text, "/tmp/domains.k", diagnostics);
  ASSERT_FALSE(diagnostics.has_errors());
  const std::vector<jointgen::DomainInDeck> d = jointgen::domains_in_deck(deck);
  ASSERT_EQ(d.size(), 2u) << "a domain whose part set holds no solid takes no room";
  EXPECT_EQ(d[0].id, 7);
  EXPECT_NEAR(d[0].centre[0], 0.5, 1e-12);
  EXPECT_NEAR(d[0].centre[2], 0.5, 1e-12);
  EXPECT_NEAR(d[0].radius, std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_EQ(d[1].id, 8);
  EXPECT_NEAR(d[1].centre[0], 10.5, 1e-12);
}

}  // namespace
