# libFuzzer targets (configure with CXX=clang++ -DCADSEG_FUZZ=ON);
# cadseg_fuzz_targets builds them alone (scripts/fuzz.sh: not the CLI).
file(GLOB CADSEG_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
add_custom_target(cadseg_fuzz_targets)
foreach(src ${CADSEG_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cadseg)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(cadseg_fuzz_targets ${name})
endforeach()
