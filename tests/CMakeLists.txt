# tests/: Catch2 v2, mirroring the layers. One object holds CATCH_CONFIG_MAIN and nothing else.
add_library(mrsc_catch_main STATIC catch_main.cpp)
target_link_libraries(mrsc_catch_main PUBLIC Catch2::Catch2)

# mrsc_add_test(NAME SOURCES... LIBS ...): one executable, one ctest entry per TEST_CASE.
# Tests labelled slow are not built at all with -DMRSC_BUILD_SLOW_TESTS=OFF (the sanitizer tree of
# make test, which would not run them: ctest -LE slow), which saves their compile time there.
function(mrsc_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if("slow" IN_LIST T_LABELS AND NOT MRSC_BUILD_SLOW_TESTS)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE mrsc_catch_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    MRSC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MRSC_BINARY="$<TARGET_FILE:mrsc>")
  # Some tests run the built binary (MRSC_BINARY): build it first.
  add_dependencies(${name} mrsc)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS "${T_LABELS}")
endfunction()

add_subdirectory(support)
add_subdirectory(lib)
add_subdirectory(verifier)
add_subdirectory(synth)
add_subdirectory(cli)
add_subdirectory(fuzz)
