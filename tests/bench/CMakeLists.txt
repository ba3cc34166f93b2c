# Benchmarks: separate programs, not tests. Only the smoke run below is registered with ctest, so
# that the benchmark keeps building and its correctness checks run on every push; the big run is
#   build/bin/bench_read_mesh            (N = 1,000,000: about 154 MB written to the temp dir)
#   build/bin/bench_numbers              (Google Benchmark: parse_real / parse_integer)
#   build/bin/bench_shell_crush          (52,000-shell tube crush, 1 and 2 threads, cost split)
#   build/bin/bench_hex_block            (64,000 one-point hexahedra compressed, 1 and 2 threads)
#   build/bin/bench_spg_block            (29,791 MC-SPG particles compressed, 1 and 2 threads)
#   build/bin/bench_jointgen             (1,000 M6 bolts realised in a 200,000-shell deck)
if(NOT TWOSCALE_BENCHMARKS)
  return()
endif()

add_executable(bench_read_mesh bench_read_mesh.cpp)
target_link_libraries(bench_read_mesh PRIVATE keyword)

add_executable(bench_shell_crush bench_shell_crush.cpp)
target_link_libraries(bench_shell_crush PRIVATE solver)

add_executable(bench_hex_block bench_hex_block.cpp)
target_link_libraries(bench_hex_block PRIVATE solver)

add_executable(bench_spg_block bench_spg_block.cpp)
target_link_libraries(bench_spg_block PRIVATE solver)

add_executable(bench_jointgen bench_jointgen.cpp)
target_link_libraries(bench_jointgen PRIVATE jointgen_geometry keyword fmt::fmt)
add_test(NAME bench_jointgen_smoke COMMAND bench_jointgen --shells 2000 --bolts 4)
add_test(NAME bench_jointgen_smoke_shared COMMAND bench_jointgen --shells 2000 --bolts 4 --shared-meshes)
set_tests_properties(bench_jointgen_smoke bench_jointgen_smoke_shared PROPERTIES LABELS fast)

add_executable(bench_numbers bench_numbers.cpp)
target_link_libraries(bench_numbers PRIVATE keyword benchmark::benchmark)

# 20,000 nodes + shells (3 MB) and 2,000 *PART blocks, one repetition: a few tenths of a second.
add_test(NAME bench_read_mesh_smoke
         COMMAND bench_read_mesh --n 20000 --parts 2000 --reps 1
                 --dir ${CMAKE_CURRENT_BINARY_DIR}/bench_read_mesh_smoke)
set_tests_properties(bench_read_mesh_smoke PROPERTIES LABELS fast TIMEOUT 120)

# The crush benchmark on a coarse mesh for a few cycles: it keeps building and running.
add_test(NAME bench_shell_crush_smoke COMMAND bench_shell_crush --size 4 --cycles 20)
set_tests_properties(bench_shell_crush_smoke PROPERTIES LABELS fast TIMEOUT 120)

# The hexahedron benchmark on a small block: it keeps building and running.
add_test(NAME bench_hex_block_smoke COMMAND bench_hex_block --n 6 --cycles 20)
set_tests_properties(bench_hex_block_smoke PROPERTIES LABELS fast TIMEOUT 120)

# The particle benchmark on a small block: it keeps building and running.
add_test(NAME bench_spg_block_smoke COMMAND bench_spg_block --n 6 --cycles 20)
set_tests_properties(bench_spg_block_smoke PROPERTIES LABELS fast TIMEOUT 120)
