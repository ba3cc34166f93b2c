// Building the model from a deck: references resolved across the deck in any order, curves with
// their scale factors and LS-DYNA's extrapolation, and every unsupported or invalid input named at
// its line and field.

#include <gtest/gtest.h>

#include "keyword/reader.hpp"
#include "solver/model_builder.hpp"

using namespace solver;

namespace {

struct Built {
  Model model;
  keyword::Diagnostics diagnostics;
};

// A whole deck's text (it must read without errors).
Built build_deck(const std::string& text) {
  keyword::Diagnostics read;
  const keyword::Deck deck = keyword::read_deck_text(text, "/tmp/model.k", read);
  EXPECT_FALSE(read.has_errors());
  Built b;
  b.model = build_model(deck, b.diagnostics);
  return b;
}

// `body` after a termination card and four nodes (1-4: the unit square at z = 0).
Built build(const std::string& body) {
  return build_deck("*KEYWORD\n*CONTROL_TERMINATION\n       1.0\n"
                    "*NODE\n       1             0.0             0.0             0.0\n"
                    "       2             1.0             0.0             0.0\n"
                    "       3             1.0             1.0             0.0\n"
                    "       4             0.0             1.0             0.0\n" + body + "*END\n");
}

const std::string kShell = "*ELEMENT_SHELL\n       1       1       1       2       3       4\n*PART\np\n         1         1         1\n"
                           "*SECTION_SHELL\n         1         2       1.0         3\n       1.0\n";

// Nodes 5-8: build()'s square one unit above itself.
const std::string kUpperNodes =
    "*NODE\n       5             0.0             0.0             1.0\n       6             1.0             0.0             1.0\n"
    "       7             1.0             1.0             1.0\n       8             0.0             1.0             1.0\n";

// A hexahedron of part 1 on the four nodes of build() and the four above them: a deck needs an element.
const std::string kSolidOfPart1 = kUpperNodes + "*ELEMENT_SOLID\n       1       1       1       2       3       4       5       6       7       8\n";

std::string errors(const keyword::Diagnostics& d) {
  std::string s;
  for (const auto& x : d.all()) s += keyword::to_string(x) + "\n";
  return s;
}

}  // namespace

