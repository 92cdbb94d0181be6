# Benchmarks of BCC_mesh_3, split by question: Performance/, Quality/, Robustness/, Certificate/.
# Configures alone (`cmake -S benchmark/BCC_mesh_3 -B build-bench`) or from the top-level CMakeLists.txt.

cmake_minimum_required(VERSION 3.16)
project(BCC_mesh_3_Benchmarks CXX)

if(NOT TARGET BCC_mesh_3) # standalone: do what the top-level CMakeLists.txt would have done
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type: Release, Debug, RelWithDebInfo or MinSizeRel" FORCE)
  endif()
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  get_filename_component(BCC_MESH_3_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
  if(DEFINED ENV{BCC_DATA_DIR} AND NOT "$ENV{BCC_DATA_DIR}" STREQUAL "")
    set(_bcc_data_dir_default "$ENV{BCC_DATA_DIR}")
  else()
    set(_bcc_data_dir_default "${BCC_MESH_3_SOURCE_DIR}/build/data")
  endif()
  set(BCC_DATA_DIR "${_bcc_data_dir_default}" CACHE PATH "Folder holding meshes/*.off (see scripts/setup.sh)")
  if(NOT CGAL_DATA_DIR)
    set(CGAL_DATA_DIR "${BCC_DATA_DIR}")
  endif()
  find_package(CGAL REQUIRED)
  add_library(BCC_mesh_3 INTERFACE)
  add_library(CGAL::BCC_mesh_3 ALIAS BCC_mesh_3)
  target_include_directories(BCC_mesh_3 BEFORE INTERFACE "${BCC_MESH_3_SOURCE_DIR}/include")
  target_compile_features(BCC_mesh_3 INTERFACE cxx_std_17)
  target_link_libraries(BCC_mesh_3 INTERFACE CGAL::CGAL)
endif()

# The package headers come before any installed CGAL (benchmark/Alpha_wrap_3 habit).
include_directories(BEFORE ../../include)

# Optional parallelism. BCC_MESH_3_TBB_TARGET is CGAL::TBB_support when TBB was found, empty otherwise, so a
# target can always write `target_link_libraries(<t> PRIVATE ${BCC_MESH_3_TBB_TARGET})`.
find_package(TBB QUIET)
include(CGAL_TBB_support)
if(TARGET CGAL::TBB_support)
  set(BCC_MESH_3_TBB_TARGET CGAL::TBB_support)
  message(STATUS "BCC_mesh_3 benchmarks: TBB found (CGAL::TBB_support)")
else()
  set(BCC_MESH_3_TBB_TARGET "")
  message(STATUS "NOTICE: TBB not found; the BCC_mesh_3 benchmarks are built without parallelism.")
endif()

# bcc_mesh_3_add_benchmark(<target> <source> [TBB] [EXCLUDE_FROM_ALL])
#   Adds the program <target> from <source> (relative to this folder) if that file exists. TBB links
#   ${BCC_MESH_3_TBB_TARGET}; EXCLUDE_FROM_ALL keeps a heavy program (e.g. one that includes make_mesh_3.h:
#   ~66 s and 3.8 GB per translation unit) out of the default build that scripts/test.sh and CI run.
#   Programs see the macros BCC_DEFAULT_DATA_DIR (meshes/*.off folder) and BCC_DEFAULT_SURFACE.
function(bcc_mesh_3_add_benchmark target source)
  cmake_parse_arguments(PARSE_ARGV 2 _bcc "TBB;EXCLUDE_FROM_ALL" "" "")
  if(NOT IS_ABSOLUTE "${source}")
    set(source "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
  endif()
  if(NOT EXISTS "${source}")
    message(STATUS "NOTICE: ${source} does not exist yet; target ${target} will not be compiled.")
    return()
  endif()
  if(_bcc_EXCLUDE_FROM_ALL)
    add_executable(${target} EXCLUDE_FROM_ALL "${source}")
  else()
    add_executable(${target} "${source}")
  endif()
  target_link_libraries(${target} PRIVATE CGAL::BCC_mesh_3 CGAL::CGAL CGAL::Data)
  if(_bcc_TBB AND BCC_MESH_3_TBB_TARGET)
    target_link_libraries(${target} PRIVATE ${BCC_MESH_3_TBB_TARGET})
  endif()
  target_compile_definitions(${target} PRIVATE
    "BCC_DEFAULT_DATA_DIR=\"${BCC_DATA_DIR}\""
    "BCC_DEFAULT_SURFACE=\"${BCC_MESH_3_SOURCE_DIR}/examples/BCC_mesh_3/data/bcc_default_surface.off\"")
endfunction()

# Certificate/: checks the stencil table's dihedral-angle bound (includes exactly the header the mesher uses).
bcc_mesh_3_add_benchmark(bcc_angle_bound Certificate/bcc_angle_bound.cpp)
