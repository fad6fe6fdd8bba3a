# Motion models: Eigen only (no Box2D, no JSON, no I/O, no global state).
# Every source file here (a new planner, model or metric is one file: CONTRIBUTING.md).
file(GLOB_RECURSE porca_models_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(porca_models STATIC ${porca_models_sources})
target_include_directories(porca_models PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/porca>)
target_link_libraries(porca_models PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE porca_flags)
