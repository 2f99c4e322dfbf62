cmake_minimum_required(VERSION 3.20)
# -O2 rather than CMake's -O3 by default: GCC 12 emits false -Warray-bounds/-Wstringop positives
# from inlined std::vector code at -O3. Set before project() and not forced, so a
# -DCMAKE_CXX_FLAGS_RELEASE=... of the user's still wins. (Some numbers in docs/benchmarks.md
# were measured at -O3.)
if(NOT DEFINED CMAKE_CXX_FLAGS_RELEASE)
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Flags of the Release build type")
endif()
project(quasar VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUASAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUASAR_BUILD_TESTS "Build the unit tests" ON)
option(QUASAR_BUILD_BENCH "Build the benchmarks (needs BuDDy and Google Benchmark; on in the release preset)" OFF)
option(QUASAR_WERROR "Treat compiler warnings as errors (on in every preset, so in CI)" ON)
option(QUASAR_FUZZ "Build the libFuzzer targets in tests/fuzz (clang++ only; the fuzz preset)" OFF)

# ccache, when installed, makes rebuilds across checkouts cheap (scripts/install-deps.sh adds it).
find_program(QUASAR_CCACHE ccache)
if(QUASAR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${QUASAR_CCACHE}")
endif()

# The warnings of quasar's own code: one interface target that every module links PUBLIC, so
# the CLI, tests, benchmarks, fuzzers and the Python module get them too (third-party headers
# come in as system includes and are exempt).
add_library(quasar_warnings INTERFACE)
target_compile_options(quasar_warnings INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor
                       $<$<BOOL:${QUASAR_WERROR}>:-Werror>)
# GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string operator+ at -O2
# (GCC bug 105329); the warning is disabled for that compiler only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(quasar_warnings INTERFACE -Wno-restrict)
endif()
if(QUASAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_compile_definitions(QUASAR_SANITIZE=1)  # tests/common/workload.hpp reads it
  # GCC 12 at -O1 with ASan reports false -Wmaybe-uninitialized inside libstdc++'s <regex>
  # (std::function in its NFA states) for the one test file that uses std::regex; the
  # release build keeps the warning there, and every other file keeps it in both builds.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_source_files_properties("${CMAKE_SOURCE_DIR}/tests/io/prism_test.cpp"
                                PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
if(QUASAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "QUASAR_FUZZ needs clang++ (libFuzzer): cmake --preset fuzz")
  endif()
  # Coverage instrumentation for every library; the targets add -fsanitize=fuzzer at link.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the reference inputs live (../shared beside the checkout); tests read them from here.
set(QUASAR_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "Path to the shared/ folder")
get_filename_component(QUASAR_SHARED_DIR "${QUASAR_SHARED_DIR}" ABSOLUTE)

find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

# One static library per module, from every .cpp in src/<module>/ (so adding a file needs no edit here).
# Position-independent, so that the installed libquasar (static and shared; every module's
# objects, see cmake/QuasarPackage.cmake) reuses the same objects.
function(quasar_module name)
  file(GLOB _srcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/${name}/*.cpp")
  if(_srcs)
    add_library(quasar_${name} STATIC ${_srcs})
    set_target_properties(quasar_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_include_directories(quasar_${name} PUBLIC "${CMAKE_SOURCE_DIR}/src")
    target_link_libraries(quasar_${name} PUBLIC quasar_warnings ${ARGN})
    set_property(GLOBAL APPEND PROPERTY QUASAR_MODULES quasar_${name})
  else()
    add_library(quasar_${name} INTERFACE)
    target_include_directories(quasar_${name} INTERFACE "${CMAKE_SOURCE_DIR}/src")
    target_link_libraries(quasar_${name} INTERFACE quasar_warnings ${ARGN})
  endif()
endfunction()
# -fPIC would let the compiler assume any global function may be interposed at load time
# (blocking inlining across them); quasar's functions are never interposed.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-semantic-interposition)
endif()

quasar_module(common)
quasar_module(dd quasar_common)
quasar_module(ltlf quasar_dd)
quasar_module(pddl quasar_common)
quasar_module(game quasar_pddl quasar_ltlf quasar_dd Threads::Threads)
quasar_module(synth quasar_game)
quasar_module(play quasar_synth)
quasar_module(io quasar_play nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# Where a build tree's io::domains_dir finds the shipped domains (an installed quasar finds
# <prefix>/share/quasar/domains; $QUASAR_DOMAINS_DIR overrides both).
target_compile_definitions(quasar_io PRIVATE QUASAR_DOMAINS_DIR="${CMAKE_SOURCE_DIR}/domains")
# The façade (src/quasar/quasar.hpp): the documented entry point of the installed library.
quasar_module(quasar quasar_io)
target_compile_definitions(quasar_quasar PRIVATE QUASAR_VERSION="${PROJECT_VERSION}")

file(GLOB _cli_srcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/cli/*.cpp")
add_executable(quasar ${_cli_srcs})
target_link_libraries(quasar PRIVATE quasar_io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(quasar PRIVATE QUASAR_VERSION="${PROJECT_VERSION}")

if(QUASAR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The tests labelled `slow` (each about a second of CPU or more in the release build):
  # `ctest --preset quick` (ctest -LE slow, the inner loop) leaves them out; CI runs every test.
  # One gtest filter per test binary; docs/testing.md lists them.
  set(QUASAR_SLOW_TESTS_dd "DdBuddyDiff.*")
  set(QUASAR_SLOW_TESTS_ltlf "LtlfTranslate.*AgreeWithMona:LtlfTranslate.*AgreesWithMona")
  set(QUASAR_SLOW_TESTS_synth "SymbolicRandom.*:SymbolicEngine.*Arch*:SymbolicEngine.BoundedQualitative:RegretSymbolic.RandomGames*:RegretRandom.*:CheckerMutation.*")
  set(QUASAR_SLOW_TESTS_io "ReferenceVectors.Iros23LargerInstances:ReferenceVectors.BoundedQualitativeGames:StochasticWorlds.SymbolicEngineEqualsExplicit:Goldens.AriaDemoGameAndProduct")
  set(QUASAR_SLOW_TESTS_e2e "SolveCli.EveryExampleMatchesItsReferenceValue:SolveCli.MemoryLimit*:Readme.*:ViewBrowser.*:SolveRegret.IrosInstancesCounts:TrustGolden.AriaExpectValuesRederived:TrustMessages.MemoryLimitMessagesNameTheLimit")
  file(WRITE "${CMAKE_BINARY_DIR}/slow_labels.cmake" "")
  # One test binary per module: tests/<module>/*.cpp -> test_<module>.
  function(quasar_tests name)
    file(GLOB _tsrcs CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/${name}/*.cpp")
    if(name STREQUAL "dd" AND NOT BUDDY_LIB)
      list(FILTER _tsrcs EXCLUDE REGEX "buddy_diff_test\\.cpp$")
    endif()
    if(_tsrcs)
      add_executable(test_${name} ${_tsrcs})
      target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main Threads::Threads)
      # tests/common/*.hpp are included as "tests/common/x.hpp".
      target_include_directories(test_${name} PRIVATE "${CMAKE_SOURCE_DIR}")
      target_compile_definitions(test_${name} PRIVATE
        QUASAR_SHARED_DIR="${QUASAR_SHARED_DIR}" QUASAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
        QUASAR_BINARY="$<TARGET_FILE:quasar>")
      # Only the whole-pipeline tests run the binary; the others must build while the CLI
      # (which links every module) may not.
      if(name STREQUAL "e2e")
        add_dependencies(test_${name} quasar)
      endif()
      # The cases in QUASAR_SLOW_TESTS_<module> (a gtest filter) are labelled `slow` as well.
      if(QUASAR_SLOW_TESTS_${name})
        gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${QUASAR_SLOW_TESTS_${name}}"
                             PROPERTIES LABELS ${name})
        # (a two-label list does not survive gtest_discover_tests' PROPERTIES: the labels of
        # these cases are set by slow_labels.cmake, which ctest reads after the discovery)
        gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${QUASAR_SLOW_TESTS_${name}}"
                             TEST_LIST test_${name}_slow_tests)
        file(APPEND "${CMAKE_BINARY_DIR}/slow_labels.cmake"
             "if(test_${name}_slow_tests)\n  set_tests_properties(\${test_${name}_slow_tests} PROPERTIES LABELS \"${name};slow\")\nendif()\n")
      else()
        gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
      endif()
    endif()
  endfunction()
  # BuDDy is the kernel's differential oracle (tests/dd/buddy_diff_test.cpp); scripts/
  # install-deps.sh installs it, so CI always runs that test. A plain configure without it
  # builds the other kernel tests and says what it left out.
  find_library(BUDDY_LIB bdd)
  if(NOT BUDDY_LIB)
    message(WARNING "quasar: BuDDy (libbdd-dev) not found: the kernel-vs-BuDDy tests are not built")
    set(BUDDY_LIB "")
  endif()
  quasar_tests(dd quasar_dd ${BUDDY_LIB})
  quasar_tests(ltlf quasar_ltlf)
  quasar_tests(pddl quasar_pddl)
  quasar_tests(game quasar_game)
  quasar_tests(synth quasar_synth)
  quasar_tests(io quasar_io)
  quasar_tests(play quasar_io)
  # The whole-pipeline tests run in the release build only (make test-asan excludes them):
  # the sanitizer build does not compile them either.
  if(NOT QUASAR_SANITIZE)
    quasar_tests(e2e quasar_io)
  endif()
  # The paper's sweeps, quick subset: every engine's value must equal the explicit oracle's
  # (bench/figures/figures.py; Debian's python3, which has matplotlib).
  find_program(QUASAR_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(QUASAR_DEBIAN_PYTHON AND NOT QUASAR_SANITIZE)
    add_test(NAME figures_quick
             COMMAND ${QUASAR_DEBIAN_PYTHON} ${CMAKE_SOURCE_DIR}/bench/figures/figures.py --quick
                     --quasar $<TARGET_FILE:quasar>)
    set_tests_properties(figures_quick PROPERTIES LABELS "e2e;figures;slow")
    # The script's own logic: caps, refusal to plot disagreeing engines, claims, provenance.
    add_test(NAME figures_unit
             COMMAND ${QUASAR_DEBIAN_PYTHON} -B -m pytest -q -p no:cacheprovider
                     ${CMAKE_SOURCE_DIR}/bench/figures/test_figures.py)
    set_tests_properties(figures_unit PROPERTIES LABELS "e2e;figures;slow")
    # The robot-types figure (bench/figures/robot_types.py): its parsing and a quick run.
    add_test(NAME figures_robot_types
             COMMAND ${CMAKE_COMMAND} -E env QUASAR_BINARY=$<TARGET_FILE:quasar>
                     ${QUASAR_DEBIAN_PYTHON} -B -m pytest -q -p no:cacheprovider
                     ${CMAKE_SOURCE_DIR}/bench/figures/test_robot_types.py)
    set_tests_properties(figures_robot_types PROPERTIES LABELS "e2e;figures")
  endif()
  # docs/cli.md is the binary's --help (scripts/cli-doc.sh regenerates it).
  add_test(NAME cli_doc
           COMMAND bash -c "'${CMAKE_SOURCE_DIR}/scripts/cli-doc.sh' '$<TARGET_FILE:quasar>' | diff -u '${CMAKE_SOURCE_DIR}/docs/cli.md' - && echo 'docs/cli.md matches --help'")
  set_tests_properties(cli_doc PROPERTIES LABELS e2e)
  # Every tracked C++ file is clang-formatted (scripts/check-format.sh --fix formats them).
  add_test(NAME clang_format COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check-format.sh)
  set_tests_properties(clang_format PROPERTIES LABELS "e2e;slow")
  # No function in src/ over 120 lines (issue 19's rule; the script names the offenders).
  find_program(QUASAR_PYTHON NAMES python3)
  if(QUASAR_PYTHON)
    add_test(NAME function_length
             COMMAND ${QUASAR_PYTHON} -B ${CMAKE_SOURCE_DIR}/scripts/function-lengths.py
                     ${CMAKE_SOURCE_DIR})
    set_tests_properties(function_length PROPERTIES LABELS e2e)
  endif()
  quasar_tests(api quasar_quasar)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_BINARY_DIR}/slow_labels.cmake")
endif()

# The installed package (libquasar static + shared, headers, CMake config, pkg-config) and
# the Python module; both are created once every module above is declared.
include(cmake/QuasarPackage.cmake)
add_subdirectory(python)

if(QUASAR_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(QUASAR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
