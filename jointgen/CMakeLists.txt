# jointgen: for now the joint database's command line (database list | show); realising joints
# with gmsh and CGAL comes next. CGAL and gmsh stay inside this folder.
add_executable(jointgen cli/jointgen_main.cpp)
target_link_libraries(jointgen PRIVATE database CLI11::CLI11)
set_target_properties(jointgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
