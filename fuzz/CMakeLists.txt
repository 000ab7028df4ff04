# The fuzz targets (docs/reliability.md). Each <name>_fuzz.cpp defines LLVMFuzzerTestOneInput and has a seed corpus in
# corpus/<name>/ (and a dictionary <name>.dict where useful).
#  - FOGLAB_FUZZ=ON (clang only; `make fuzz`): libFuzzer binaries fuzz_<name>, everything built with
#    -fsanitize=fuzzer-no-link,address,undefined (set by the top-level CMakeLists.txt).
#  - otherwise (gcc, the normal build): the same targets linked with replay_main.cpp, a plain driver; with the tests on,
#    ctest `fuzz_replay.<name>` runs each over its corpus once, so `make test` and `make sanitize` replay every corpus.
set(FOGLAB_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

add_library(foglab_fuzz_support STATIC scratch_file.cpp)
target_link_libraries(foglab_fuzz_support PUBLIC foglab::core)
target_include_directories(foglab_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
foglab_target_options(foglab_fuzz_support)

# foglab_add_fuzz(NAME SOURCE file.cpp DEPS ... [DEFINES ...]): fuzz_NAME, its corpus corpus/NAME.
function(foglab_add_fuzz name)
  cmake_parse_arguments(ARG "" "SOURCE" "DEPS;DEFINES" ${ARGN})
  if(FOGLAB_FUZZ)
    add_executable(fuzz_${name} ${ARG_SOURCE})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    add_executable(fuzz_${name} ${ARG_SOURCE} replay_main.cpp)
  endif()
  target_link_libraries(fuzz_${name} PRIVATE foglab_fuzz_support ${ARG_DEPS})
  target_compile_definitions(fuzz_${name} PRIVATE ${ARG_DEFINES})
  foglab_target_options(fuzz_${name})
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(NOT EXISTS ${FOGLAB_FUZZ_CORPUS}/${name})
    message(FATAL_ERROR "fuzz target ${name} has no seed corpus ${FOGLAB_FUZZ_CORPUS}/${name}")
  endif()
  if(FOGLAB_BUILD_TESTS)
    if(FOGLAB_FUZZ)
      set(replay fuzz_${name} -runs=0 ${FOGLAB_FUZZ_CORPUS}/${name})
    else()
      set(replay fuzz_${name} ${FOGLAB_FUZZ_CORPUS}/${name})
    endif()
    add_test(NAME fuzz_replay.${name} COMMAND ${replay})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  add_dependencies(foglab_fuzz_targets fuzz_${name})
endfunction()

add_custom_target(foglab_fuzz_targets)
set(files_dir FOGLAB_FUZZ_FILES="${CMAKE_CURRENT_SOURCE_DIR}/files")
foglab_add_fuzz(gyro_config SOURCE gyro_config_fuzz.cpp DEPS foglab::config DEFINES ${files_dir})
foglab_add_fuzz(board_config SOURCE board_config_fuzz.cpp DEPS foglab::config
                DEFINES FOGLAB_FUZZ_BOARD_DIR="${PROJECT_SOURCE_DIR}/examples/board")
foglab_add_fuzz(crosstalk_table SOURCE crosstalk_table_fuzz.cpp DEPS foglab::config)
foreach(format csv tsv plain jsonl npy)
  set(suffix .${format})
  if(format STREQUAL "plain")
    set(suffix .txt)
  endif()
  foglab_add_fuzz(log_${format} SOURCE log_reader_fuzz.cpp DEPS foglab::io DEFINES FOGLAB_FUZZ_LOG_SUFFIX="${suffix}")
endforeach()
foglab_add_fuzz(quantity SOURCE quantity_fuzz.cpp DEPS foglab::core)
if(FOGLAB_BUILD_REPORT)
  foglab_add_fuzz(cli_args SOURCE cli_args_fuzz.cpp DEPS foglab::cli_lib)
endif()
