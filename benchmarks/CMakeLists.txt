# Benchmarks: one executable per file benchmarks/<name>.bench.cpp, never part of the test suite.
# Each prints medians and throughput; see benchmarks/README.md.
file(GLOB demps_benchmarks CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.bench.cpp")
foreach(src IN LISTS demps_benchmarks)
  get_filename_component(stem "${src}" NAME)
  string(REGEX REPLACE "\\.bench\\.cpp$" "" stem "${stem}")
  demps_add_program(bench_${stem} ${src})
  target_include_directories(bench_${stem} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()

# The stability table driver (scripts/stability_table.sh).
add_subdirectory(stability)
