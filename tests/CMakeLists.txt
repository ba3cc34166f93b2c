# Tests. Labels: `fast` (every push; a few minutes on 2 cores), `slow` (run before resolving an
# issue), `sanitize` (run by CI in the AddressSanitizer build). Benchmarks are separate programs.
include(GoogleTest)

# Where the read-only shared corpus lives (external decks, peer decks); tests only read it.
set(TWOSCALE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Shared read-only data folder")

add_subdirectory(unit)
add_subdirectory(decks)
add_subdirectory(fuzz)
add_subdirectory(bench)
add_subdirectory(verification)
add_subdirectory(validation)
add_subdirectory(golden)
add_subdirectory(stability)
add_subdirectory(accuracy)
add_subdirectory(install)
