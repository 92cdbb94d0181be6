# Tests of BCC_mesh_3 (Google Test).
# Configures alone (`cmake -S test/BCC_mesh_3 -B build-tests`) or from the top-level CMakeLists.txt.
#
# Every CGAL translation unit here costs ~22 s and ~2.5 GB to compile (~66 s, 3.8 GB with make_mesh_3), so the
# tests are grouped into few executables instead of one per file:
#   test_bcc_mesh_3             all test_*.cpp of this folder except test_mesh_3_*.cpp
#   test_bcc_mesh_3_comparison  test_mesh_3_*.cpp (comparisons with CGAL Mesh_3), only if such files exist
# Adding a test file needs no edit here: the glob is re-checked at every build (CONFIGURE_DEPENDS).
#
# What a test sees:
#   environment BCC_DATA_DIR        folder with meshes/*.off (bunny00, armadillo, ...), set on every test
#   macro BCC_DEFAULT_DATA_DIR      the same folder, as a fallback when the variable is not set
#   macro BCC_TEST_DATA_DIR         this folder's data/ (small adversarial inputs)
#   macro BCC_DEFAULT_SURFACE       examples/BCC_mesh_3/data/bcc_default_surface.off
#   macro CGAL_DATA_DIR             (through CGAL::Data) = BCC_DATA_DIR, for CGAL::data_file_path("meshes/...")

cmake_minimum_required(VERSION 3.16)
project(BCC_mesh_3_Tests CXX)

# Build type, C++17, BCC_DATA_DIR, find_package(CGAL), the target CGAL::BCC_mesh_3 and include/ first on the
# include path; a no-op when the top-level CMakeLists.txt has already included it.
include("${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/BCC_mesh_3_package.cmake")
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR) # standalone (the top-level CMakeLists.txt enables it)
  enable_testing()
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB _bcc_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
list(SORT _bcc_test_sources)
set(_bcc_main_sources)
set(_bcc_comparison_sources)
foreach(_src IN LISTS _bcc_test_sources)
  get_filename_component(_name "${_src}" NAME)
  if(_name MATCHES "^test_mesh_3_")
    list(APPEND _bcc_comparison_sources "${_src}")
  else()
    list(APPEND _bcc_main_sources "${_src}")
  endif()
endforeach()

# bcc_mesh_3_add_gtest(<target> <label> <sources>...)
#   One Google Test executable; each TEST() becomes a ctest test carrying <label> (`ctest -L <label>`).
function(bcc_mesh_3_add_gtest target label)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE CGAL::BCC_mesh_3 CGAL::CGAL CGAL::Data GTest::gtest_main)
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${target} PRIVATE
    "BCC_TEST_DATA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/data\""
    "BCC_DEFAULT_SURFACE=\"${BCC_DEFAULT_SURFACE}\""
    "BCC_DEFAULT_DATA_DIR=\"${BCC_DATA_DIR}\"")
  gtest_discover_tests(${target}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    DISCOVERY_TIMEOUT 120
    PROPERTIES ENVIRONMENT "BCC_DATA_DIR=${BCC_DATA_DIR}" LABELS "${label}")
  set_property(GLOBAL APPEND PROPERTY BCC_MESH_3_TEST_EXECUTABLES "${target} ${label}")
endfunction()

if(_bcc_main_sources)
  bcc_mesh_3_add_gtest(test_bcc_mesh_3 bcc_mesh_3 ${_bcc_main_sources})
endif()
if(_bcc_comparison_sources)
  bcc_mesh_3_add_gtest(test_bcc_mesh_3_comparison comparison ${_bcc_comparison_sources})
endif()

# The command-line tool: a shell test (cli/test_cli.sh <tool> <scratch dir>). The tool is a target of
# examples/BCC_mesh_3, which the top-level CMakeLists.txt adds before this folder; configured alone, this folder has
# no such target and skips the test.
if(TARGET bcc_mesh_3)
  add_test(NAME bcc_mesh_3_cli
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh" "$<TARGET_FILE:bcc_mesh_3>"
                   "${CMAKE_CURRENT_BINARY_DIR}/cli")
  set_tests_properties(bcc_mesh_3_cli PROPERTIES LABELS cli TIMEOUT 300)
else()
  message(STATUS "NOTICE: no target bcc_mesh_3 in this build; test bcc_mesh_3_cli will not be run.")
endif()

# scripts/test.sh reads this list ("<target> <label>" per line): no test executable configured is fine, an
# executable whose label matches no test is not.
get_property(_bcc_test_executables GLOBAL PROPERTY BCC_MESH_3_TEST_EXECUTABLES)
string(REPLACE ";" "\n" _bcc_test_executables_lines "${_bcc_test_executables}")
if(_bcc_test_executables_lines)
  string(APPEND _bcc_test_executables_lines "\n")
endif()
file(WRITE "${CMAKE_BINARY_DIR}/bcc_mesh_3_test_executables.txt" "${_bcc_test_executables_lines}")
if(NOT _bcc_test_executables)
  message(STATUS "NOTICE: no test_*.cpp in ${CMAKE_CURRENT_SOURCE_DIR} yet; no test executable configured.")
endif()
