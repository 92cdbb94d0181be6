# Benchmarks of BCC_mesh_3, split by question: Performance/, Quality/, Robustness/, Certificate/, Comparison/.
# Configures alone (`cmake -S benchmark/BCC_mesh_3 -B build-bench`) or from the top-level CMakeLists.txt.

cmake_minimum_required(VERSION 3.16)
project(BCC_mesh_3_Benchmarks CXX)

# Build type, C++17, BCC_DATA_DIR, find_package(CGAL), the target CGAL::BCC_mesh_3 and include/ first on the
# include path; a no-op when the top-level CMakeLists.txt has already included it.
include("${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/BCC_mesh_3_package.cmake")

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
#   Adds the program <target> from <source> (relative to this folder). TBB links
#   ${BCC_MESH_3_TBB_TARGET}; EXCLUDE_FROM_ALL keeps a heavy program (e.g. one that includes make_mesh_3.h:
#   ~66 s and 3.8 GB per translation unit) out of the default build that scripts/test.sh and CI run.
#   Programs see the macros BCC_DEFAULT_DATA_DIR (meshes/*.off folder) and BCC_DEFAULT_SURFACE.
function(bcc_mesh_3_add_benchmark target source)
  cmake_parse_arguments(PARSE_ARGV 2 _bcc "TBB;EXCLUDE_FROM_ALL" "" "")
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
    "BCC_DEFAULT_SURFACE=\"${BCC_DEFAULT_SURFACE}\"")
endfunction()

# Certificate/: checks the stencil table's dihedral-angle bound (includes exactly the header the mesher uses).
bcc_mesh_3_add_benchmark(bcc_angle_bound Certificate/bcc_angle_bound.cpp)

# Adaptivity/: tet counts, boundary edge length on curved against flat parts, stage times and a cut view per
# lattice mode (issue 3).
bcc_mesh_3_add_benchmark(bcc_adaptivity Adaptivity/bcc_adaptivity.cpp)

# Inside_test/: node-sign throughput of the exact oracle against the winding number oracle (bunny00, depth 7).
bcc_mesh_3_add_benchmark(inside_test_throughput Inside_test/inside_test_throughput.cpp)

# Comparison/: BCC_mesh_3 against CGAL Mesh_3 and TetGen (run_comparison.sh). Off by default: mesh_3_runner costs
# ~66 s and 3.8 GB to compile, which CI does not need.
option(BCC_BUILD_COMPARISON "Build the comparison runners (Mesh_3, TetGen)" OFF)
if(BCC_BUILD_COMPARISON)
  add_subdirectory(Comparison)
endif()
