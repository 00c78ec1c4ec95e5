# The Python module platebif (docs/python.md): the extension platebif._platebif
# (platebif_module.cc, over the cli layer) and the pure-Python package
# platebif/ copied beside it, so that build/python/platebif/ is the importable
# package (PYTHONPATH=build/python).
# May include: every layer (cmake/CheckLayers.cmake: python sits above cli).

# Debian's interpreter, whose python3-numpy the package uses, unless one is named
# (-DPython3_EXECUTABLE=...): a python3 earlier on PATH (pyenv) may lack NumPy.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "platebif: the Python module needs python3-dev and pybind11-dev (scripts/install_deps.sh); "
                      "or configure with -DPLATEBIF_PYTHON=OFF to build without it")
endif()

set(PLATEBIF_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/platebif)
pybind11_add_module(platebif_python MODULE NO_EXTRAS platebif_module.cc)
set_target_properties(platebif_python PROPERTIES OUTPUT_NAME _platebif LIBRARY_OUTPUT_DIRECTORY ${PLATEBIF_PYTHON_PACKAGE_DIR})
target_compile_options(platebif_python PRIVATE ${PLATEBIF_WARNINGS})
target_link_libraries(platebif_python PRIVATE platebif_cli)

set(platebif_python_sources
  platebif/__init__.py
  platebif/_errors.py
  platebif/_names.py
  platebif/_results.py
  platebif/_scene.py
)
list(TRANSFORM platebif_python_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE platebif_python_paths)
add_custom_target(platebif_python_files
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PLATEBIF_PYTHON_PACKAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${platebif_python_paths} ${PLATEBIF_PYTHON_PACKAGE_DIR}
  DEPENDS ${platebif_python_paths}
  COMMENT "Copying the platebif Python package into ${PLATEBIF_PYTHON_PACKAGE_DIR}")
add_dependencies(platebif_python platebif_python_files)
# The test command builds the module with the tests (scripts/run_tests.sh).
if(TARGET platebif_tests)
  add_dependencies(platebif_tests platebif_python)
endif()

# cmake --install build [--prefix P]: the package into P/PLATEBIF_PYTHON_INSTALL_DIR,
# by default P/lib/python3.X/dist-packages, which Debian's python3 searches for P = /usr/local.
# OPTIONAL: a build of the executable alone (--target platebif) still installs.
set(PLATEBIF_PYTHON_INSTALL_DIR "lib/python3.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the platebif package, relative to the prefix")
install(TARGETS platebif_python LIBRARY DESTINATION ${PLATEBIF_PYTHON_INSTALL_DIR}/platebif OPTIONAL)
install(FILES ${platebif_python_paths} DESTINATION ${PLATEBIF_PYTHON_INSTALL_DIR}/platebif)

# The pytest suite (tests/python/), one CTest test per file so that ctest -j runs them side by side.
if(BUILD_TESTING)
  set(platebif_python_tests
    test_errors.py
    test_interrupt.py
    test_locus_converge.py
    test_modes.py
    test_readme.py
    test_threads.py
    test_trace.py
    test_walkthrough.py
  )
  foreach(test_file IN LISTS platebif_python_tests)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python/${test_file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${test_name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PLATEBIF_EXECUTABLE=$<TARGET_FILE:platebif>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
