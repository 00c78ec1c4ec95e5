cmake_minimum_required(VERSION 3.18)
project(platebif VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Every executable (platebif, the test binaries, the benchmarks, the fuzzers)
# lands at the top of the build tree: build/platebif, as the README says.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# compile_commands.json for clang-tidy (scripts/check_style.sh) and editors.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# BUILD_TESTING (default ON) builds the tests; PLATEBIF_BUILD_BENCH the benchmarks.
include(CTest)
option(PLATEBIF_BUILD_BENCH "build the benchmarks (bench/)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(PLATEBIF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

set(PLATEBIF_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# A second, instrumented build (scripts/run_sanitizers.sh): every target of
# this tree compiled and linked with -fsanitize=<list>, any finding fatal.
set(PLATEBIF_SANITIZE "" CACHE STRING "sanitizers for every target, e.g. address,undefined (empty: none)")
# The flags below that change the code's ABI or runtime (-march, -fsanitize)
# are usage requirements of every layer (PUBLIC), so an installed package
# hands them on to a library user's program (cmake/PlatebifLayers.cmake).
set(PLATEBIF_PUBLIC_COMPILE_OPTIONS "")
set(PLATEBIF_PUBLIC_LINK_OPTIONS "")
if(PLATEBIF_SANITIZE)
  list(APPEND PLATEBIF_PUBLIC_COMPILE_OPTIONS -fsanitize=${PLATEBIF_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  list(APPEND PLATEBIF_PUBLIC_LINK_OPTIONS -fsanitize=${PLATEBIF_SANITIZE})
endif()

# Eigen's dense kernels (the products, factorizations and reductions that are
# most of a trace's time) are compiled for the build machine's vector units:
# -march=native enables AVX2/AVX-512 and FMA where the CPU has them, measured
# 1.3x (n = 32) to 2x (n = 128) on a whole strip trace (bench/RESULTS.md).
# The README's commands build on the machine that runs platebif; turn this off
# for a binary meant for other x86-64 machines (e.g. a distribution package).
option(PLATEBIF_NATIVE "compile for the build machine's CPU (-march=native)" ON)
if(PLATEBIF_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native PLATEBIF_COMPILER_HAS_MARCH_NATIVE)
  if(PLATEBIF_COMPILER_HAS_MARCH_NATIVE)
    list(APPEND PLATEBIF_PUBLIC_COMPILE_OPTIONS -march=native)
    # GCC 12 reports its own AVX-512 intrinsics' deliberately undefined
    # operands (_mm256_undefined_pd) as maybe-uninitialized once Eigen inlines
    # them: thousands of false positives (GCC bug 105593, fixed in GCC 13).
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      add_compile_options(-Wno-maybe-uninitialized)
    endif()
  else()
    message(STATUS "platebif: the compiler does not accept -march=native; building for its default target")
  endif()
endif()

# The Python module platebif (python/, docs/python.md): a pybind11 extension
# over the cli layer, so every layer is compiled position-independent (-fPIC)
# to be linked into it. Off by default in an instrumented build: an extension
# built with -fsanitize would need the sanitizer runtime loaded before the
# Python interpreter; the release build tests the module.
if(PLATEBIF_SANITIZE OR PLATEBIF_FUZZ)
  set(platebif_python_default OFF)
else()
  set(platebif_python_default ON)
endif()
option(PLATEBIF_PYTHON "build the Python module platebif (python/; needs pybind11-dev, python3-dev)"
       ${platebif_python_default})
if(PLATEBIF_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

option(PLATEBIF_FUZZ "Build the libFuzzer targets of fuzz/ (clang++ only)" OFF)
if(PLATEBIF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PLATEBIF_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # The project's code is instrumented (address, undefined, fuzzer coverage);
  # Boost, SUNDIALS and the C++ library come from Debian uninstrumented.
  set(PLATEBIF_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_compile_options(${PLATEBIF_SANITIZERS} -fsanitize=fuzzer-no-link)
endif()

# The layers, lowest first; each folder is one static library that links only
# the layer below it (docs/development.md, Layout). The check fails the build when a file
# includes a header of a layer above its own.
add_custom_target(platebif_layer_check
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake
  COMMENT "Checking that includes point down the layers")
include(cmake/PlatebifLayers.cmake)
foreach(layer io core continuation problems settings studies output cli)
  add_subdirectory(${layer})
endforeach()
target_compile_definitions(platebif_cli PRIVATE PLATEBIF_VERSION="${PROJECT_VERSION}")

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(PLATEBIF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PLATEBIF_FUZZ)
  add_subdirectory(fuzz)
endif()
# After tests/: the module joins the platebif_tests target and its pytest suite CTest.
if(PLATEBIF_PYTHON)
  add_subdirectory(python)
endif()

# cmake --install build [--prefix DIR]: the executable, the shipped scenes,
# the man page (docs/platebif.1, written by hand), and for library users the
# layers' static libraries with their headers and a CMake package
# (find_package(platebif) then link platebif::platebif_cli or any lower layer).
include(GNUInstallDirs)
install(TARGETS platebif RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/platebif/scenes
        FILES_MATCHING PATTERN "*.ini")
install(FILES ${PROJECT_SOURCE_DIR}/docs/platebif.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
get_property(platebif_layer_targets GLOBAL PROPERTY PLATEBIF_LAYER_TARGETS)
install(TARGETS ${platebif_layer_targets} EXPORT platebifTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(layer io core continuation problems settings studies output cli)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/platebif
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT platebifTargets NAMESPACE platebif:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/platebif)
install(FILES ${PROJECT_SOURCE_DIR}/cmake/platebifConfig.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/platebif)
