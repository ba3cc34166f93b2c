# database: the joint database's data files (data/*.toml) and the library that reads them.
add_library(database src/joint_database.cpp)
target_include_directories(database PUBLIC include)
target_link_libraries(database PRIVATE tomlplusplus::tomlplusplus)
# The data files are read where they are in the source tree (TWOSCALE_JOINT_DATABASE overrides).
target_compile_definitions(database PRIVATE TWOSCALE_JOINT_DATABASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
