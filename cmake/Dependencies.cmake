# Finds every package the project builds against. A missing one stops the configure step and
# names the Debian 12 package that provides it (scripts/setup installs them all).

macro(twoscale_require found package what)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found: apt-get install ${package}  (or run scripts/setup)")
  endif()
endmacro()

find_package(Eigen3 3.3 NO_MODULE QUIET)
twoscale_require(Eigen3_FOUND libeigen3-dev "Eigen3")

# gmsh ships no CMake config or pkg-config file in Debian: find it by hand.
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY NAMES gmsh)
if(GMSH_INCLUDE_DIR AND GMSH_LIBRARY)
  set(GMSH_FOUND TRUE)
  add_library(gmsh::gmsh UNKNOWN IMPORTED)
  set_target_properties(gmsh::gmsh PROPERTIES IMPORTED_LOCATION "${GMSH_LIBRARY}"
                                              INTERFACE_INCLUDE_DIRECTORIES "${GMSH_INCLUDE_DIR}")
endif()
twoscale_require(GMSH_FOUND libgmsh-dev "gmsh C++ API (gmsh.h, libgmsh.so)")

# CGAL adds -frounding-math to whatever links it: link it PRIVATE to jointgen's geometry library only.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL QUIET)
twoscale_require(CGAL_FOUND libcgal-dev "CGAL")

find_package(MPI QUIET COMPONENTS C CXX)
twoscale_require(MPI_FOUND "libopenmpi-dev openmpi-bin" "MPI")

# HDF5: pin the Open MPI wrappers, otherwise a machine that also has serial libhdf5-dev gets a
# silent mix of serial and parallel libraries.
set(HDF5_PREFER_PARALLEL ON)
if(EXISTS /usr/bin/h5pcc.openmpi)
  set(HDF5_C_COMPILER_EXECUTABLE /usr/bin/h5pcc.openmpi CACHE FILEPATH "HDF5 C wrapper")
endif()
if(EXISTS /usr/bin/h5c++.openmpi)
  set(HDF5_CXX_COMPILER_EXECUTABLE /usr/bin/h5c++.openmpi CACHE FILEPATH "HDF5 C++ wrapper")
endif()
find_package(HDF5 QUIET COMPONENTS C)
twoscale_require(HDF5_FOUND libhdf5-openmpi-dev "HDF5")
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "HDF5 found but not the parallel build: apt-get install libhdf5-openmpi-dev")
endif()

find_package(OpenMP QUIET COMPONENTS CXX)
twoscale_require(OpenMP_CXX_FOUND "g++ (libgomp1)" "OpenMP")

find_package(GTest QUIET)
twoscale_require(GTest_FOUND "libgtest-dev libgmock-dev" "GoogleTest")

find_package(CLI11 QUIET CONFIG)
twoscale_require(CLI11_FOUND libcli11-dev "CLI11")

find_package(nlohmann_json 3 QUIET)
twoscale_require(nlohmann_json_FOUND nlohmann-json3-dev "nlohmann-json")

find_package(tomlplusplus QUIET CONFIG)
twoscale_require(tomlplusplus_FOUND libtomlplusplus-dev "toml++")

find_package(fmt QUIET)
twoscale_require(fmt_FOUND libfmt-dev "fmt")

if(TWOSCALE_BENCHMARKS)
  find_package(benchmark QUIET)
  twoscale_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")
endif()

message(STATUS "twoscale: Eigen ${Eigen3_VERSION}, gmsh ${GMSH_LIBRARY}, CGAL ${CGAL_VERSION}, "
               "MPI ${MPI_CXX_VERSION}, HDF5 ${HDF5_VERSION} (parallel), OpenMP ${OpenMP_CXX_VERSION}")

# libxml2 parses jointgen's xMCF connection files.
find_package(LibXml2 QUIET)
twoscale_require(LibXml2_FOUND libxml2-dev "libxml2")
