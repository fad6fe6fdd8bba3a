# Path and speed planners: the baselines, hybrid A*, the intention POMDP and DESPOT.
# Every source file here (a new planner, model or metric is one file: CONTRIBUTING.md).
file(GLOB_RECURSE porca_planners_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(porca_planners STATIC ${porca_planners_sources})
target_include_directories(porca_planners PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/porca>)
target_link_libraries(porca_planners PUBLIC porca_sim OpenMP::OpenMP_CXX PRIVATE porca_flags)
