# Generic pieces every layer may use: field tables, the strict JSON reader, text formatting,
# input errors, RNG streams, interval statistics. No model, no world.
add_library(porca_core STATIC field_table.cpp input_file.cpp json_reader.cpp output_file.cpp stats.cpp text_format.cpp)
target_include_directories(porca_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/porca>)
target_link_libraries(porca_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE porca_flags)
