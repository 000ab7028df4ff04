# Shared by the package tests in script mode (FoglabPackageTest.cmake, FoglabPythonPackageTest.cmake): a new folder
# `work` (mktemp -d under FOGLAB_BUILD_DIR, named PACKAGE_TEST_NAME.XXXXXX) with `prefix` inside it, and run() /
# run_shown(). The including script removes `work` when it passes; a failure keeps it for a look.
execute_process(COMMAND mktemp -d ${FOGLAB_BUILD_DIR}/${PACKAGE_TEST_NAME}.XXXXXX OUTPUT_VARIABLE work
                OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(prefix ${work}/prefix)

# run(WHAT command...): runs the command, quiet unless it fails; then prints its output and stops the test.
# run_shown(WHAT command...): the same, its output printed in any case.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "package test: ${what} failed (${status}); its files are kept in ${work}\n${out}")
  endif()
  message(STATUS "package test: ${what}: ok")
  set(out "${out}" PARENT_SCOPE)
endfunction()
function(run_shown what)
  run("${what}" ${ARGN})
  message("${out}")
endfunction()

