add_subdirectory(keyword)
add_subdirectory(solver)
add_subdirectory(database)
add_subdirectory(jointgen)
