# The Python module (docs/PYTHON.md): porca._porca built with pybind11 against Debian's Python,
# next to the package's Python files in build/<preset>/python/porca, so that
# PYTHONPATH=build/<preset>/python makes `import porca` work from the build tree.
pybind11_add_module(porca_python MODULE
  src/module.cpp src/scenarios.cpp src/world.cpp src/planners.cpp src/bench.cpp src/metrics.cpp)
set_target_properties(porca_python PROPERTIES OUTPUT_NAME _porca
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/porca
  UNITY_BUILD OFF)
target_link_libraries(porca_python PRIVATE porca_bench porca_flags)

set(PORCA_PY_FILES __init__.py env.py benchmark.py)
foreach(f ${PORCA_PY_FILES})
  configure_file(porca/${f} ${CMAKE_CURRENT_BINARY_DIR}/porca/${f} COPYONLY)
endforeach()

# cmake --install: the package into Debian's dist-packages for this Python under the prefix.
set(PORCA_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE PATH
  "Where cmake --install puts the porca Python package (relative to the prefix)")
install(TARGETS porca_python LIBRARY DESTINATION ${PORCA_PYTHON_INSTALL_DIR}/porca)
foreach(f ${PORCA_PY_FILES})
  install(FILES porca/${f} DESTINATION ${PORCA_PYTHON_INSTALL_DIR}/porca)
endforeach()
