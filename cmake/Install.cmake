# The installed package: `cmake --install build --prefix P` puts the libraries, the headers under
# P/include/mrsc/ and mrscConfig.cmake in P/lib/cmake/mrsc, so that find_package(mrsc 0.1) gives the
# targets mrsc::mrsc (everything) and one per layer (mrsc::model, mrsc::verifier, mrsc::synth, ...).
include(CMakePackageConfigHelpers)

# The layer libraries with their exported names; each also gets the same mrsc:: ALIAS, so that a
# project using add_subdirectory(mrsc) writes the same target names as one using find_package.
set(MRSC_EXPORTED_TARGETS
  mrsc_headers:headers mrsc_gmp:gmp mrsc_suitesparse:suitesparse mrsc_util:util
  mrsc_model:model mrsc_world:world mrsc_parse:parse mrsc_montecarlo:montecarlo
  mrsc_construction:construction mrsc_solver:solver mrsc_chain:chain mrsc_analysis:analysis
  mrsc_checks:checks mrsc_verifier:verifier mrsc_synth:synth)
add_library(mrsc_all INTERFACE)
target_link_libraries(mrsc_all INTERFACE mrsc_synth mrsc_verifier mrsc_montecarlo mrsc_construction mrsc_parse)
list(APPEND MRSC_EXPORTED_TARGETS mrsc_all:mrsc)
if(TARGET mrsc_api)
  target_link_libraries(mrsc_all INTERFACE mrsc_api)  # the facade, mrsc/mrsc.hpp
  list(APPEND MRSC_EXPORTED_TARGETS mrsc_api:api)
endif()

set(_installed)
foreach(pair ${MRSC_EXPORTED_TARGETS})
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 target)
  list(GET pair 1 name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(mrsc::${name} ALIAS ${target})
  list(APPEND _installed ${target})
endforeach()

install(TARGETS ${_installed} EXPORT mrscTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})  # mrsc::headers carries the include directory
install(TARGETS mrsc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The headers, folder by folder, as the build tree's include/mrsc/ links them (cmake/Headers.cmake).
set(_pairs ${MRSC_HEADER_DIRS})
while(_pairs)
  list(POP_FRONT _pairs _name _dir)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrsc/${_name}
    FILES_MATCHING PATTERN "*.hpp")
endwhile()
install(FILES ${PROJECT_SOURCE_DIR}/api/mrsc.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrsc)

set(MRSC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mrsc)
install(EXPORT mrscTargets NAMESPACE mrsc:: DESTINATION ${MRSC_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mrscConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mrscConfig.cmake INSTALL_DESTINATION ${MRSC_CMAKE_DIR})
# 0.x: a minor version may change the interface, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mrscConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mrscConfig.cmake ${PROJECT_BINARY_DIR}/mrscConfigVersion.cmake
  DESTINATION ${MRSC_CMAKE_DIR})
