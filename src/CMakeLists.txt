# The core library: each folder is a pipeline stage (see README "Layout").
# The fixtures (synth) and the OCCT code (step) are optional components of
# their own: nothing in the core includes them.
file(GLOB_RECURSE CADSEG_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cluster/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fit/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sparse/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/dense/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/typing/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/batch/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp)
list(APPEND CADSEG_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.cpp ${CMAKE_CURRENT_SOURCE_DIR}/params.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/params_registry.cpp ${CMAKE_CURRENT_SOURCE_DIR}/progress.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/version.cpp)
set(CADSEG_INC ${PROJECT_SOURCE_DIR}/include)
set(CADSEG_GEN_INC ${PROJECT_BINARY_DIR}/include)
configure_file(${CADSEG_INC}/cadseg/version.h.in ${CADSEG_GEN_INC}/cadseg/version.h @ONLY)
file(GLOB CADSEG_HEADERS CONFIGURE_DEPENDS ${CADSEG_INC}/cadseg/*.h)
list(REMOVE_ITEM CADSEG_HEADERS ${CADSEG_INC}/cadseg/synth.h ${CADSEG_INC}/cadseg/step.h)

add_library(cadseg ${CADSEG_SOURCES})
add_library(cadseg::cadseg ALIAS cadseg)
target_sources(cadseg PUBLIC FILE_SET HEADERS BASE_DIRS ${CADSEG_INC} ${CADSEG_GEN_INC}
               FILES ${CADSEG_HEADERS} ${CADSEG_GEN_INC}/cadseg/version.h)
target_compile_features(cadseg PUBLIC cxx_std_20)
target_include_directories(cadseg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Header-only dependencies stay out of the installed link interface; the
# compiled ones are found again by cadsegConfig.cmake (find_dependency).
target_link_libraries(cadseg
  PUBLIC Threads::Threads
  PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen> $<BUILD_INTERFACE:nanoflann::nanoflann>
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> fmt::fmt TBB::tbb tinyobjloader::tinyobjloader)

# Component synth: the built-in fixture parts with exact ground truth.
file(GLOB CADSEG_SYNTH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/synth/*.cpp)
add_library(cadseg_synth ${CADSEG_SYNTH_SOURCES})
add_library(cadseg::synth ALIAS cadseg_synth)
set_target_properties(cadseg_synth PROPERTIES EXPORT_NAME synth)
target_sources(cadseg_synth PUBLIC FILE_SET HEADERS BASE_DIRS ${CADSEG_INC} FILES ${CADSEG_INC}/cadseg/synth.h)
target_include_directories(cadseg_synth PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cadseg_synth PUBLIC cadseg)

# Component step: STEP tessellation with OCCT.
if(CADSEG_HAVE_OCCT)
  file(GLOB CADSEG_STEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/step/*.cpp)
  if(CADSEG_STEP_SOURCES)
    add_library(cadseg_step ${CADSEG_STEP_SOURCES})
    add_library(cadseg::step ALIAS cadseg_step)
    set_target_properties(cadseg_step PROPERTIES EXPORT_NAME step)
    target_sources(cadseg_step PUBLIC FILE_SET HEADERS BASE_DIRS ${CADSEG_INC} FILES ${CADSEG_INC}/cadseg/step.h)
    target_include_directories(cadseg_step PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    # SYSTEM: OCCT's headers trip -Wdeprecated warnings we cannot fix.
    target_include_directories(cadseg_step SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
    target_link_libraries(cadseg_step PUBLIC cadseg PRIVATE TKSTEP TKXSBase TKBRep TKMesh TKTopAlgo TKGeomBase
                          TKGeomAlgo TKG3d TKG2d TKMath TKernel TKShHealing TKBO)
    target_compile_definitions(cadseg_step PUBLIC CADSEG_HAVE_OCCT=1)
  endif()
  # B-rep export (include/cadseg/brep.h).
  file(GLOB CADSEG_BREP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/brep/*.cpp)
  add_library(cadseg_brep ${CADSEG_BREP_SOURCES})
  add_library(cadseg::brep ALIAS cadseg_brep)
  set_target_properties(cadseg_brep PROPERTIES EXPORT_NAME brep)
  target_sources(cadseg_brep PUBLIC FILE_SET HEADERS BASE_DIRS ${CADSEG_INC} FILES ${CADSEG_INC}/cadseg/brep.h)
  target_include_directories(cadseg_brep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(cadseg_brep SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  # TKXDESTEP TKXCAF (libocct-data-exchange-dev), TKLCAF (libocct-ocaf-dev):
  # the STEP written and read through XCAF, its faces named and coloured.
  target_link_libraries(cadseg_brep PUBLIC cadseg PRIVATE TKXDESTEP TKXCAF TKLCAF TKSTEP TKXSBase TKBRep TKTopAlgo
                        TKGeomBase TKGeomAlgo TKG3d TKG2d TKMath TKernel TKShHealing Eigen3::Eigen
                        nlohmann_json::nlohmann_json)
endif()
