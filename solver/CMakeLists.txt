# solver: the explicit two-scale solver. Links keyword (never gmsh or CGAL).
add_library(solver
  src/field_output.cpp
  src/model_builder.cpp
  src/model_builder/boundary.cpp
  src/model_builder/contacts.cpp
  src/model_builder/controls.cpp
  src/model_builder/materials.cpp
  src/model_builder/mesh.cpp
  src/model_builder/parts.cpp
  src/model_builder/rigid_bodies.cpp
  src/model_builder/sections.cpp
  src/model_builder/two_scale.cpp
  src/two_scale_model.cpp
  src/shell_coupling.cpp
  src/two_scale_system.cpp
  src/meso_exchange.cpp
  src/neighbour_search.cpp
  src/rigid_body.cpp
  src/results_folder.cpp
  src/rk_shape.cpp
  src/shell_bt.cpp
  src/surface_contact.cpp
  src/fastener_contact.cpp
  src/domain.cpp
  src/highest_frequency.cpp
  src/material.cpp
  src/simulation.cpp
  src/solid_hex.cpp
  src/spg_kernel.cpp
  src/spg_mode_control.cpp
  src/spg_moment_restoration.cpp
  src/spg_particles.cpp
  src/spg_particles_step.cpp
)
target_include_directories(solver PUBLIC include)
target_link_libraries(solver PUBLIC keyword process Eigen3::Eigen OpenMP::OpenMP_CXX)
# HDF5 (the Open MPI build, used serially here) is private: only field_output.cpp includes it.
target_include_directories(solver PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(solver PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(solver PRIVATE ${HDF5_LIBRARIES} MPI::MPI_C)  # parallel HDF5 headers include mpi.h
target_compile_features(solver PUBLIC cxx_std_20)

add_executable(twoscale cli/twoscale_main.cpp)
target_link_libraries(twoscale PRIVATE solver CLI11::CLI11 project_version)
install(TARGETS twoscale)
