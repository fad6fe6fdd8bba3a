# Examples built with porca's libraries. RockSample: our DESPOT on the standard POMDP its papers
# report (porca despot-bench).
add_library(porca_rocksample STATIC rocksample/rocksample.cpp)
target_include_directories(porca_rocksample PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(porca_rocksample PUBLIC porca_core OpenMP::OpenMP_CXX PRIVATE porca_flags)
