# installation: where the tools find what they read at run time (installation/locate.hpp), and
# the installed layout's data folder, TWOSCALE_DATA_DESTINATION (share/twoscale), which the
# install rules of database/ and batch/ put their files under.
set(TWOSCALE_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/${PROJECT_NAME} PARENT_SCOPE)
# The executables find the data folder relative to themselves, so a prefix can be moved.
file(RELATIVE_PATH data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/${PROJECT_NAME})

add_library(installation src/locate.cpp)
target_include_directories(installation PUBLIC include)
target_compile_features(installation PUBLIC cxx_std_20)
target_compile_definitions(installation PRIVATE TWOSCALE_DATA_FROM_BIN="${data_from_bin}"
                                                TWOSCALE_BUILD_TREE_BIN="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
