# The installed C++ package: libquasar (static and shared, made of every module's objects),
# the headers under include/quasar/, a CMake package config (find_package(quasar) ->
# quasar::quasar) and a pkg-config file. `cmake --install <build dir> [--prefix P]` installs it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(QUASAR_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/quasar" CACHE STRING
    "Where the CMake package config is installed (relative to the prefix)")

# Deferred to the end of the top-level CMakeLists so that every quasar_module() declared
# anywhere in it (also after this file is included) is part of the library.
function(quasar_define_package)
  get_property(_objs GLOBAL PROPERTY QUASAR_MODULES)
  set(_srcs)
  foreach(_o IN LISTS _objs)
    list(APPEND _srcs $<TARGET_OBJECTS:${_o}>)
  endforeach()
  add_library(quasar_static STATIC ${_srcs})
  add_library(quasar_shared SHARED ${_srcs})
  set_target_properties(quasar_shared PROPERTIES VERSION ${PROJECT_VERSION}
                                                 SOVERSION ${PROJECT_VERSION_MAJOR})
  foreach(_t quasar_static quasar_shared)
    set_target_properties(${_t} PROPERTIES OUTPUT_NAME quasar)
    target_include_directories(${_t} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
      # Headers include each other as "module/x.hpp": both roots are on the path.
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/quasar>)
    target_compile_features(${_t} PUBLIC cxx_std_20)
    # Header-only; only the io headers (not the façade) include it.
    target_link_libraries(${_t} PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
  endforeach()
  add_library(quasar::quasar ALIAS quasar_shared)

  install(TARGETS quasar_static quasar_shared EXPORT quasarTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT quasarTargets NAMESPACE quasar:: DESTINATION ${QUASAR_INSTALL_CMAKEDIR})
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL quasar_define_package)

# The public headers: the façade and the contract headers modules hand each other
# (docs/design.md), with everything they include, and nothing else — no module internals
# (dd/internal.hpp, synth/regret_internal.hpp, ...). tests/install/run.sh compiles each
# installed header on its own, so a public header that includes a private one fails there.
set(QUASAR_PUBLIC_HEADERS
    quasar/quasar.hpp
    common/error.hpp common/limits.hpp common/settings.hpp
    dd/dd.hpp ltlf/dfa.hpp pddl/task.hpp
    game/arena.hpp game/explicit_game.hpp game/symbolic_game.hpp
    synth/solution.hpp synth/regret.hpp)
foreach(_h IN LISTS QUASAR_PUBLIC_HEADERS)
  get_filename_component(_d "${_h}" DIRECTORY)
  install(FILES "${CMAKE_SOURCE_DIR}/src/${_h}" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quasar/${_d})
endforeach()
install(TARGETS quasar RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY "${CMAKE_SOURCE_DIR}/domains/" DESTINATION ${CMAKE_INSTALL_DATADIR}/quasar/domains)

configure_package_config_file("${CMAKE_SOURCE_DIR}/cmake/quasarConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/quasarConfig.cmake" INSTALL_DESTINATION ${QUASAR_INSTALL_CMAKEDIR} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/quasarConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/quasarConfig.cmake" "${CMAKE_BINARY_DIR}/quasarConfigVersion.cmake"
        DESTINATION ${QUASAR_INSTALL_CMAKEDIR})

# pkg-config: paths relative to the .pc file, so the package can be installed under any prefix.
file(RELATIVE_PATH QUASAR_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file("${CMAKE_SOURCE_DIR}/cmake/quasar.pc.in" "${CMAKE_BINARY_DIR}/quasar.pc" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/quasar.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# A test that installs the build and builds examples/cpp against it (not under the
# sanitizers: the uninstrumented example cannot load an instrumented libquasar.so).
if(QUASAR_BUILD_TESTS AND NOT QUASAR_SANITIZE)
  add_test(NAME install_package
           COMMAND bash "${CMAKE_SOURCE_DIR}/tests/install/run.sh" "${CMAKE_BINARY_DIR}"
                   "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/install-test")
  set_tests_properties(install_package PROPERTIES LABELS "install;slow" RUN_SERIAL ON)
endif()
