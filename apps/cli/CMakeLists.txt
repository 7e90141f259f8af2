include(GNUInstallDirs)
file(GLOB CADSEG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The verbs whose code needs Open CASCADE (STEP in or out) run in a second
# executable, cadseg-occt, that `cadseg` execs once it has parsed such a verb
# (common.cpp, requireOcct). So `cadseg` itself does not load OCCT's ~60
# shared libraries: 0.14 -> 0.02 s to start, 38 -> 10 MB of resident memory
# before any mesh is read (bench/README.md). Both parse the same options from
# the same cmd_*.cpp; only cadseg-occt is compiled with CADSEG_HAVE_OCCT.
set(CADSEG_OCCT_VERB_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_tessellate.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_transfer.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cmd_brep.cpp)
add_executable(cadseg_cli ${CADSEG_CLI_SOURCES})
set_target_properties(cadseg_cli PROPERTIES OUTPUT_NAME cadseg RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(cadseg_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${HTTPLIB_INCLUDE_DIR})
target_link_libraries(cadseg_cli PRIVATE cadseg cadseg_synth CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt ${HTTPLIB_LIBRARY})
if(TARGET cadseg_step AND TARGET cadseg_brep)
  add_executable(cadseg_occt ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/common.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/params.cpp ${CADSEG_OCCT_VERB_SOURCES})
  set_target_properties(cadseg_occt PROPERTIES OUTPUT_NAME cadseg-occt RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_include_directories(cadseg_occt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(cadseg_occt PRIVATE cadseg cadseg_step cadseg_brep CLI11::CLI11 nlohmann_json::nlohmann_json
                        fmt::fmt)
  # Where `cadseg` looks for it: beside itself (the build folder), then in
  # the installed libexec folder relative to its own bin folder.
  file(RELATIVE_PATH CADSEG_OCCT_REL ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBEXECDIR}/cadseg)
  target_compile_definitions(cadseg_cli PRIVATE CADSEG_OCCT_HELPER="cadseg-occt"
                             CADSEG_OCCT_HELPER_INSTALLED="${CADSEG_OCCT_REL}/cadseg-occt")
  add_dependencies(cadseg_cli cadseg_occt)
endif()
# The viewer page is compiled in, so `cadseg view` needs no files at run time:
# web/viewer.html with each <script src="NAME.js"></script> replaced by
# web/NAME.js inline (the page also opens from web/ as it is).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/viewer.html)
file(READ ${PROJECT_SOURCE_DIR}/web/viewer.html VIEWER_HTML)
foreach(js viewer colours panel plot)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/${js}.js)
  file(READ ${PROJECT_SOURCE_DIR}/web/${js}.js VIEWER_JS)
  string(REPLACE "<script src=\"${js}.js\"></script>" "<script>\n${VIEWER_JS}</script>" VIEWER_HTML "${VIEWER_HTML}")
endforeach()
if(VIEWER_HTML MATCHES "<script src=")
  message(FATAL_ERROR "web/viewer.html loads a script that apps/cli/CMakeLists.txt does not inline")
endif()
configure_file(viewer_html.h.in ${CMAKE_CURRENT_BINARY_DIR}/viewer_html.h @ONLY)
target_include_directories(cadseg_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
