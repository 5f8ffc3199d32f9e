# fuzz/: libFuzzer targets for the readers of untrusted text (MRSC_BUILD_FUZZ=ON, clang only; `make fuzz`).
# The libraries are compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt);
# each target links the libFuzzer driver. tests/fuzz replays tests/fuzz-regressions/ through the gcc build.
set(MRSC_FUZZ_TARGETS model_reader rule_text layout_reader property_parser)

add_custom_target(mrsc_fuzz)
foreach(t ${MRSC_FUZZ_TARGETS})
  add_executable(fuzz_${t} ${t}.cpp)
  target_compile_definitions(fuzz_${t} PRIVATE MRSC_FUZZ_MAIN)
  target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  add_dependencies(mrsc_fuzz fuzz_${t})
endforeach()

target_link_libraries(fuzz_model_reader PRIVATE mrsc_parse)
target_link_libraries(fuzz_rule_text PRIVATE mrsc_parse)
target_link_libraries(fuzz_layout_reader PRIVATE mrsc_construction)
# The property parser alone needs only the model library: compile its one source here rather than all
# of mrsc_analysis (Eigen, the solvers) under the fuzzer's instrumentation.
target_sources(fuzz_property_parser PRIVATE ${PROJECT_SOURCE_DIR}/verifier/analysis/PropertyParser.cpp)
target_link_libraries(fuzz_property_parser PRIVATE mrsc_model)
