# Script mode (cmake -P), the ctest package.python (tests/CMakeLists.txt): installs the build folder into a new prefix
# (mktemp -d under the build folder, removed when the test passes), then imports foglab from PREFIX/SITE_DIR with
# Debian's python3 and no other path (the build tree's package must not be the one found), runs a self-test through
# it, and runs the installed foglab-study script's --help.
#   -DFOGLAB_BUILD_DIR= -DBUILD_TYPE= -DPYTHON= -DSITE_DIR= -DGYRO_CONFIG=
foreach(var FOGLAB_BUILD_DIR BUILD_TYPE PYTHON SITE_DIR GYRO_CONFIG)
  if(NOT ${var})
    message(FATAL_ERROR "FoglabPythonPackageTest.cmake: ${var} is required")
  endif()
endforeach()
set(PACKAGE_TEST_NAME python-package-test)
include(${CMAKE_CURRENT_LIST_DIR}/FoglabPackageTestCommon.cmake)

run("cmake --install" ${CMAKE_COMMAND} --install ${FOGLAB_BUILD_DIR} --prefix ${prefix} --config ${BUILD_TYPE})
set(check [=[
import os, sys, foglab
site = os.path.realpath(sys.argv[1])
assert os.path.realpath(foglab.__file__).startswith(site), foglab.__file__
r = foglab.deadband(foglab.Gyro.load(sys.argv[2]).with_(**{"crosstalk.k": 1e-4, "loop.output_rate_hz": 4000.0}),
                    from_=-60, to=60, sweep_rate=20)
print("foglab", foglab.__version__, "from", foglab.__file__, "half width", r.half_width_deg_per_h, "deg/h")
assert 10 < r.half_width_deg_per_h < 60
]=])
run_shown("import foglab from the prefix" ${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONNOUSERSITE=1
    PYTHONPATH=${prefix}/${SITE_DIR} ${PYTHON} -c "${check}" ${prefix}/${SITE_DIR} ${GYRO_CONFIG})
run("foglab-study --help" ${CMAKE_COMMAND} -E env --unset=PYTHONPATH ${prefix}/bin/foglab-study --help)
file(REMOVE_RECURSE ${work})
