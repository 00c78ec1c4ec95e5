# The helpers every folder's CMakeLists.txt uses: one static library per
# layer (its sources listed explicitly), one gtest binary per layer's tests.

# Precompiled headers (PLATEBIF_PCH): the library headers nearly every
# translation unit parses (Eigen, Boost.Program_options, gtest, the standard
# library) compiled once per group of targets with the same flags, then
# reused by every target of the group: measured, six of the heaviest
# translation units (layers and tests) take 74.9 s of CPU without and 51.8 s
# with; `bash bench/build_time.sh` times a whole clean build both ways. A file
# must therefore not configure a library by macros before its includes (none
# does: the precompiled header is read first). Off by default
# when a compiler cache is the launcher (ccache serves the repeated builds and
# does not cache a compile that reads a precompiled header without extra
# configuration), and in the instrumented build (scripts/instrumented_build.sh).
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(platebif_pch_default OFF)
else()
  set(platebif_pch_default ON)
endif()
option(PLATEBIF_PCH "precompile the library headers once per group of targets (faster clean builds)"
       ${platebif_pch_default})

# The groups: one header set each, and what a group's targets link that sets
# flags or macros the precompiled header must share with them.
set(platebif_pch_numerics_headers
    <Eigen/Dense> <algorithm> <cmath> <functional> <limits> <memory> <sstream> <stdexcept> <string> <utility>
    <vector>)
set(platebif_pch_options_headers
    ${platebif_pch_numerics_headers} <boost/program_options.hpp> <chrono> <filesystem> <iostream> <map> <optional>)
set(platebif_pch_tests_numerics_headers
    ${platebif_pch_numerics_headers} <gtest/gtest.h> <filesystem> <fstream> <nlohmann/json.hpp> <random> <regex>)
set(platebif_pch_tests_options_headers
    ${platebif_pch_options_headers} <gtest/gtest.h> <fstream> <nlohmann/json.hpp> <random> <regex>)
set(platebif_pch_numerics_links Eigen3::Eigen)
set(platebif_pch_options_links Eigen3::Eigen Boost::program_options)
set(platebif_pch_tests_numerics_links Eigen3::Eigen GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
set(platebif_pch_tests_options_links Eigen3::Eigen Boost::program_options GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json)

# platebif_precompile_headers(TARGET GROUP): TARGET reuses GROUP's precompiled
# header, made by a target of its own (a library for the layers, an executable
# for the tests: GCC refuses a header precompiled with -fPIC in a -fPIE
# compile), so that no layer waits for another layer's whole build.
function(platebif_precompile_headers target group)
  if(NOT PLATEBIF_PCH)
    return()
  endif()
  set(owner platebif_pch_${group})
  if(NOT TARGET ${owner})
    set(source ${PROJECT_BINARY_DIR}/pch/${owner}.cc)
    if(NOT EXISTS ${source})
      file(WRITE ${source} "// The precompiled header's own translation unit (cmake/PlatebifLayers.cmake).\n")
    endif()
    if(group MATCHES "^tests_")
      add_executable(${owner} EXCLUDE_FROM_ALL ${source})
    else()
      add_library(${owner} OBJECT EXCLUDE_FROM_ALL ${source})
    endif()
    target_compile_options(${owner} PRIVATE ${PLATEBIF_WARNINGS} ${PLATEBIF_PUBLIC_COMPILE_OPTIONS})
    target_link_libraries(${owner} PRIVATE ${platebif_pch_${group}_links})
    target_precompile_headers(${owner} PRIVATE ${platebif_pch_${group}_headers})
  endif()
  target_precompile_headers(${target} REUSE_FROM ${owner})
  # A header precompiled with other flags would be skipped silently (GCC's
  # -Winvalid-pch is a warning): make it an error, so the saving is kept.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Werror=invalid-pch)
  endif()
endfunction()

# platebif_add_layer(NAME SOURCES files... [PUBLIC_DEPS targets...] [PRIVATE_DEPS targets...]
#                    [PRECOMPILED group])
# A layer links the layer directly below it PUBLIC (its headers include that
# layer's headers) and each external library PUBLIC only when one of its
# headers includes the library's headers.
function(platebif_add_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 LAYER "" "PRECOMPILED" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS")
  add_library(${name} STATIC ${LAYER_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/platebif>)
  target_compile_options(${name} PRIVATE ${PLATEBIF_WARNINGS} PUBLIC ${PLATEBIF_PUBLIC_COMPILE_OPTIONS})
  target_link_options(${name} PUBLIC ${PLATEBIF_PUBLIC_LINK_OPTIONS})
  target_link_libraries(${name} PUBLIC ${LAYER_PUBLIC_DEPS} PRIVATE ${LAYER_PRIVATE_DEPS})
  # Every layer's compile waits for the include check (cmake/CheckLayers.cmake).
  add_dependencies(${name} platebif_layer_check)
  set_property(GLOBAL APPEND PROPERTY PLATEBIF_LAYER_TARGETS ${name})
  if(LAYER_PRECOMPILED)
    platebif_precompile_headers(${name} ${LAYER_PRECOMPILED})
  endif()
endfunction()

# platebif_add_tests(NAME LAYER layer_target [PRECOMPILED group] files...)
# A gtest binary over one layer; its tests are discovered into CTest.
function(platebif_add_tests name)
  cmake_parse_arguments(PARSE_ARGV 1 TESTS "" "LAYER;PRECOMPILED" "")
  add_executable(${name} ${TESTS_UNPARSED_ARGUMENTS})
  target_compile_options(${name} PRIVATE ${PLATEBIF_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    PLATEBIF_EXECUTABLE="$<TARGET_FILE:platebif>"
    PLATEBIF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLATEBIF_BUILD_DIR="${PROJECT_BINARY_DIR}"
    PLATEBIF_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
  target_link_libraries(${name} PRIVATE ${TESTS_LAYER} GTest::gtest GTest::gtest_main util)
  # Tests read the JSON files they check with the library the project writes them with.
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
  # CLI tests run the executable; every binary waits for it so a test run sees the current one.
  add_dependencies(${name} platebif)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  add_dependencies(platebif_tests ${name})
  if(TESTS_PRECOMPILED)
    platebif_precompile_headers(${name} ${TESTS_PRECOMPILED})
  endif()
endfunction()
