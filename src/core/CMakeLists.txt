# Generic pieces every layer may use: field tables, the strict JSON reader, text formatting,
# input errors, RNG streams, interval statistics. No model, no world.
add_library(porca_core STATIC field_table.cpp input_file.cpp json_reader.cpp output_file.cpp stats.cpp text_format.cpp
  version.cpp)

# The build's version (core/version.h), refreshed at every build; only version.cpp depends on it.
set(PORCA_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/porca_build_version.h)
add_custom_target(porca_build_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${PORCA_VERSION_HEADER} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${PORCA_VERSION_HEADER}
  COMMENT "" VERBATIM)
add_dependencies(porca_core porca_build_version)
set_source_files_properties(version.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(porca_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(porca_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/porca>)
target_link_libraries(porca_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE porca_flags)
