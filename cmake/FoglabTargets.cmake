# Helpers shared by every folder: one library per layer, one test executable per test folder.

# Warnings and the flags every foglab target gets.
function(foglab_target_options target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_compile_features(${target} INTERFACE cxx_std_20)
    return()
  endif()
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion
                                           -fno-math-errno)
  if(FOGLAB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# foglab_add_layer(NAME SOURCES a.cpp ... DEPS foglab::x ...): the library foglab_NAME, alias foglab::NAME.
function(foglab_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(foglab_${name} STATIC ${ARG_SOURCES})
    target_include_directories(foglab_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(foglab_${name} PUBLIC ${ARG_DEPS})
  else()
    add_library(foglab_${name} INTERFACE)
    target_include_directories(foglab_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(foglab_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(foglab::${name} ALIAS foglab_${name})
  foglab_target_options(foglab_${name})
endfunction()

# foglab_add_test(DIR DEPS ...): every *_test.cpp in tests/DIR becomes one executable foglab_DIR_tests,
# its tests discovered by ctest. No hand-maintained list of test files.
function(foglab_add_test dir)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" tname ${dir})
  add_executable(foglab_${tname}_tests ${sources})
  target_link_libraries(foglab_${tname}_tests PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(foglab_${tname}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(foglab_${tname}_tests PRIVATE
    FOGLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FOGLAB_CLI="$<TARGET_FILE:foglab>")
  foglab_target_options(foglab_${tname}_tests)
  gtest_discover_tests(foglab_${tname}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
