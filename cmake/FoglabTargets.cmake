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
  # Position-independent for the Python module (FOGLAB_BUILD_PYTHON), yet linked statically: no symbol of ours is
  # ever interposed, so GCC may inline and clone across a translation unit as it does for -fPIE.
  if(CMAKE_POSITION_INDEPENDENT_CODE)
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
  if(FOGLAB_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# foglab_add_layer(NAME SOURCES a.cpp ... DEPS foglab::x ...): the library foglab_NAME, alias foglab::NAME, installed
# and exported (cmake/FoglabInstall.cmake) as foglab::NAME too unless foglab_keep_internal(NAME) says otherwise. Its
# headers are "foglab/NAME/x.hpp" under src/ in the build tree and under include/ once installed.
function(foglab_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(foglab_${name} STATIC ${ARG_SOURCES})
    set(scope PUBLIC)
  else()
    add_library(foglab_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(foglab_${name} ${scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(foglab_${name} ${scope} ${ARG_DEPS})
  set_target_properties(foglab_${name} PROPERTIES EXPORT_NAME ${name})
  add_library(foglab::${name} ALIAS foglab_${name})
  foglab_target_options(foglab_${name})
  set_property(GLOBAL APPEND PROPERTY FOGLAB_EXPORTED_LAYERS foglab_${name})
endfunction()

# foglab_keep_internal(NAME): the layer foglab_NAME is built but neither installed nor exported.
function(foglab_keep_internal name)
  get_property(layers GLOBAL PROPERTY FOGLAB_EXPORTED_LAYERS)
  list(REMOVE_ITEM layers foglab_${name})
  set_property(GLOBAL PROPERTY FOGLAB_EXPORTED_LAYERS ${layers})
endfunction()

# foglab_without_report(VAR a.cpp ...): the sources that build without the report layer and the CLI. With
# FOGLAB_BUILD_REPORT=OFF a test or bench that includes a foglab/report/ or foglab/cli/ header, or runs the CLI
# (FOGLAB_CLI, support/run_cli.hpp, support/cli_fixture.hpp), is left out; with it ON every source is kept. Reading
# a source makes it a configure dependency, so an edit that changes the answer reconfigures.
function(foglab_without_report var)
  set(kept ${ARGN})
  if(NOT FOGLAB_BUILD_REPORT)
    set(kept "")
    foreach(source ${ARGN})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
      file(STRINGS ${source} needs LIMIT_COUNT 1
           REGEX "FOGLAB_CLI|support/(run_cli|cli_fixture)\\.hpp|foglab/(report|cli)/")
      if(NOT needs)
        list(APPEND kept ${source})
      endif()
    endforeach()
  endif()
  set(${var} ${kept} PARENT_SCOPE)
endfunction()

# foglab_add_test(DIR DEPS ... [LABELS ...]): every *_test.cpp in tests/DIR (but those foglab_without_report leaves out)
# becomes one executable foglab_DIR_tests, its tests discovered by ctest (with the ctest LABELS given). No
# hand-maintained list of test files.
function(foglab_add_test dir)
  cmake_parse_arguments(ARG "" "" "DEPS;LABELS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foglab_without_report(sources ${sources})
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" tname ${dir})
  add_executable(foglab_${tname}_tests ${sources})
  target_link_libraries(foglab_${tname}_tests PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(foglab_${tname}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(foglab_${tname}_tests PRIVATE FOGLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET foglab)
    target_compile_definitions(foglab_${tname}_tests PRIVATE FOGLAB_CLI="$<TARGET_FILE:foglab>")
  endif()
  foglab_target_options(foglab_${tname}_tests)
  set(properties TIMEOUT 600)
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(foglab_${tname}_tests DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()
