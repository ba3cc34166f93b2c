#pragma once
// Connection files written elsewhere, read for `jointgen import`: the joints a CAE connection
// manager (xMCF 3.1.1, ISO/PAS 8329) or a hand-made table (CSV) asks for, as points with a
// family, a size and the parts they join. The readers validate the whole file and say what is
// wrong with it, file:line first; a file with errors is refused as a whole, so that an import
// never realises half of what was asked for.
//
// xMCF: the file is checked against the rules of the xMCF 3.1.1 schema (structure, attribute
// types and ranges, enumerations, identity constraints and assertions) without the schema file,
// which is neither shipped nor needed. Spot welds, bolts and screws (connection_0d) become
// Connections; every other kind (rivets, clinches, seam welds, adhesives, 1-D and 2-D
// connections, ...) is listed as unsupported. Parts come from the connection group's
// connected_to pids (all of them, or none when one is named otherwise), the id from the
// connection's ident.
//
// CSV: `id,type,size,x,y,z[,parts...]`, an optional header line starting with `id`, blank lines
// and `#` comments (to the end of the line) skipped. type: bolt, screw, weld (or spotweld,
// spot_weld), any case; size as in the joint database (M6; a weld's nugget diameter 6; a bare
// number for a bolt or screw means M<n>); id 0 or empty: assigned; every column after z holds
// part ids, several separated by `;` or spaces.
//
// Units: lengths in mm (xMCF <units length> m, in, ft converted; CSV in mm), normals unit
// vectors. Ownership: the readers return everything by value and keep nothing. Preconditions:
// none; a missing, unreadable or malformed file is an error in `errors`, never an exception.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "database/joint_database.hpp"
#include "jointgen/flange_search.hpp"

namespace jointgen {

/// One joint the file asks for.
struct Connection {
  std::int64_t id = 0;  ///< 0: jointgen assigns the next free id
  database::JointFamily family = database::JointFamily::bolt;
  std::string size;                 ///< "M6" for bolts and screws, the nugget diameter "6" for welds; empty: not given
  Point at{};                       ///< mm
  std::optional<Point> normal;      ///< the joint's axis (unit length) when the file gives one
  std::vector<std::int64_t> parts;  ///< shell part ids (PIDs) it joins; empty: any
  std::string source;               ///< "file:line" of the connection in its file
  std::string label;                ///< the file's own name or identifier of it, if any (for the report)
};

/// A connection of a kind jointgen does not realise (kind e.g. "rivet", "seam weld", "adhesive line").
struct UnsupportedConnection {
  std::string source, kind, detail;
  std::optional<Point> at;  ///< mm, for a 0-D connection
};

struct ConnectionFile {
  std::vector<Connection> connections;  ///< realisable kinds, in file order
  std::vector<UnsupportedConnection> unsupported;
  std::vector<std::string> errors;  ///< "file:line: error: <element>: <what is wrong>"; non-empty: the file is
                                    ///< refused, and connections and unsupported are empty
};

/// Reads and validates an xMCF 3.1.1 file.
[[nodiscard]] ConnectionFile read_xmcf(const std::filesystem::path& file);

/// Reads a CSV connection table (format above).
[[nodiscard]] ConnectionFile read_connection_csv(const std::filesystem::path& file);

/// By extension: .xml or .xmcf -> read_xmcf, .csv -> read_connection_csv (any case); any other is an error.
[[nodiscard]] ConnectionFile read_connections(const std::filesystem::path& file);

}  // namespace jointgen
