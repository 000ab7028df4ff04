cmake_minimum_required(VERSION 3.25)
project(foglab VERSION 0.1.0 DESCRIPTION "Digital closed-loop fiber-optic gyroscope laboratory" LANGUAGES CXX)

option(FOGLAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FOGLAB_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(FOGLAB_WERROR "Treat warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(FoglabTargets)

add_subdirectory(src/foglab)

if(FOGLAB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FOGLAB_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
