# jointgen: the command (database, add-*, import, remove, check) and the library that realises
# joints: connection files (libxml2 for xMCF), flange search (CGAL), the meso patches (gmsh), the
# output. CGAL, gmsh and libxml2 stay inside this folder (linked PRIVATE: CGAL adds
# -frounding-math to whatever links it).
add_library(jointgen_geometry
  src/connection_file.cpp src/xmcf_tree.cpp src/xmcf_values.cpp src/xmcf_schema.cpp src/xmcf_constraints.cpp
  src/flange_search.cpp src/shell_surface.cpp src/ring_mesh.cpp src/mesh_cache.cpp src/mesh_library.cpp src/joint_writer.cpp
  src/fastener_joint.cpp src/weld_joint.cpp src/connection_report.cpp src/assembly.cpp src/assembly_check.cpp src/deck_domains.cpp)
target_include_directories(jointgen_geometry PUBLIC include)
target_link_libraries(jointgen_geometry PUBLIC keyword database PRIVATE CGAL::CGAL gmsh::gmsh LibXml2::LibXml2 Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)

add_executable(jointgen cli/jointgen_main.cpp)
target_link_libraries(jointgen PRIVATE database jointgen_geometry keyword process CLI11::CLI11 project_version)
set_target_properties(jointgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS jointgen)
