# The installed tools, in a prefix moved after `cmake --install` (install_relocated.cmake): they
# find their data beside themselves, TWOSCALE_JOINT_DATABASE overrides, and without the data they
# say where they looked (exit 2).
add_test(NAME install_relocated
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_BINARY_DIR}/install-test
                 -DLAP_JOINT=${CMAKE_SOURCE_DIR}/tests/verification/decks/lap_joint.k -DGOLDEN=${CMAKE_SOURCE_DIR}/tests/golden
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_relocated.cmake)
set_tests_properties(install_relocated PROPERTIES LABELS fast TIMEOUT 180)

# The Debian package: its fields, its files, and the unpacked jointgen finding its database.
find_program(TWOSCALE_DPKG_DEB dpkg-deb)
if(TWOSCALE_DPKG_DEB)
  add_test(NAME install_debian_package
           COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND} -DDPKG_DEB=${TWOSCALE_DPKG_DEB} -DBUILD=${CMAKE_BINARY_DIR}
                   -DVERSION=${PROJECT_VERSION} -DWORK=${CMAKE_BINARY_DIR}/install-test-package
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/debian_package.cmake)
  set_tests_properties(install_debian_package PROPERTIES LABELS fast TIMEOUT 120)
endif()
