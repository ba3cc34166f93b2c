# jointgen: the joint database's command line (database list | show) and the geometry library
# that realises joints: flange search with CGAL, the meso rings meshed with gmsh. CGAL and gmsh
# stay inside this folder (linked PRIVATE: CGAL adds -frounding-math to whatever links it).
add_library(jointgen_geometry src/flange_search.cpp src/shell_surface.cpp src/ring_mesh.cpp src/fastener_joint.cpp)
target_include_directories(jointgen_geometry PUBLIC include)
target_link_libraries(jointgen_geometry PUBLIC keyword database PRIVATE CGAL::CGAL gmsh::gmsh)

add_executable(jointgen cli/jointgen_main.cpp)
target_link_libraries(jointgen PRIVATE database jointgen_geometry keyword CLI11::CLI11)
set_target_properties(jointgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
