// Connection files: the public xMCF 3.1.1 test suite (every valid and example file read without
// errors, every invalid file refused with an error naming file, line and element); bolts, screws
// and spot welds mapped to connections with their parts, sizes, normals and ids, lengths in the
// file's units converted to mm; the other kinds listed as unsupported; CSV tables read, and their
// errors located by line and column.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "jointgen/connection_file.hpp"

namespace fs = std::filesystem;
using database::JointFamily;
using namespace jointgen;

namespace {

const fs::path suite = XMCF_SUITE;

std::vector<fs::path> xml_files(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scratch folder of its own, removed with everything in it at the end of the test.
class Scratch {
 public:
  Scratch() {
    std::random_device random;
    path_ =
        fs::temp_directory_path() / ("jointgen_connection_file_" + std::to_string(random()) + std::to_string(random()));
    fs::create_directories(path_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return path_ / name;
  }

 private:
  fs::path path_;
};

std::string errors_of(const ConnectionFile& f) {
  std::string out;
  for (const std::string& e : f.errors) out.append("\n  ").append(e);
  return out;
}

// Every file of `folder` reads without errors; the failures listed with their first error.
void expect_all_read(const fs::path& folder, std::size_t expected_files) {
  ASSERT_TRUE(fs::is_directory(folder)) << "the xMCF test suite is not at " << folder;
  const std::vector<fs::path> files = xml_files(folder);
  ASSERT_EQ(files.size(), expected_files) << "the suite in " << folder << " is not the one these tests know";
  std::string failures;
  for (const fs::path& file : files) {
    const ConnectionFile f = read_xmcf(file);
    if (!f.errors.empty()) failures.append("\n").append(file.filename().string()).append(": ").append(f.errors.front());
  }
  EXPECT_TRUE(failures.empty()) << "refused wrongly:" << failures;
}

void expect_point(const Point& p, double x, double y, double z) {
  EXPECT_NEAR(p[0], x, 1e-9);
  EXPECT_NEAR(p[1], y, 1e-9);
  EXPECT_NEAR(p[2], z, 1e-9);
}

}  // namespace

TEST(XmcfSuite, ValidFilesReadWithoutErrors) {
  expect_all_read(suite / "valid", 61);
}

TEST(XmcfSuite, ExamplesReadWithoutErrors) {
  expect_all_read(suite / "examples", 74);
}

// Each invalid file has one planted error: the file is refused, and every error says
// "<file>:<line>: error: <element>: <what>" with a line in the file and an element it has.
TEST(XmcfSuite, InvalidFilesAreRefusedWithFileLineAndElement) {
  ASSERT_TRUE(fs::is_directory(suite / "invalid")) << "the xMCF test suite is not at " << suite;
  const std::vector<fs::path> files = xml_files(suite / "invalid");
  ASSERT_EQ(files.size(), 132u);
  std::string accepted, malformed;
  for (const fs::path& file : files) {
    const ConnectionFile f = read_xmcf(file);
    if (f.errors.empty()) accepted.append("\n").append(file.filename().string());
    EXPECT_TRUE(f.connections.empty()) << file.filename() << ": a refused file yields no connections";
    const std::string text = contents(file);
    const long lines = static_cast<long>(std::count(text.begin(), text.end(), '\n')) + 1;
    const std::regex form(R"(:(\d+): error: ([A-Za-z_][A-Za-z0-9_]*): .+)");
    for (const std::string& e : f.errors) {
      std::smatch m;
      const std::string path = file.string();
      const bool located =
          e.rfind(path, 0) == 0 && std::regex_match(e.begin() + static_cast<long>(path.size()), e.end(), m, form);
      if (!located || std::stol(m[1].str()) < 1 || std::stol(m[1].str()) > lines ||
          text.find(std::string("<").append(m[2].str())) == std::string::npos)
        malformed.append("\n").append(e);
    }
  }
  EXPECT_TRUE(accepted.empty()) << "accepted wrongly:" << accepted;
  EXPECT_TRUE(malformed.empty()) << "errors without file, line in the file or one of its elements:" << malformed;
}

// A few planted errors and what is said about them.
TEST(XmcfSuite, ErrorsSayWhatIsWrong) {
  const auto first_error = [](const char* name) {
    const ConnectionFile f = read_xmcf(suite / "invalid" / name);
    return f.errors.empty() ? std::string("(accepted)") : f.errors.front();
  };
  const std::string length = first_error("bolt_invalid_threaded_connection_length.xml");
  EXPECT_NE(length.find(":14: error: threaded_connection: length='-2': must be a number > 0"), std::string::npos)
      << length;
  const std::string clipped = first_error("bolt_invalid_clipped_bolt.xml");
  EXPECT_NE(clipped.find("error: bolt: clipped_to=3 is not an index"), std::string::npos) << clipped;
  const std::string nested = first_error("rivet_wrong_nested_element.xml");
  EXPECT_NE(nested.find("error: no_blind: not allowed in <rivet>"), std::string::npos) << nested;
  const std::string version = first_error("missing_version.xml");
  EXPECT_NE(version.find("error: xmcf: needs <version>"), std::string::npos) << version;
  const std::string ident = first_error("identification_conflict_between_connection_types.xml");
  EXPECT_NE(ident.find("ident='100' is not unique"), std::string::npos) << ident;
}

TEST(XmcfMapping, BoltsHaveTheirGroupsPartsLocationAndAxis) {
  const fs::path file = suite / "valid" / "bolt.xml";
  const ConnectionFile f = read_xmcf(file);
  ASSERT_TRUE(f.errors.empty()) << errors_of(f);
  ASSERT_EQ(f.connections.size(), 3u);
  EXPECT_TRUE(f.unsupported.empty());
  const long lines[] = {13, 23, 34};
  for (std::size_t k = 0; k < 3; ++k) {
    const Connection& c = f.connections[k];
    EXPECT_EQ(c.family, JointFamily::bolt);
    EXPECT_EQ(c.size, "") << "diameter 0 is no size";
    EXPECT_EQ(c.parts, (std::vector<std::int64_t>{1, 2}));
    expect_point(c.at, 12.1058, 37.1065, 0.881963);
    ASSERT_TRUE(c.normal.has_value());
    expect_point(*c.normal, 0.0, 0.0, -1.0);
    EXPECT_EQ(c.source, file.string() + ":" + std::to_string(lines[k]));
    EXPECT_EQ(c.id, 0);
  }
}

TEST(XmcfMapping, ScrewsAreSizedByTheirDiameter) {
  const ConnectionFile f = read_xmcf(suite / "valid" / "screw.xml");
  ASSERT_TRUE(f.errors.empty()) << errors_of(f);
  ASSERT_EQ(f.connections.size(), 3u);
  for (const Connection& c : f.connections) EXPECT_EQ(c.family, JointFamily::screw);
  EXPECT_EQ(f.connections[0].size, "M6");
  EXPECT_EQ(f.connections[2].size, "M10");
  expect_point(f.connections[2].at, 12.1, 37.1, -10.8);
  EXPECT_FALSE(f.connections[0].normal.has_value());
}

TEST(XmcfMapping, SpotWeldsAreSizedByTheirNugget) {
  const ConnectionFile f = read_xmcf(suite / "valid" / "spotweld.xml");
  ASSERT_TRUE(f.errors.empty()) << errors_of(f);
  ASSERT_EQ(f.connections.size(), 3u);
  for (const Connection& c : f.connections) EXPECT_EQ(c.family, JointFamily::weld);
  EXPECT_EQ(f.connections[0].size, "");
  EXPECT_EQ(f.connections[1].size, "5.6");
  ASSERT_TRUE(f.connections[2].normal.has_value());
  expect_point(*f.connections[2].normal, 0.0, 0.0, 1.0);  // (0, 0, 3) made a unit vector
}

TEST(XmcfMapping, OtherKindsAreListedAsUnsupported) {
  const fs::path rivets = suite / "valid" / "rivet.xml";
  const ConnectionFile f = read_xmcf(rivets);
  ASSERT_TRUE(f.errors.empty()) << errors_of(f);
  EXPECT_TRUE(f.connections.empty());
  ASSERT_EQ(f.unsupported.size(), 2u);
  EXPECT_EQ(f.unsupported[0].kind, "rivet");
  EXPECT_EQ(f.unsupported[0].source, rivets.string() + ":11");
  EXPECT_EQ(f.unsupported[1].source, rivets.string() + ":15");
  EXPECT_NE(f.unsupported[1].detail.find("blind"), std::string::npos) << f.unsupported[1].detail;

  const ConnectionFile seams = read_xmcf(suite / "valid" / "seamweld_corner_weld.xml");
  ASSERT_TRUE(seams.errors.empty()) << errors_of(seams);
  ASSERT_FALSE(seams.unsupported.empty());
  for (const UnsupportedConnection& u : seams.unsupported) EXPECT_EQ(u.kind, "seam weld");
  const ConnectionFile glue = read_xmcf(suite / "valid" / "adhesive_face.xml");
  ASSERT_TRUE(glue.errors.empty()) << errors_of(glue);
  ASSERT_FALSE(glue.unsupported.empty());
  EXPECT_EQ(glue.unsupported.front().kind, "adhesive face");
}

TEST(XmcfMapping, UnitsIdentsAndPartsAsTheFileGivesThem) {
  const Scratch dir;
  const fs::path file = dir.write("metres.xmcf", R"(<?xml version="1.0"?>
<xmcf>
  <version>3.1.1</version>
  <units length="m"/>
  <connection_group id="1">
    <connected_to>
      <part index="1" pid="11"/>
      <assy index="2"><part pid="12"/><part pid="13"/></assy>
    </connected_to>
    <connection_list>
      <connection_0d ident="7" label="front left">
        <loc>0.1 0.2 -0.3</loc>
        <spotweld diameter="0.0055"/>
      </connection_0d>
      <connection_0d ident="8">
        <loc>1 0 0</loc>
        <threaded_connection diameter="0.008"><bolt/></threaded_connection>
      </connection_0d>
    </connection_list>
  </connection_group>
  <connection_group id="2">
    <connected_to>
      <part index="1" pid="11"/>
      <part index="2" label="PART_B"/>
    </connected_to>
    <connection_list>
      <connection_0d><loc>0 0 0</loc><spotweld/></connection_0d>
    </connection_list>
  </connection_group>
</xmcf>
)");
  const ConnectionFile f = read_connections(file);
  ASSERT_TRUE(f.errors.empty()) << errors_of(f);
  ASSERT_EQ(f.connections.size(), 3u);
  const Connection &weld = f.connections[0], &bolt = f.connections[1], &unnamed = f.connections[2];
  expect_point(weld.at, 100.0, 200.0, -300.0);
  EXPECT_EQ(weld.size, "5.5");
  EXPECT_EQ(weld.id, 7);
  EXPECT_EQ(weld.label, "front left");
  EXPECT_EQ(weld.parts, (std::vector<std::int64_t>{11, 12, 13}));
  EXPECT_EQ(bolt.size, "M8");
  EXPECT_EQ(bolt.label, "ident 8");
  EXPECT_EQ(bolt.source, file.string() + ":15");
  EXPECT_TRUE(unnamed.parts.empty()) << "a part named by label only: any part";
  EXPECT_EQ(unnamed.id, 0);
}

TEST(XmcfMapping, MalformedAndMissingFilesAreErrors) {
  const Scratch dir;
  const fs::path broken =
      dir.write("broken.xml", "<xmcf>\n  <version>3.1.1</version>\n  <connection_group id=\"1\">\n</xmcf>\n");
  const ConnectionFile f = read_xmcf(broken);
  ASSERT_EQ(f.errors.size(), 1u);
  EXPECT_EQ(f.errors[0].rfind(broken.string() + ":4: error: xml: ", 0), 0u) << f.errors[0];
  const ConnectionFile wrong_root = read_xmcf(dir.write("other.xml", "<deck/>\n"));
  ASSERT_FALSE(wrong_root.errors.empty());
  EXPECT_NE(wrong_root.errors[0].find(":1: error: deck: the root element must be <xmcf>"), std::string::npos)
      << wrong_root.errors[0];
  const ConnectionFile missing = read_connections(dir.path() / "none.xml");
  ASSERT_EQ(missing.errors.size(), 1u);
  const ConnectionFile unknown = read_connections(dir.write("joints.txt", "1,bolt,M6,0,0,0\n"));
  ASSERT_EQ(unknown.errors.size(), 1u);
  EXPECT_NE(unknown.errors[0].find("'.txt' is not a connection file's extension"), std::string::npos)
      << unknown.errors[0];
}

TEST(ConnectionCsv, ReadsFamiliesSizesPartsAndIds) {
  const Scratch dir;
  const fs::path file = dir.write("joints.CSV",
                                  "id,type,size,x,y,z,parts\n"
                                  "# the front flange\n"
                                  "1, bolt, M6, 10, 20, 0.5, 1;2\n"
                                  "\n"
                                  "0,Screw,8,-1.5,2e1,+3,3 4,5   # parts in two columns\n"
                                  ",SPOTWELD,6.0,0,0,0\n"
                                  "12,spot_weld,,1,2,3,7\r\n"
                                  "13,weld,5.5,1,2,3\n"
                                  "14,bolt,m10,0,0,0\n");
  const ConnectionFile f = read_connections(file);
  ASSERT_TRUE(f.errors.empty()) << errors_of(f);
  ASSERT_EQ(f.connections.size(), 6u);
  const Connection& bolt = f.connections[0];
  EXPECT_EQ(bolt.id, 1);
  EXPECT_EQ(bolt.family, JointFamily::bolt);
  EXPECT_EQ(bolt.size, "M6");
  expect_point(bolt.at, 10.0, 20.0, 0.5);
  EXPECT_EQ(bolt.parts, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(bolt.source, file.string() + ":3");
  EXPECT_FALSE(bolt.normal.has_value());
  const Connection& screw = f.connections[1];
  EXPECT_EQ(screw.id, 0);
  EXPECT_EQ(screw.family, JointFamily::screw);
  EXPECT_EQ(screw.size, "M8");
  expect_point(screw.at, -1.5, 20.0, 3.0);
  EXPECT_EQ(screw.parts, (std::vector<std::int64_t>{3, 4, 5}));
  EXPECT_EQ(screw.source, file.string() + ":5");
  EXPECT_EQ(f.connections[2].family, JointFamily::weld);
  EXPECT_EQ(f.connections[2].size, "6");
  EXPECT_TRUE(f.connections[2].parts.empty());
  EXPECT_EQ(f.connections[3].family, JointFamily::weld);
  EXPECT_EQ(f.connections[3].size, "");
  EXPECT_EQ(f.connections[3].parts, (std::vector<std::int64_t>{7}));
  EXPECT_EQ(f.connections[4].size, "5.5");
  EXPECT_EQ(f.connections[5].size, "M10");
}

TEST(ConnectionCsv, HeaderIsOptional) {
  const Scratch dir;
  const ConnectionFile f = read_connection_csv(dir.write("plain.csv", "5,weld,6,1,2,3,1,2\n"));
  ASSERT_TRUE(f.errors.empty()) << errors_of(f);
  ASSERT_EQ(f.connections.size(), 1u);
  EXPECT_EQ(f.connections[0].id, 5);
  EXPECT_EQ(f.connections[0].parts, (std::vector<std::int64_t>{1, 2}));
}

TEST(ConnectionCsv, ErrorsNameLineAndColumn) {
  const Scratch dir;
  const fs::path file = dir.write("bad.csv",
                                  "id,type,size,x,y,z\n"
                                  "1,bolt,M6,0,abc,0\n"
                                  "2,rivet,M6,0,0,0\n"
                                  "1,screw,M5,0,0,0\n"
                                  "3,bolt,M6,0,0\n"
                                  "4,weld,M6,0,0,0\n"
                                  "5,bolt,M6,0,0,0,1;x\n"
                                  "-6,bolt,M6,0,0,0\n"
                                  "7,bolt,M6,0,0,0\n");
  const ConnectionFile f = read_connection_csv(file);
  const std::string p = file.string();
  const std::vector<std::string> expected{
      p + ":2: error: y: 'abc' is not a number",
      p + ":3: error: type: 'rivet' is not bolt, screw or weld (spotweld, spot_weld)",
      p + ":4: error: id: 1 is used on line 2 already",
      p + ":5: error: columns: 5 given; a row is id,type,size,x,y,z[,parts...]",
      p + ":6: error: size: 'M6' is not a weld size (the nugget diameter in mm, e.g. 6)",
      p + ":7: error: parts: 'x' in column 7 is not a part id",
      p + ":8: error: id: '-6' is not a joint id (an integer > 0; 0 or empty: assigned)",
  };
  EXPECT_EQ(f.errors, expected);
  EXPECT_TRUE(f.connections.empty()) << "a refused file yields no connections";
}
