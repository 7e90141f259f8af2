# The Python package cadseg: the compiled core cadseg._cadseg plus the
# package's Python files, assembled in BUILD/python/cadseg so that
# PYTHONPATH=BUILD/python imports it from the build tree (ctest does).
# python/setup.py builds the same target for `pip install ./python`.
set(CADSEG_PY_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/cadseg)
pybind11_add_module(_cadseg src/module.cpp src/convert.cpp src/segment.cpp src/batch.cpp)
target_link_libraries(_cadseg PRIVATE cadseg)
set_target_properties(_cadseg PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CADSEG_PY_PACKAGE})

file(GLOB CADSEG_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cadseg/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/cadseg/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/cadseg/py.typed)
set(CADSEG_PY_COPIES)
foreach(f ${CADSEG_PY_FILES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${CADSEG_PY_PACKAGE}/${n} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${CADSEG_PY_PACKAGE}/${n}
                     DEPENDS ${f} COMMENT "cadseg (Python): ${n}")
  list(APPEND CADSEG_PY_COPIES ${CADSEG_PY_PACKAGE}/${n})
endforeach()
add_custom_target(cadseg_python_files ALL DEPENDS ${CADSEG_PY_COPIES})
add_dependencies(_cadseg cadseg_python_files)

if(CADSEG_TESTS)
  # The pytest suite against the build tree and the built `cadseg` (byte
  # comparisons with `cadseg segment`). pytest exits 5 when it collected no
  # test: a failure here like any other non-zero status.
  add_test(NAME Python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 1200 ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};CADSEG_BINARY=$<TARGET_FILE:cadseg_cli>;CADSEG_SHARED_DIR=${CADSEG_SHARED_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
