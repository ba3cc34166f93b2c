# database: the joint database's data files (data/*.toml) and the library that reads them.
add_library(database src/joint_database.cpp)
target_include_directories(database PUBLIC include)
target_link_libraries(database PUBLIC installation PRIVATE tomlplusplus::tomlplusplus)
# The build tree's executables read the data files where they are in the source tree (an edit
# takes effect without a build); installed ones read the copy installed beside them.
set(joint_database_installed joint_database)
target_compile_definitions(database PRIVATE TWOSCALE_JOINT_DATABASE_BUILD_TREE="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                            TWOSCALE_JOINT_DATABASE_INSTALLED="${joint_database_installed}")
install(DIRECTORY data/ DESTINATION ${TWOSCALE_DATA_DESTINATION}/${joint_database_installed} FILES_MATCHING PATTERN "*.toml")
