# A Debian package of what `cmake --install` puts in place (the three tools, the joint database,
# report.py): `cpack -G DEB` in the build folder, or `cmake --build build --target package`.
# It installs under /usr; the tools find their data in /usr/share/twoscale as they would in any
# other prefix.
set(TWOSCALE_PACKAGE_MAINTAINER "twoscale maintainers <maintainers@users.noreply.twoscale.example>"
    CACHE STRING "The Debian package's Maintainer field")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ${PROJECT_NAME})
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "keyword-deck toolchain for two-scale crash simulation of jointed shell structures")
set(CPACK_PACKAGE_DESCRIPTION
    "deck checks, formats, flattens and compares LS-DYNA keyword decks; jointgen realises bolts, flow-drill screws and spot welds from a joint database as meso-scale models immersed in a shell deck; twoscale runs those decks (explicit, subcycled, under mpirun too) and design studies of them.")
set(CPACK_PACKAGE_CONTACT "${TWOSCALE_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${TWOSCALE_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # twoscale_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# report.py is run with /usr/bin/python3 and draws with matplotlib: no linked library says so.
set(report_dependencies "python3, python3-matplotlib, python3-numpy")
# Debian 12's packages of the shared libraries the tools link; dpkg-shlibdeps finds them itself
# from the binaries where it is installed (dpkg-dev), this list is for where it is not.
set(library_dependencies "libc6, libstdc++6, libgcc-s1, libgomp1, libgmsh4.8, libhdf5-openmpi-103-1, libopenmpi3, libfmt9, libtomlplusplus3, libxml2")
find_program(TWOSCALE_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(TWOSCALE_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${report_dependencies}")
else()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${library_dependencies}, ${report_dependencies}")
endif()
# mpirun, for `mpirun -np N twoscale run`; one process runs without it.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "openmpi-bin")
include(CPack)
