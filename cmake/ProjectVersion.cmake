# project_version: a library that says the project's version (project() in CMakeLists.txt) and
# the git commit the build was made from, for the tools' --version, messages.log and the reports.
# The commit is taken again before every build (cmake/WriteProjectVersion.cmake).
set(project_version_folder ${CMAKE_BINARY_DIR}/generated)
set(project_version_source ${project_version_folder}/project_version.cpp)
file(CONFIGURE OUTPUT ${project_version_folder}/project_version.hpp CONTENT
     "#pragma once
// The project's version and the git commit this build was made from (\"unknown\" outside a
// checkout; \"-dirty\" with uncommitted changes). Static strings: never freed.
namespace project {
const char* version();
const char* commit();
}  // namespace project
")
set(project_version_write ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${project_version_source}
    -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/WriteProjectVersion.cmake)
execute_process(COMMAND ${project_version_write})
add_custom_target(project_version_commit COMMAND ${project_version_write} BYPRODUCTS ${project_version_source}
                  COMMENT "project version: the commit")
add_library(project_version STATIC ${project_version_source})
add_dependencies(project_version project_version_commit)
target_include_directories(project_version PUBLIC ${project_version_folder})
