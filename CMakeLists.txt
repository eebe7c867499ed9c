cmake_minimum_required(VERSION 3.16)
project(holdfast VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Fixturing and grasping points on 2D and 3D free-form objects")

# C++17, not 20: the libqhullcpp 2020.2 headers do not compile as C++20 with gcc 12.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOLDFAST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HOLDFAST_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(HOLDFAST_BUILD_DATASETS "Build the generator of the reference objects" ON)
option(HOLDFAST_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(HOLDFAST_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only; instruments everything)" OFF)

# The Python module (src/python) needs numpy, which Debian installs for /usr/bin/python3 only: a
# pyenv or virtualenv python3 first on PATH would otherwise be found, without numpy. Pass
# -DPython3_EXECUTABLE=... to build for another interpreter.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development NumPy QUIET)
if(Python3_FOUND AND Python3_NumPy_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  set(holdfast_python_found ON)
else()
  set(holdfast_python_found OFF)
endif()
option(HOLDFAST_BUILD_PYTHON "Build the Python module holdfast (pybind11, numpy) into build/python" ${holdfast_python_found})

include(GNUInstallDirs)

# Position-independent code everywhere: the Python module is a shared object that links the
# static libraries. -fno-semantic-interposition keeps calls within a library inlinable, as
# they are without -fPIC.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()

# Every dependency is a Debian package found by CMake; nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qhull CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)          # no version file in Debian's 9.0: give none
find_package(NLopt CONFIG REQUIRED)             # for the refinement solver (later)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # for the LP check (src/check); no CMake config in 3.11
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.2 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)

# The fuzz targets need the code under test instrumented for coverage and checked by ASan and
# UBSan: every target of the build gets the flags, and tests/fuzz links the libFuzzer driver.
if(HOLDFAST_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HOLDFAST_BUILD_FUZZERS needs clang (libFuzzer): configure a separate build folder with "
                        "-DCMAKE_CXX_COMPILER=clang++ (tests/fuzz/run.sh does)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(holdfast_warnings INTERFACE)
target_compile_options(holdfast_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${HOLDFAST_WARNINGS_AS_ERRORS}>:-Werror>)

# holdfast_library(NAME SOURCES...): the static library of one part of src/, holdfast_NAME, also
# named holdfast::NAME, whose headers its users include as <NAME/...> (from src/).
function(holdfast_library name)
  add_library(holdfast_${name} STATIC ${ARGN})
  add_library(holdfast::${name} ALIAS holdfast_${name})
  target_include_directories(holdfast_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
endfunction()

add_subdirectory(src)
add_subdirectory(solvers)
add_subdirectory(src/check)
add_subdirectory(src/api)
add_subdirectory(src/harness)
add_subdirectory(src/report)
add_subdirectory(src/serve)
add_subdirectory(src/cli)

if(HOLDFAST_BUILD_DATASETS)
  add_subdirectory(datasets)
endif()
if(HOLDFAST_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(HOLDFAST_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
if(HOLDFAST_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
# After the tests: src/python registers the pytest suite when they are built.
if(HOLDFAST_BUILD_PYTHON AND holdfast_python_found)
  add_subdirectory(src/python)
elseif(NOT holdfast_python_found)
  message(STATUS "holdfast: the Python module is skipped: it needs pybind11 (pybind11-dev) and numpy for "
                 "${Python3_EXECUTABLE} (python3-dev python3-numpy); found Python3 ${Python3_FOUND}, "
                 "numpy ${Python3_NumPy_FOUND}, pybind11 ${pybind11_FOUND} (looked for with numpy only)")
else()
  message(STATUS "holdfast: the Python module is off (HOLDFAST_BUILD_PYTHON)")
endif()

# Package config, so that another project can find_package(holdfast) and link holdfast::core.
include(CMakePackageConfigHelpers)
set(HOLDFAST_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/holdfast)
install(EXPORT holdfastTargets NAMESPACE holdfast:: DESTINATION ${HOLDFAST_CMAKE_DIR})
configure_package_config_file(cmake/holdfastConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/holdfastConfig.cmake INSTALL_DESTINATION ${HOLDFAST_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/holdfastConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/holdfastConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/holdfastConfigVersion.cmake
        DESTINATION ${HOLDFAST_CMAKE_DIR})
