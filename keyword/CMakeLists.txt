# keyword: LS-DYNA keyword input and output. Knows cards and fields, nothing of physics.
add_library(keyword
  src/card_parser.cpp
  src/deck.cpp
  src/deck_diff.cpp
  src/deck_files.cpp
  src/deck_stats.cpp
  src/define_transformation.cpp
  src/diagnostics.cpp
  src/fortran_number.cpp
  src/include_transform.cpp
  src/line_source.cpp
  src/mesh_rows.cpp
  src/parameters.cpp
  src/reader.cpp
  src/schema.cpp
  src/schema_table.cpp
  src/writer.cpp
)
target_include_directories(keyword PUBLIC include PRIVATE src)
target_compile_features(keyword PUBLIC cxx_std_20)

add_subdirectory(cli)
