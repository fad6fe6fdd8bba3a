# Recorded pedestrians: the trajectory data sets' readers, Table I's prediction protocol
# (porca predict) and recorded clips as scenarios (porca import).
add_library(porca_data STATIC import.cpp predict.cpp trajectories.cpp)
target_include_directories(porca_data PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/porca>)
target_link_libraries(porca_data PUBLIC porca_sim OpenMP::OpenMP_CXX PRIVATE porca_flags)
