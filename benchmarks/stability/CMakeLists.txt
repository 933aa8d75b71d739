# The stability table (issue 6): one driver, one case per process; scripts/stability_table.sh runs it.
demps_add_program(stability_case stability_case.cpp)
target_include_directories(stability_case PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
