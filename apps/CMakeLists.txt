add_executable(porca porca.cpp cmd_crowd.cpp)
target_link_libraries(porca PRIVATE porca_sim CLI11::CLI11 porca_flags)
