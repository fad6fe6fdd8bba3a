cmake_minimum_required(VERSION 3.25)
project(porca VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the benchmark is the product, and a Debug build is 20x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PORCA_WERROR "Treat warnings in our code as errors" ON)
option(PORCA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PORCA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PORCA_TSAN "Build with ThreadSanitizer (clang and its libomp, see the tsan preset)" OFF)
option(PORCA_FUZZ "Build the libFuzzer targets in tests/fuzz (clang, see the fuzz preset)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(MPI COMPONENTS CXX QUIET)
option(PORCA_MPI "Build the MPI runner of porca bench (on when CMake finds MPI)" ${MPI_CXX_FOUND})
if(PORCA_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "PORCA_MPI is on but no MPI was found: apt-get install libopenmpi-dev openmpi-bin")
endif()

# Flags for our own targets only (third-party headers come in as SYSTEM includes).
# No -ffast-math, no -march=native: results must be the same on every machine of the kind,
# and floating-point contraction is off so that the same expression rounds the same way
# wherever it is inlined.
add_library(porca_flags INTERFACE)
target_compile_options(porca_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -ffp-contract=off
  $<$<BOOL:${PORCA_WERROR}>:-Werror>)
# GCC 12's -Wrestrict reports std::string's own inlined operator+("literal", string&&) wherever a
# unity batch happens to inline it (GCC bug 105329, a false positive; clang has no such warning).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(porca_flags INTERFACE -Wno-restrict)
endif()
if(PORCA_SANITIZE)
  target_compile_options(porca_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(porca_flags INTERFACE -fsanitize=address,undefined)
endif()
if(PORCA_TSAN)
  target_compile_options(porca_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(porca_flags INTERFACE -fsanitize=thread)
endif()
if(PORCA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PORCA_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  target_compile_options(porca_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(porca_flags INTERFACE -fsanitize=address,undefined)
endif()

# The Python module (python/): on when pybind11 and Debian's Python are found. Debian's numpy and
# pytest belong to /usr/bin/python3, so that is the interpreter unless one is given.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)  # pybind11 takes the Python found above
  find_package(pybind11 CONFIG QUIET)
endif()
option(PORCA_PYTHON "Build the Python module porca (needs pybind11-dev, python3-dev, python3-numpy)" ${pybind11_FOUND})
if(PORCA_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "PORCA_PYTHON is on but pybind11 or Python's headers were not found: "
                        "apt-get install pybind11-dev python3-dev python3-numpy python3-pytest")
  endif()
  # The module is a shared object: the static libraries linked into it must be position independent.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(GNUInstallDirs)  # before the libraries: their install include directory
add_subdirectory(src)
add_subdirectory(examples)
add_subdirectory(apps)
if(PORCA_PYTHON)
  add_subdirectory(python)
endif()

if(PORCA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(PORCA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

# cmake --install: the libraries, their headers (include/porca/<layer>/...), the porca binary and
# porcaConfig.cmake, so that an outside project can find_package(porca) (tests/install/).
include(CMakePackageConfigHelpers)
set(PORCA_LIBRARIES porca_core porca_models porca_sim porca_planners porca_data porca_viz porca_bench)
foreach(lib ${PORCA_LIBRARIES})
  string(REPLACE "porca_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${PORCA_LIBRARIES} porca_flags EXPORT porcaTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS porca RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/porca FILES_MATCHING PATTERN "*.h")
install(EXPORT porcaTargets NAMESPACE porca:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/porca)
configure_package_config_file(cmake/porcaConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/porcaConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/porca)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/porcaConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/porcaConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/porcaConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/porca)