TEST(ModelBuilder, PiecewiseLinearTakesItsCurveFromAnywhereInTheDeck) {
  const Built b = build(kShell +
                        "*MAT_PIECEWISE_LINEAR_PLASTICITY\n         1   7.85e-3  210000.0       0.3\n"
                        "         0         0         5\n"
                        "*DEFINE_CURVE\n         5         0       1.0       2.0\n"
                        "                 0.0               100.0\n                 0.1               150.0\n");
  ASSERT_FALSE(b.diagnostics.has_errors()) << errors(b.diagnostics);
  const auto& m = std::get<PiecewiseLinearMaterial>(b.model.materials.at(0));
  EXPECT_EQ(m.plastic_strain, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(m.yield_stress, (std::vector<double>{200.0, 300.0}));  // SFO = 2
}

TEST(ModelBuilder, CurvesExtendTheirEndSegments) {
  Curve c;
  c.abscissa = {0.0, 1.0, 2.0};
  c.ordinate = {0.0, 10.0, 30.0};
  EXPECT_DOUBLE_EQ(c.value(0.5), 5.0);
  EXPECT_DOUBLE_EQ(c.value(3.0), 50.0);   // last slope, 20 per unit
  EXPECT_DOUBLE_EQ(c.value(-1.0), -10.0);  // first slope
}

TEST(ModelBuilder, ShellThicknessComesFromTheSectionOrTheElement) {
  const Built b = build(kShell + "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n");
  ASSERT_FALSE(b.diagnostics.has_errors()) << errors(b.diagnostics);
  EXPECT_EQ(b.model.shell_thickness.at(0), 1.0);
  EXPECT_EQ(b.model.sections.at(0).points.zeta.size(), 3u);
}

TEST(ModelBuilder, EveryProblemIsNamedAtItsLineAndField) {
  const Built b = build("*ELEMENT_SHELL\n       1       1       1       2       3       9\n*PART\np\n         1         1         1\n"
                        "*SECTION_SHELL\n         1        16       1.0         3\n       1.0\n"
                        "*MAT_PLASTIC_KINEMATIC\n         1   7.85e-3  210000.0       0.6     200.0  300000.0\n"
                        "*CONTROL_TIMESTEP\n       0.0       0.9         1\n");
  struct Expected {
    int line;
    const char* keyword;
    const char* field;
  };
  const Expected expected[] = {
      {9, "*ELEMENT_SHELL", "n4"},          // node 9 does not exist (reported at the table's header)
      {15, "*SECTION_SHELL", "elform"},     // ELFORM 16 is not available
      {18, "*MAT_PLASTIC_KINEMATIC", "pr"},  // Poisson's ratio 0.6
      {18, "*MAT_PLASTIC_KINEMATIC", "etan"},
      {20, "*CONTROL_TIMESTEP", "isdo"},    // only ISDO = 0
  };
  for (const Expected& e : expected) {
    bool found = false;
    for (const auto& d : b.diagnostics.all())
      found |= d.where.line == e.line && d.keyword == e.keyword && d.field == e.field;
    EXPECT_TRUE(found) << e.keyword << " " << e.field << " at line " << e.line << " not in:\n" << errors(b.diagnostics);
  }
  EXPECT_EQ(b.diagnostics.n_errors(), std::size(expected)) << errors(b.diagnostics);
}

TEST(ModelBuilder, HourglassTypeZeroTakesTheControlTypeAndOtherTypesAreNamed) {
  // *HOURGLASS IHQ = 0 inherits *CONTROL_HOURGLASS IHQ = 5 (a stiffness form) with its own QM;
  // IHQ = 8 (fully integrated shells only) is named in a warning and runs as the stiffness form.
  const Built b = build("*ELEMENT_SHELL\n       1       1       1       2       3       4\n       2       2       1       2       3       4\n"
                        "*PART\none\n         1         1         1         0         7\n*PART\ntwo\n         2         1         1         0         8\n"
                        "*SECTION_SHELL\n         1         2       1.0         3\n       1.0\n"
                        "*HOURGLASS\n         7         0      0.03\n*HOURGLASS\n         8         8\n"
                        "*CONTROL_HOURGLASS\n         5      0.07\n"
                        "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n");
  ASSERT_FALSE(b.diagnostics.has_errors()) << errors(b.diagnostics);
  const Model& m = b.model;
  const ShellSection& one = m.sections.at(static_cast<std::size_t>(m.parts.at(0).section));
  const ShellSection& two = m.sections.at(static_cast<std::size_t>(m.parts.at(1).section));
  EXPECT_EQ(one.hourglass.form, HourglassForm::stiffness);
  EXPECT_DOUBLE_EQ(one.hourglass.qm, 0.03);
  EXPECT_EQ(two.hourglass.form, HourglassForm::stiffness);
  EXPECT_DOUBLE_EQ(two.hourglass.qm, 0.1);
  ASSERT_EQ(b.diagnostics.n_warnings(), 1u) << errors(b.diagnostics);
  EXPECT_NE(keyword::to_string(b.diagnostics.all().front()).find("IHQ=8"), std::string::npos);
}

TEST(ModelBuilder, ControlShellAndHourglassApplyWhereTheyBelong) {
  // INTGRD on card 2 selects Lobatto; ISTUPD defaults to no thickness change; a part's own
  // *HOURGLASS does not leak into another part that shares its section; FAIL = 0 is "no failure".
  const Built b = build("*ELEMENT_SHELL\n       1       1       1       2       3       4\n       2       2       1       2       3       4\n"
                        "*PART\none\n         1         1         1         0         7\n*PART\ntwo\n         2         1         1\n"
                        "*SECTION_SHELL\n         1         2       1.0         3\n       1.0\n"
                        "*HOURGLASS\n         7         4      0.05\n"
                        "*CONTROL_SHELL\n      20.0\n       1.0         1\n"
                        "*MAT_PIECEWISE_LINEAR_PLASTICITY\n         1   7.85e-3  210000.0       0.3     200.0    1000.0       0.0\n");
  ASSERT_FALSE(b.diagnostics.has_errors()) << errors(b.diagnostics);
  const Model& m = b.model;
  const ShellSection& one = m.sections.at(static_cast<std::size_t>(m.parts.at(0).section));
  const ShellSection& two = m.sections.at(static_cast<std::size_t>(m.parts.at(1).section));
  EXPECT_EQ(one.points.zeta.front(), -1.0);  // Lobatto samples the surfaces
  EXPECT_EQ(one.hourglass.form, HourglassForm::stiffness);  // IHQ = 4
  EXPECT_DOUBLE_EQ(one.hourglass.qm, 0.05);
  EXPECT_EQ(two.hourglass.form, HourglassForm::viscous);  // LS-DYNA's default IHQ = 1
  EXPECT_DOUBLE_EQ(two.hourglass.qm, 0.1);
  EXPECT_FALSE(m.thickness_update);
  EXPECT_FALSE(one.update_thickness);
}

TEST(ModelBuilder, SolidsNeedASolidSectionOfElformOne) {
  // Eight nodes of a unit cube (the fixture's four and four above), one hexahedron per part:
  // part 1 has ELFORM 1 and builds; part 2 has ELFORM 2 (a fully integrated solid, not here);
  // part 3 puts a solid on a shell section. Each error names its field.
  const std::string upper = "*NODE\n       5             0.0             0.0             1.0\n"
                            "       6             1.0             0.0             1.0\n"
                            "       7             1.0             1.0             1.0\n"
                            "       8             0.0             1.0             1.0\n";
  const std::string materials = "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n";
  const Built good = build(upper + "*ELEMENT_SOLID\n       1       1       1       2       3       4       5       6       7       8\n" +
                           "*PART\nblock\n         1         1         1\n*SECTION_SOLID\n         1         1\n" + materials);
  ASSERT_FALSE(good.diagnostics.has_errors()) << errors(good.diagnostics);
  ASSERT_EQ(good.model.n_solids(), 1u);
  EXPECT_EQ(good.model.parts.at(0).solid_section, 0);
  EXPECT_EQ(good.model.solid_nodes.at(0)[6], 6);  // node 7, zero-based
  const Built bad = build(upper + "*ELEMENT_SOLID\n       1       2       1       2       3       4       5       6       7       8\n" +
                          "       2       3       1       2       3       4       5       6       7       8\n" +
                          "*PART\nfull\n         2         2         1\n*SECTION_SOLID\n         2         2\n" +
                          "*PART\nthin\n         3         3         1\n*SECTION_SHELL\n         3         2\n       1.0\n" + materials);
  const std::string all = errors(bad.diagnostics);
  EXPECT_NE(all.find("*SECTION_SOLID elform: ELFORM=2 is not supported"), std::string::npos) << all;
  EXPECT_NE(all.find("solid 2: part 3 has a *SECTION_SHELL"), std::string::npos) << all;
}

TEST(ModelBuilder, RigidPartsAndTheirConstraints) {
  // A *MAT_RIGID shell part with CMO = 1, CON1 = 7, CON2 = 7: one body of its four nodes, all six
  // motions fixed; CON1 = 4 (x and y) with CON2 = 3 (z) fixes those three. CON2 = 9 is no code; an
  // SPC on a body's node would be overruled by the body, so it is an error too.
  const std::string part = "*ELEMENT_SHELL\n       1       1       1       2       3       4\n"
                           "*PART\nplate\n         1         1         1\n*SECTION_SHELL\n         1         2\n       1.0\n";
  const Built good = build(part + "*MAT_RIGID\n         1   7.85e-3  210000.0       0.3\n       1.0       7.0       7.0\n");
  ASSERT_FALSE(good.diagnostics.has_errors()) << errors(good.diagnostics);
  ASSERT_EQ(good.model.rigid_bodies.size(), 1u);
  EXPECT_EQ(good.model.rigid_bodies[0].nodes, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(good.model.rigid_bodies[0].fixed, 0x3F);
  const Built some = build(part + "*MAT_RIGID\n         1   7.85e-3  210000.0       0.3\n       1.0       4.0       3.0\n");
  ASSERT_EQ(some.model.rigid_bodies.size(), 1u);
  EXPECT_EQ(some.model.rigid_bodies[0].fixed, 0x1 | 0x2 | 0x20);
  const Built bad = build(part + "*MAT_RIGID\n         1   7.85e-3  210000.0       0.3\n       1.0       0.0       9.0\n" +
                          "*BOUNDARY_SPC_NODE\n         2         0         1\n");
  const std::string all = errors(bad.diagnostics);
  EXPECT_NE(all.find("CON2 must be 0..7"), std::string::npos) << all;
  EXPECT_NE(all.find("node 2 of rigid body 1 has an SPC"), std::string::npos) << all;
}

TEST(ModelBuilder, SpgSectionTakesLsDynaDefaultsAndMarksItsParts) {
  // Blank DX/DY/DZ are 1.5; SMSTEP 0 with KERNEL 2 (pseudo-Lagrangian) is 30; STRETCH blank is off.
  const Built b = build(kSolidOfPart1 + "*PART\nspg\n         1         1         1\n"
                        "*SECTION_SOLID_SPG\n         1        47\n"
                        "                                                 2\n"  // KERNEL in columns 41-50
                        "         1       0.3                   3\n"
                        "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n");
  ASSERT_FALSE(b.diagnostics.has_errors()) << errors(b.diagnostics);
  ASSERT_EQ(b.model.spg_sections.size(), 1u);
  const SpgSection& s = b.model.spg_sections.front();
  EXPECT_EQ(s.dilation, Eigen::Vector3d::Constant(1.5));
  EXPECT_EQ(s.update_interval, 30);
  EXPECT_DOUBLE_EQ(s.failure_strain, 0.3);
  EXPECT_GT(s.stretch, 1e9);
  EXPECT_EQ(b.model.parts.at(0).spg_section, 0);
}

TEST(ModelBuilder, SpgInputThatCannotRunIsNamedAtItsField) {
  // DX below 1, the quadratic spline, the Eulerian kernel, the fluid-particle stabilisation and a
  // rigid SPG part: each an error at its field.
  const Built b = build(kSolidOfPart1 + "*PART\nspg\n         1         1         1\n*PART\nrigid spg\n         2         2         2\n"
                        "*SECTION_SOLID_SPG\n         1        47\n       0.8       1.5       1.5         1         1\n"
                        "         1       0.3                   1\n"
                        "*SECTION_SOLID_SPG\n         2        47\n       1.5       1.5       1.5         0         0\n"
                        "         1       0.3                   3\n"
                        "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n"
                        "*MAT_RIGID\n         2   7.85e-3  210000.0       0.3\n");
  std::string fields;
  for (const auto& d : b.diagnostics.all())
    if (d.severity == keyword::Severity::error) fields += d.field + " ";
  EXPECT_EQ(fields, "dx ispline kernel itb mid ") << errors(b.diagnostics);
}

// The two-scale keywords: a meso domain that shares nodes with the shells, a coupling naming a
// missing meso domain, a coupling with START/END (not supported yet), a missing part set and mass
// scaling with meso domains are each named at their keyword and field.
TEST(ModelBuilder, TwoScaleKeywordsAreChecked) {
  const std::string hexahedron =
      kUpperNodes + "*ELEMENT_SOLID\n       1       2       1       2       3       4       5       6       7       8\n"
      "*PART\nblock\n         2         2         1\n*SECTION_SOLID\n         2         1\n"
      "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n"
      "*SET_PART_LIST\n         1\n         2\n*SET_PART_LIST\n         2\n         1\n";
  const Built b = build(kShell + hexahedron + "*TWOSCALE_MESO_DOMAIN\n         1         1\n" +
                        "*TWOSCALE_COUPLING_SHELL\n         1         9         2\n"
                        "*TWOSCALE_COUPLING_SHELL\n         2         1         7\n       0.5\n"
                        "*CONTROL_TIMESTEP\n       0.0       0.9         0       0.0  -1.0e-6\n");
  const std::string e = errors(b.diagnostics);
  EXPECT_NE(e.find("*TWOSCALE_MESO_DOMAIN psid: node 1 (solid 1) is shared by meso domain 1 and another domain"), std::string::npos) << e;
  EXPECT_NE(e.find("*TWOSCALE_COUPLING_SHELL did: meso domain 9 does not exist"), std::string::npos) << e;
  EXPECT_NE(e.find("*TWOSCALE_COUPLING_SHELL ssid: part set 7 does not exist"), std::string::npos) << e;
  EXPECT_NE(e.find("*TWOSCALE_COUPLING_SHELL start: START/END other than the whole run are not supported yet"), std::string::npos) << e;
  EXPECT_NE(e.find("*CONTROL_TIMESTEP dt2ms: mass scaling (DT2MS) with meso domains is not supported yet"), std::string::npos) << e;
}

// What a careful starter checks before the first cycle: a negative termination time or cycle
// count, a negative time step scale (the reader refuses "nan"), a negative output interval are
// errors at their fields; an output interval of 0 is a warning (nothing written); a deck without
// elements is an error at its first line (it crashed the run's summary once).
TEST(ModelBuilder, ControlsAndOutputIntervalsThatCannotRunAreNamedAtTheirFields) {
  const Built b = build(kShell + "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n" +
                        "*CONTROL_TERMINATION\n      -1.0        -5\n*CONTROL_TIMESTEP\n       0.0      -0.5\n" +
                        "*DATABASE_GLSTAT\n     -0.01\n*DATABASE_BINARY_D3PLOT\n       0.0\n");
  std::string errors_at, warnings_at;
  for (const auto& d : b.diagnostics.all()) (d.severity == keyword::Severity::error ? errors_at : warnings_at) += d.field + " ";
  EXPECT_EQ(errors_at, "endtim endcyc tssfac dt ") << errors(b.diagnostics);
  EXPECT_EQ(warnings_at, "dt ") << errors(b.diagnostics);
  const Built empty = build("");
  const std::string e = errors(empty.diagnostics);
  EXPECT_NE(e.find("/tmp/model.k:1:1: error: *ELEMENT_SHELL: the deck has no elements (shells or solids): nothing to compute"),
            std::string::npos) << e;
}

// Two shells with one id (and two solids with one id) are an error naming the id: both ran, and
// fields.h5 held two elements of one id.
TEST(ModelBuilder, AnElementIdUsedTwiceIsAnError) {
  const Built b = build(kShell + "*ELEMENT_SHELL\n       1       1       4       3       2       1\n" + kSolidOfPart1 +
                        "*ELEMENT_SOLID\n       1       1       5       6       7       8       1       2       3       4\n");
  const std::string e = errors(b.diagnostics);
  EXPECT_NE(e.find("*ELEMENT_SHELL eid: shell 1 is defined twice"), std::string::npos) << e;
  EXPECT_NE(e.find("*ELEMENT_SOLID eid: solid 1 is defined twice"), std::string::npos) << e;
}

// A shell of no area (here its corners on one line) and an inverted hexahedron (N1-N4 and N5-N8
// swapped: volume -1) are input errors naming the element; they ran, and ended in a collapsed
// step with a negative total mass.
TEST(ModelBuilder, AShellWithoutAreaAndAnInvertedSolidAreInputErrors) {
  const std::string line_nodes = "*NODE\n      11             0.0             0.0             2.0\n      12             1.0             0.0             2.0\n"
                                 "      13             2.0             0.0             2.0\n      14             3.0             0.0             2.0\n";
  const Built b = build(kShell + line_nodes + "*ELEMENT_SHELL\n       2       1      11      12      13      14\n" + kUpperNodes +
                        "*ELEMENT_SOLID\n       1       1       5       6       7       8       1       2       3       4\n");
  const std::string e = errors(b.diagnostics);
  EXPECT_NE(e.find("*ELEMENT_SHELL n1: shell 2 has no area: its corners lie on a line or at one point"), std::string::npos) << e;
  EXPECT_NE(e.find("*ELEMENT_SOLID n1: solid 1 has volume -1.000000: it is inverted"), std::string::npos) << e;
  // The same solid the right way round, and the unit square shell: neither is named (the deck's
  // other errors, a missing material, are not this test's).
  const std::string good = errors(build(kShell + kSolidOfPart1).diagnostics);
  EXPECT_EQ(good.find("has no area"), std::string::npos) << good;
  EXPECT_EQ(good.find("has volume"), std::string::npos) << good;
}

// A keyword followed at once by the next one reads without errors, and has no card for the
// builder to read: it is an input error naming the keyword (an empty *CONTACT_..., *MAT_... or
// *CONTROL_... read past the end of its cards; found by fuzz_model). A keyword of repeated cards
// may have none (*BOUNDARY_SPC_NODE); an output request without cards is ignored with a warning;
// *INITIAL_VELOCITY without its velocity card is named at its field.
TEST(ModelBuilder, AKeywordWithoutItsCardsIsAnInputError) {
  const std::string material = "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n";
  for (const char* name : {"CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", "CONTACT_AUTOMATIC_SINGLE_SURFACE", "CONTROL_TIMESTEP",
                           "CONTROL_TWOSCALE", "MAT_RIGID", "SECTION_SHELL_TITLE", "SET_NODE_LIST", "DEFINE_CURVE", "HOURGLASS",
                           "INITIAL_VELOCITY", "TWOSCALE_MESO_DOMAIN", "TWOSCALE_FASTENER_CONTACT"}) {
    const Built b = build(kShell + material + "*" + name + "\n");
    const std::string e = errors(b.diagnostics);
    EXPECT_EQ(b.diagnostics.n_errors(), 1u) << name << "\n" << e;
    EXPECT_NE(e.find(std::string("*") + name + ": has none of its cards"), std::string::npos) << e;
  }
  const Built spc = build(kShell + material + "*BOUNDARY_SPC_NODE\n");
  EXPECT_FALSE(spc.diagnostics.has_errors()) << errors(spc.diagnostics);
  const Built glstat = build(kShell + material + "*DATABASE_GLSTAT\n");
  EXPECT_FALSE(glstat.diagnostics.has_errors()) << errors(glstat.diagnostics);
  EXPECT_EQ(glstat.diagnostics.n_warnings(), 1u) << errors(glstat.diagnostics);
  const Built velocity = build(kShell + material + "*INITIAL_VELOCITY\n         0\n");
  EXPECT_NE(errors(velocity.diagnostics).find("*INITIAL_VELOCITY vx: card 2 (the velocities) is missing"), std::string::npos)
      << errors(velocity.diagnostics);
}

// A hexahedron in a deck without *NODE is named at each of its corners; its volume is not taken
// and nothing else is checked against the nodes it does not have (it read the coordinates of node
// index 0, and the meso domains' node owners at index 0, which such a deck does not have; found
// by fuzz_model).
TEST(ModelBuilder, ASolidWithoutNodesIsNamedAndNotMeasured) {
  const std::string text = "*KEYWORD\n*CONTROL_TERMINATION\n       1.0\n"
                           "*ELEMENT_SOLID\n       1       1     101     102     103     104     105     106     107     108\n"
                           "*PART\nblock\n         1         1         1\n*SECTION_SOLID\n         1         1\n"
                           "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n"
                           "*SET_PART_LIST\n         1\n         1\n*TWOSCALE_MESO_DOMAIN\n         1         1\n*END\n";
  const Built b = build_deck(text);
  const std::string e = errors(b.diagnostics);
  EXPECT_EQ(b.diagnostics.n_errors(), 8u) << e;
  EXPECT_NE(e.find("*ELEMENT_SOLID n8: solid 1: node 108 does not exist"), std::string::npos) << e;
  EXPECT_EQ(e.find("has volume"), std::string::npos) << e;
}

// A shell part in a meso domain in a deck without any material: the part is named as not a solid
// part (the check read the rigid flag of material 0, which such a deck does not have; found by
// fuzz_model).
TEST(ModelBuilder, AMesoDomainOfAPartWithoutMaterialIsNamed) {
  const Built b = build(kShell + "*SET_PART_LIST\n         1\n         1\n*TWOSCALE_MESO_DOMAIN\n         1         1\n");
  const std::string e = errors(b.diagnostics);
  EXPECT_NE(e.find("*TWOSCALE_MESO_DOMAIN psid: part 1 is not a solid part"), std::string::npos) << e;
}

// *MAT_RIGID CON1, CON2 and CMO are real fields: a value beyond the range of int is named like
// any other code that is not one (it was cast to int first, which is undefined; found by
// fuzz_model).
TEST(ModelBuilder, RigidConstraintCodesBeyondIntAreNamed) {
  const std::string part = "*ELEMENT_SHELL\n       1       1       1       2       3       4\n"
                           "*PART\nplate\n         1         1         1\n*SECTION_SHELL\n         1         2\n       1.0\n";
  const Built codes = build(part + "*MAT_RIGID\n         1   7.85e-3  210000.0       0.3\n       1.0    8.9e30      -1e30\n");
  const std::string e = errors(codes.diagnostics);
  EXPECT_NE(e.find("CON1 must be 0..7"), std::string::npos) << e;
  EXPECT_NE(e.find("CON2 must be 0..7"), std::string::npos) << e;
  const Built cmo = build(part + "*MAT_RIGID\n         1   7.85e-3  210000.0       0.3\n    1.0e30\n");
  EXPECT_NE(errors(cmo.diagnostics).find("CMO=1e+30: only global constraints"), std::string::npos) << errors(cmo.diagnostics);
}

// A meso domain whose part set lists its part twice holds it once (the second listing read the
// domain being built, not yet in the model's list, as the part's other domain; found by fuzz_model).
TEST(ModelBuilder, APartListedTwiceInItsMesoDomainsSetIsInItOnce) {
  const Built b = build(kSolidOfPart1 + "*PART\nblock\n         1         1         1\n*SECTION_SOLID\n         1         1\n" +
                        "*MAT_ELASTIC\n         1   7.85e-3  210000.0       0.3\n" +
                        "*SET_PART_LIST\n         1\n         1         1\n*TWOSCALE_MESO_DOMAIN\n         1         1\n");
  ASSERT_FALSE(b.diagnostics.has_errors()) << errors(b.diagnostics);
  ASSERT_EQ(b.model.meso_domains.size(), 1u);
  EXPECT_EQ(b.model.meso_domains[0].parts, (std::vector<int>{0}));
}
