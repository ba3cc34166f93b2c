# The Debian package (cmake/Packaging.cmake): cpack builds it into WORK (emptied first) from the
# build tree BUILD; its control fields are the project's name and VERSION, a maintainer and the
# Debian 12 runtime packages the tools need; it holds the three tools and their data under /usr
# and nothing else; the jointgen unpacked from it lists the database it carries.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/CliChecks.cmake)
unset(ENV{TWOSCALE_JOINT_DATABASE})
file(REMOVE_RECURSE ${WORK})
run_checked(0 ${CPACK} -G DEB --config ${BUILD}/CPackConfig.cmake -B ${WORK})
file(GLOB package ${WORK}/twoscale_${VERSION}_*.deb)
if(NOT package)
  message(FATAL_ERROR "no twoscale_${VERSION}_*.deb in ${WORK}\n${output}")
endif()

run_checked(0 ${DPKG_DEB} --field ${package} Package Version Maintainer Depends)
expect_match("${output}" "Package: twoscale\n" "the package's name")
expect_match("${output}" "Version: ${VERSION}\n" "the package's version")
expect_match("${output}" "Maintainer: [^\n]+<[^\n]+@[^\n]+>" "the package's maintainer")
foreach(dependency libgmsh4.8 libhdf5-openmpi-103-1 libopenmpi3 libfmt9 libtomlplusplus3 libxml2 python3-matplotlib)
  expect_match("${output}" "Depends: ([^\n]*[ ,])?${dependency}[ ,\n]" "the package's dependencies")
endforeach()

run_checked(0 ${DPKG_DEB} --contents ${package})
string(REGEX MATCHALL "\\./usr/[^\n ]*[^/\n ]\n" files "${output}")
string(REPLACE "\n" "" files "${files}")
list(SORT files)
set(expected ./usr/bin/deck ./usr/bin/jointgen ./usr/bin/twoscale ./usr/share/twoscale/joint_database/bolt.toml
    ./usr/share/twoscale/joint_database/screw.toml ./usr/share/twoscale/joint_database/weld.toml ./usr/share/twoscale/report.py)
if(NOT files STREQUAL expected)
  message(FATAL_ERROR "the package holds\n  ${files}\nexpected\n  ${expected}")
endif()

run_checked(0 ${DPKG_DEB} --extract ${package} ${WORK}/root)
run_checked(0 ${WORK}/root/usr/bin/jointgen database list)
expect_match("${output}" "(^|\n)bolt-M6 " "the packaged jointgen's database list")
