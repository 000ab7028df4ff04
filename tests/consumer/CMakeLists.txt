# A project outside foglab that uses the installed package (docs/library.md), built and run by the ctest
# package.consumer (cmake/FoglabPackageTest.cmake) with CMAKE_PREFIX_PATH at a fresh install.
cmake_minimum_required(VERSION 3.25)
project(foglab_consumer LANGUAGES CXX)

find_package(foglab 0.1 REQUIRED)

add_executable(foglab_consumer main.cpp)
target_link_libraries(foglab_consumer PRIVATE foglab::foglab)
target_compile_options(foglab_consumer PRIVATE -Wall -Wextra -Werror)
