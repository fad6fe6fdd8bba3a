add_subdirectory(models)
add_subdirectory(sim)
add_subdirectory(planners)
add_subdirectory(bench)
