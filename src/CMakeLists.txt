# One library; each folder is a pipeline stage (see README "Layout").
file(GLOB_RECURSE CADSEG_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cluster/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fit/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sparse/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dense/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/typing/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/synth/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.cpp)
  list(APPEND CADSEG_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.cpp)
endif()
add_library(cadseg ${CADSEG_SOURCES})
target_include_directories(cadseg PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cadseg
  PUBLIC Threads::Threads
  PRIVATE Eigen3::Eigen nanoflann::nanoflann nlohmann_json::nlohmann_json fmt::fmt TBB::tbb tinyobjloader::tinyobjloader)

if(CADSEG_HAVE_OCCT)
  file(GLOB CADSEG_STEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/step/*.cpp)
  if(CADSEG_STEP_SOURCES)
    add_library(cadseg_step ${CADSEG_STEP_SOURCES})
    target_include_directories(cadseg_step PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    # SYSTEM: OCCT's headers trip -Wdeprecated warnings we cannot fix.
    target_include_directories(cadseg_step SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
    target_link_libraries(cadseg_step PUBLIC cadseg PRIVATE TKSTEP TKXSBase TKBRep TKMesh TKTopAlgo TKGeomBase
                          TKGeomAlgo TKG3d TKG2d TKMath TKernel TKShHealing TKBO nlohmann_json::nlohmann_json fmt::fmt)
    target_compile_definitions(cadseg_step PUBLIC CADSEG_HAVE_OCCT=1)
  endif()
endif()
