cmake_minimum_required(VERSION 3.18)
project(denseBed VERSION 0.1.0 LANGUAGES C CXX)

# C++17 everywhere: OpenFOAM v1912 headers fail in C++20, GTest 1.12 needs >= 14 (platform.md §5).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

include(CTest)
include(cmake/OpenFOAM1912.cmake)

add_subdirectory(coupling/closures)
add_subdirectory(coupling/cfdDem)
add_subdirectory(liggghts-plugins)
add_subdirectory(foam-solvers)
add_subdirectory(tools/analysis)
add_subdirectory(tools/cli)
add_subdirectory(bench)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
