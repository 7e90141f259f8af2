find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE CADSEG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT TARGET cadseg_step)
  list(FILTER CADSEG_TEST_SOURCES EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/step/")
endif()
if(NOT TARGET cadseg_brep)
  list(FILTER CADSEG_TEST_SOURCES EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/brep/")
endif()
add_executable(cadseg_tests ${CADSEG_TEST_SOURCES})
target_include_directories(cadseg_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${HTTPLIB_INCLUDE_DIR})
target_link_libraries(cadseg_tests PRIVATE cadseg cadseg_synth Eigen3::Eigen GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json fmt::fmt
                      ${HTTPLIB_LIBRARY})  # tests/cli/test_cli_view.cpp: the viewer's HTTP API
if(TARGET cadseg_step)
  # tests/step builds its analytic STEP fixtures with OCCT itself.
  target_include_directories(cadseg_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(cadseg_tests PRIVATE cadseg_step TKSTEP TKXSBase TKBO TKPrim TKTopAlgo TKBRep TKGeomBase
                        TKG3d TKMath TKernel)
endif()
if(TARGET cadseg_brep)
  target_link_libraries(cadseg_tests PRIVATE cadseg_brep)
endif()
# Issue 18: the export formats are read back by Debian's python3 with
# python3-gmsh and python3-meshio (tests/io/read_exports.py); not a python3
# that comes first on PATH (pyenv), which lacks Debian's modules.
find_program(CADSEG_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CADSEG_DEBIAN_PYTHON3)
  set(CADSEG_DEBIAN_PYTHON3 "")
endif()
target_compile_definitions(cadseg_tests PRIVATE
  CADSEG_SHARED_DIR="${CADSEG_SHARED_DIR}"
  CADSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CADSEG_DEBIAN_PYTHON3="${CADSEG_DEBIAN_PYTHON3}"
  CADSEG_BINARY="$<TARGET_FILE:cadseg_cli>")
add_dependencies(cadseg_tests cadseg_cli)
if(CADSEG_SANITIZE)
  target_compile_definitions(cadseg_tests PRIVATE CADSEG_SANITIZED=1)  # timing bars do not apply
endif()
gtest_discover_tests(cadseg_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# Issue 13: no file under src/, apps/, include/ over 400 lines, no function over 120.
find_program(CADSEG_PYTHON3 python3)
if(CADSEG_PYTHON3)
  add_test(NAME Layout.FileAndFunctionSizes
           COMMAND ${CADSEG_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-layout.py --root ${PROJECT_SOURCE_DIR})
  add_test(NAME Layout.CheckerSelfTest COMMAND ${CADSEG_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-layout.py --self-test)
endif()
# Issue 17: `cadseg view` in a real browser: Debian's chromium driven by
# playwright-core (tests/browser, installed from its lockfile by
# scripts/browser-deps.sh; without it the test is skipped, exit 77, unless
# CADSEG_REQUIRE_BROWSER is set as scripts/test.sh does). Run alone: it
# checks page-load and recolour times.
find_program(CADSEG_NODE node)
find_program(CADSEG_CHROMIUM chromium)
if(CADSEG_NODE AND CADSEG_CHROMIUM)
  add_test(NAME Browser.View
           COMMAND ${CADSEG_NODE} ${PROJECT_SOURCE_DIR}/tests/browser/view.test.js $<TARGET_FILE:cadseg_cli>
                   ${CMAKE_CURRENT_BINARY_DIR}/browser ${CADSEG_SHARED_DIR})
  set_tests_properties(Browser.View PROPERTIES LABELS browser TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
                       ENVIRONMENT "CADSEG_CHROMIUM=${CADSEG_CHROMIUM};CADSEG_SANITIZED=$<BOOL:${CADSEG_SANITIZE}>")
endif()
