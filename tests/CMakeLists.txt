# Unit tests: one Catch2 executable per test file, tests/<module>/<header>.test.cpp mirrors
# include/demps/<module>/<header>.hpp. New files are picked up at the next build (CONFIGURE_DEPENDS).
find_package(Catch2 2 REQUIRED)
list(APPEND CMAKE_MODULE_PATH "${Catch2_DIR}")
include(Catch)

add_library(demps_catch_main OBJECT catch_main.cpp)
target_link_libraries(demps_catch_main PUBLIC Catch2::Catch2 demps_project_options)

# demps_add_catch_test(<source> [LABELS l1 l2...]): builds and registers one test file.
function(demps_add_catch_test source)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  file(RELATIVE_PATH rel "${CMAKE_CURRENT_SOURCE_DIR}" "${source}")
  string(REGEX REPLACE "\\.test\\.cpp$|\\.cpp$" "" stem "${rel}")
  string(REPLACE "/" "_" name "test_${stem}")
  demps_add_program(${name} ${source})
  target_link_libraries(${name} PRIVATE demps_catch_main Catch2::Catch2)
  target_compile_definitions(${name} PRIVATE DEMPS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                             DEMPS_PYTHON="${DEMPS_PYTHON}"
                                             DEMPS_EXAMPLES_DIR="${PROJECT_BINARY_DIR}/examples")
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # Test cases tagged [slow] (whole coupled scenes, > 10 s in Release, 20-90x that under the sanitizers'
  # Debug builds) carry the ctest label 'slow' instead: the default suite runs them, the sanitizer stages
  # leave them out (scripts/check-sanitizers.sh).
  catch_discover_tests(${name} TEST_SPEC "~[slow]" TEST_PREFIX "${stem}: " PROPERTIES LABELS "${ARG_LABELS}")
  # The second discovery exists only for files with the tag (else Catch2 warns of an empty list), so CMake
  # re-reads a test file when it changes: a tag added later must not leave its case in neither list.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${source}")
  file(READ "${source}" text)
  string(FIND "${text}" "[slow]" has_slow)
  if(ARG_LABELS STREQUAL "unit" AND has_slow GREATER -1)
    catch_discover_tests(${name} TEST_SPEC "[slow]" TEST_PREFIX "${stem}: " PROPERTIES LABELS slow)
  endif()
endfunction()

# The Debian Python that has vtk and matplotlib (the first python3 on PATH may not).
set(DEMPS_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with python3-vtk9 and python3-matplotlib")

# Long validation runs live under tests/validation and carry the 'validation' label (not in the default run).
# The sanitizer builds leave them out (they would not run there).
option(DEMPS_BUILD_VALIDATION "Build the validation tests (label 'validation')" ON)
file(GLOB_RECURSE demps_unit_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp")
foreach(src IN LISTS demps_unit_tests)
  if(src MATCHES "/examples/" AND NOT DEMPS_BUILD_EXAMPLES)
    continue()  # end-to-end tests of the example programs need them built
  elseif(src MATCHES "/validation/")
    if(DEMPS_BUILD_VALIDATION)
      demps_add_catch_test(${src} LABELS validation)
    endif()
  elseif(NOT src MATCHES "/package/")
    demps_add_catch_test(${src})
  endif()
endforeach()

add_subdirectory(static)

# Every public header compiles on its own: one translation unit per header (off in the sanitizer build,
# where it would only repeat the Release check).
option(DEMPS_HEADER_CHECK "Compile every public header on its own" ON)
if(DEMPS_HEADER_CHECK)
file(GLOB_RECURSE demps_public_headers CONFIGURE_DEPENDS RELATIVE "${PROJECT_SOURCE_DIR}/include"
     "${PROJECT_SOURCE_DIR}/include/demps/*.hpp")
set(header_sources)
foreach(h IN LISTS demps_public_headers)
  string(REPLACE "/" "_" stem "${h}")
  set(tu "${CMAKE_CURRENT_BINARY_DIR}/headers/${stem}.cpp")
  file(CONFIGURE OUTPUT "${tu}" CONTENT "#include <${h}>\n#include <${h}>  // include guard works\n")
  list(APPEND header_sources "${tu}")
endforeach()
add_library(demps_header_check OBJECT ${header_sources})
target_link_libraries(demps_header_check PRIVATE demps::demps demps_project_options)
endif()
