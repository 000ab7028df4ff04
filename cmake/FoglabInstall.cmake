# `cmake --install`: the exported layers as foglab::<layer>, the umbrella foglab::foglab, their headers, the foglab
# executable, and the package config that find_package(foglab) reads (docs/library.md). fmt's CMake is the model.
include(CMakePackageConfigHelpers)

# foglab::foglab: every exported layer this build has (foglab::report only with FOGLAB_BUILD_REPORT). The target is
# foglab_all because `foglab` is the executable.
get_property(foglab_layers GLOBAL PROPERTY FOGLAB_EXPORTED_LAYERS)
add_library(foglab_all INTERFACE)
target_link_libraries(foglab_all INTERFACE ${foglab_layers})
set_target_properties(foglab_all PROPERTIES EXPORT_NAME foglab)
add_library(foglab::foglab ALIAS foglab_all)

set(FOGLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/foglab)
install(TARGETS ${foglab_layers} foglab_all EXPORT foglabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(TARGET foglab)
  install(TARGETS foglab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# The headers of the exported layers, under include/foglab/<layer>/ as in src/foglab/<layer>/.
foreach(layer ${foglab_layers})
  string(REGEX REPLACE "^foglab_" "" dir ${layer})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/foglab/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/foglab
          FILES_MATCHING PATTERN "*.hpp")
endforeach()

install(EXPORT foglabTargets NAMESPACE foglab:: DESTINATION ${FOGLAB_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/foglabConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/foglabConfig.cmake INSTALL_DESTINATION ${FOGLAB_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same major.minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/foglabConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/foglabConfig.cmake ${PROJECT_BINARY_DIR}/foglabConfigVersion.cmake
        DESTINATION ${FOGLAB_CMAKE_DIR})
