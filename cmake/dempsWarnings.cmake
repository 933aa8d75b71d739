# Flags for demps' own tests, benchmarks and examples. Never applied to consumers of demps::demps.
add_library(demps_project_options INTERFACE)
# Our own objects that do not link demps::demps (the Catch2 main) are C++20 too: Clang 14 defaults to
# C++14, where Catch2 leaves out the std::string_view printer that the C++20 test files then call.
target_compile_features(demps_project_options INTERFACE cxx_std_20)
target_compile_options(demps_project_options INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${DEMPS_WERROR}>:-Werror>)
if(DEMPS_SANITIZE)
  target_compile_options(demps_project_options INTERFACE
    -fsanitize=${DEMPS_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(demps_project_options INTERFACE -fsanitize=${DEMPS_SANITIZE})
endif()

# demps_add_program(name source...) : an executable of ours, linked to demps with our flags.
function(demps_add_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE demps::demps demps_project_options)
endfunction()
