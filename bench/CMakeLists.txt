file(GLOB CADSEG_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# make_modes links OCCT only (below), not cadseg nor Google Benchmark.
list(REMOVE_ITEM CADSEG_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/make_modes.cpp)
foreach(src ${CADSEG_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE cadseg cadseg_synth benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE CADSEG_SHARED_DIR="${CADSEG_SHARED_DIR}")
endforeach()

# The failure-mode parts of issue 15 as STEP (bench/modes.sh): OCCT only, so
# it builds in seconds without the library.
if(CADSEG_HAVE_OCCT AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/make_modes.cpp)
  add_executable(make_modes make_modes.cpp)
  target_include_directories(make_modes SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(make_modes PRIVATE TKSTEP TKXSBase TKBRep TKTopAlgo TKPrim TKFillet TKOffset TKBool TKBO
                        TKGeomBase TKGeomAlgo TKG3d TKG2d TKMath TKernel TKShHealing)
endif()
