# libFuzzer targets (opt-in: -DQUASAR_FUZZ=ON with clang++; the `fuzz` preset). The libraries
# are compiled with the fuzzer's coverage instrumentation and ASan+UBSan (set in the
# top-level CMakeLists.txt). Each target links the library it exercises (the scenario
# loader: quasar_io, since settling an algorithm reads the solver registry) or, for the
# exporter and the view readers, only their own sources.
file(READ "${CMAKE_SOURCE_DIR}/domains/franka-hri.pddl" _franka)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/pddl_domain.inc"
  "// Generated from domains/franka-hri.pddl by tests/fuzz/CMakeLists.txt.\n"
  "static const char* const kFrankaDomain = R\"pddl(${_franka})pddl\";\n")
add_executable(fuzz_pddl fuzz_pddl.cpp)
add_executable(fuzz_ltlf fuzz_ltlf.cpp)
# The scenario loader and the registry's settling of its algorithm: the io library itself.
add_executable(fuzz_scenario fuzz_scenario.cpp)
# The PRISM exporter alone (src/io/prism.cpp needs only the game module), checked by the
# tests' independent evaluator of the model text (tests/io/prism_eval.hpp).
add_executable(fuzz_prism fuzz_prism.cpp "${CMAKE_SOURCE_DIR}/src/io/prism.cpp")
target_include_directories(fuzz_prism PRIVATE "${CMAKE_SOURCE_DIR}/tests/io")
# The readers of `quasar view`: the input checks and the pages (no engine, no Graphviz).
add_executable(fuzz_view fuzz_view.cpp "${CMAKE_SOURCE_DIR}/src/io/view_check.cpp"
  "${CMAKE_SOURCE_DIR}/src/io/play_page.cpp" "${CMAKE_SOURCE_DIR}/src/io/dot_text.cpp"
  "${CMAKE_SOURCE_DIR}/src/io/json_text.cpp")
foreach(_t pddl ltlf scenario prism view)
  target_include_directories(fuzz_${_t} PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
  target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_pddl PRIVATE quasar_pddl)
target_link_libraries(fuzz_ltlf PRIVATE quasar_ltlf)
target_link_libraries(fuzz_scenario PRIVATE quasar_io nlohmann_json::nlohmann_json)
target_link_libraries(fuzz_prism PRIVATE quasar_game nlohmann_json::nlohmann_json)
target_link_libraries(fuzz_view PRIVATE quasar_dd nlohmann_json::nlohmann_json)
add_custom_target(fuzz DEPENDS fuzz_pddl fuzz_ltlf fuzz_scenario fuzz_prism fuzz_view)
