# The Python package `foglab` (docs/studies.md): the pybind11 module foglab._foglab over the library's typed calls,
# and the pure-Python parts (foglab/*.py: the results' attributes, studies on Dask). Built into
# build/python/foglab, importable with PYTHONPATH=build/python; `cmake --install` puts the package into the
# interpreter's site directory under the prefix and the `foglab-study` script into bin/.
# Debian's /usr/bin/python3 by path: another python3 may come first on PATH and lack numpy.
set(FOGLAB_PYTHON /usr/bin/python3 CACHE FILEPATH "the Python interpreter the package is built for")
if(NOT EXISTS ${FOGLAB_PYTHON})
  message(FATAL_ERROR "foglab: ${FOGLAB_PYTHON} is missing (make deps installs Debian's python3 and pybind11), or "
                      "configure with -DFOGLAB_BUILD_PYTHON=OFF")
endif()
set(PYTHON_EXECUTABLE ${FOGLAB_PYTHON} CACHE FILEPATH "" FORCE)  # pybind11's FindPythonLibsNew
find_package(pybind11 2.6 CONFIG REQUIRED)

# The site directory relative to the prefix: the interpreter's own site directory for installs (Debian's
# /usr/local/lib/python3.11/dist-packages) relative to its prefix (/usr/local), so that the default prefix installs
# where /usr/bin/python3 looks, and another prefix holds the same layout (PYTHONPATH=PREFIX/<that folder>).
execute_process(COMMAND ${FOGLAB_PYTHON} -c [=[
import os, sys, sysconfig
p = sysconfig.get_path('platlib')
print(os.path.relpath(p, '/usr/local' if p.startswith('/usr/local/') else sys.prefix))
]=] OUTPUT_VARIABLE site_rel OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set(FOGLAB_PYTHON_SITE_DIR ${site_rel} CACHE STRING "the package's install folder, relative to the prefix")

set(package_dir ${PROJECT_BINARY_DIR}/python/foglab)
# NO_EXTRAS: no LTO (a link of minutes on two cores, and its own warnings); visibility stays hidden.
pybind11_add_module(foglab_python MODULE NO_EXTRAS src/module.cpp src/results.cpp)
target_link_libraries(foglab_python PRIVATE foglab::procedures foglab::report foglab::cli_lib)
target_include_directories(foglab_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
foglab_target_options(foglab_python)
set_target_properties(foglab_python PROPERTIES OUTPUT_NAME _foglab LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python files, copied beside the module on every build that changed them.
file(GLOB py_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/foglab/*.py)
set(py_outputs "")
foreach(src ${py_sources})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src}
                     ${package_dir}/${name} DEPENDS ${src} VERBATIM)
  list(APPEND py_outputs ${package_dir}/${name})
endforeach()
add_custom_target(foglab_python_files ALL DEPENDS ${py_outputs})
add_dependencies(foglab_python foglab_python_files)

install(TARGETS foglab_python LIBRARY DESTINATION ${FOGLAB_PYTHON_SITE_DIR}/foglab)
install(FILES ${py_sources} DESTINATION ${FOGLAB_PYTHON_SITE_DIR}/foglab)
# foglab-study: the study runner, finding the package under its own prefix first.
configure_file(foglab-study.in ${PROJECT_BINARY_DIR}/python/foglab-study @ONLY)
install(PROGRAMS ${PROJECT_BINARY_DIR}/python/foglab-study DESTINATION ${CMAKE_INSTALL_BINDIR})
