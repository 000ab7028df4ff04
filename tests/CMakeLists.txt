include(GoogleTest)
# One executable per folder of tests, each *_test.cpp in it picked up by foglab_add_test.
foglab_add_test(support DEPS foglab::core)
foglab_add_test(architecture DEPS foglab::core)
foglab_add_test(core DEPS foglab::core)
foglab_add_test(config DEPS foglab::config)
foglab_add_test(plant DEPS foglab::plant)
foglab_add_test(loop DEPS foglab::loop)
foglab_add_test(stimulus DEPS foglab::stimulus)
foglab_add_test(procedures DEPS foglab::procedures)
foglab_add_test(io DEPS foglab::io)
# The self-test firmware in the loop (hw/, docs/hardware.md); label hw, with hw/'s RTL and firmware tests.
foglab_add_test(hw DEPS foglab::procedures LABELS hw)
# The dead-band validation matrix on gyros other than the paper's (minutes of CPU; left out of make sanitize).
foglab_add_test(validation DEPS foglab::procedures LABELS matrix)
foglab_add_test(analysis DEPS foglab::analysis foglab::io foglab::loop nlohmann_json::nlohmann_json)
if(FOGLAB_BUILD_REPORT)
  foglab_add_test(cli DEPS foglab::cli_lib nlohmann_json::nlohmann_json)
  foglab_add_test(report DEPS foglab::report)
  include(report/browser_tests.cmake)
endif()
# The installed package as another project uses it (docs/library.md; ctest label `package`): cmake --install into a
# fresh prefix under the build folder, then tests/consumer configured with find_package(foglab), built and run.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
add_test(NAME package.consumer
         COMMAND ${CMAKE_COMMAND} -DFOGLAB_BUILD_DIR=${PROJECT_BINARY_DIR} -DBUILD_TYPE=$<CONFIG>
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DGYRO_CONFIG=${PROJECT_SOURCE_DIR}/examples/chen2020.toml
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}"
                 "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${PROJECT_SOURCE_DIR}/cmake/FoglabPackageTest.cmake)
set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 300)
# The Python package (python/tests, pytest; label `python`): every binding against the CLI's --json, errors, arrays,
# threads, studies on a LocalCluster. Alone (RUN_SERIAL): its thread and worker tests want both cores.
if(FOGLAB_BUILD_PYTHON)
  add_test(NAME python.pytest
           COMMAND ${FOGLAB_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 900 RUN_SERIAL TRUE
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;FOGLAB_CLI=$<TARGET_FILE:foglab>;FOGLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # The installed package: cmake --install into a new prefix, then import it from there and run foglab-study.
  add_test(NAME package.python
           COMMAND ${CMAKE_COMMAND} -DFOGLAB_BUILD_DIR=${PROJECT_BINARY_DIR} -DBUILD_TYPE=$<CONFIG>
                   -DPYTHON=${FOGLAB_PYTHON} -DSITE_DIR=${FOGLAB_PYTHON_SITE_DIR}
                   -DGYRO_CONFIG=${PROJECT_SOURCE_DIR}/examples/chen2020.toml
                   -P ${PROJECT_SOURCE_DIR}/cmake/FoglabPythonPackageTest.cmake)
  set_tests_properties(package.python PROPERTIES LABELS "package;python" TIMEOUT 300)
endif()
# The 24 h soak (issue 11): `make soak`, not part of ctest.
add_executable(foglab_soak soak/phase_engine_soak.cpp)
target_link_libraries(foglab_soak PRIVATE foglab::loop GTest::gtest_main)
foglab_target_options(foglab_soak)
