# Script mode (cmake -P), the ctest package.consumer (tests/CMakeLists.txt): installs the build folder FOGLAB_BUILD_DIR
# into a new prefix and builds tests/consumer against it as another project would, then runs the consumer on
# GYRO_CONFIG. Everything lives in one new folder (mktemp -d) under the build folder, removed when the test passes
# and kept for a look when it fails, so concurrent runs (ctest -j) never share a path.
#   -DFOGLAB_BUILD_DIR= -DBUILD_TYPE= -DCONSUMER_DIR= -DGYRO_CONFIG=
#   -DCXX_COMPILER= -DCXX_LAUNCHER= -DCXX_FLAGS= -DLINKER_FLAGS=   the build's own, so that ccache hits and a
#                                                                  sanitizer build links
foreach(var FOGLAB_BUILD_DIR BUILD_TYPE CONSUMER_DIR GYRO_CONFIG CXX_COMPILER)
  if(NOT ${var})
    message(FATAL_ERROR "FoglabPackageTest.cmake: ${var} is required")
  endif()
endforeach()

set(PACKAGE_TEST_NAME package-test)
include(${CMAKE_CURRENT_LIST_DIR}/FoglabPackageTestCommon.cmake)

run("cmake --install" ${CMAKE_COMMAND} --install ${FOGLAB_BUILD_DIR} --prefix ${prefix} --config ${BUILD_TYPE})
# Only the new prefix may provide foglab: no package registry, no other install found by accident.
run("configuring tests/consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${work}/build
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
file(STRINGS ${work}/build/CMakeCache.txt found REGEX "^foglab_DIR:")
if(NOT found MATCHES "=${prefix}/")
  message(FATAL_ERROR "package test: the consumer found foglab elsewhere than ${prefix}: ${found}")
endif()
# Paths relative to the new folder (and no cwd in the hash) let ccache reuse the consumer's object across runs.
run("building tests/consumer" ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${work} CCACHE_NOHASHDIR=1
    ${CMAKE_COMMAND} --build ${work}/build --config ${BUILD_TYPE})
run_shown("foglab_consumer ${GYRO_CONFIG}" ${work}/build/foglab_consumer ${GYRO_CONFIG})
file(REMOVE_RECURSE ${work})
