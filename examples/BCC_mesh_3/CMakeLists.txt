# Examples of BCC_mesh_3: one use case per .cpp, plus the command-line tool `bcc_mesh_3`.
# Configures alone (`cmake -S examples/BCC_mesh_3 -B build-examples`) or from the top-level CMakeLists.txt.

cmake_minimum_required(VERSION 3.16)
project(BCC_mesh_3_Examples CXX)

# Build type, C++17, BCC_DATA_DIR, find_package(CGAL), the target CGAL::BCC_mesh_3 and include/ first on the
# include path; a no-op when the top-level CMakeLists.txt has already included it.
include("${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/BCC_mesh_3_package.cmake")

# BCC_DEFAULT_SURFACE (set by the file above) is data/bcc_default_surface.off of this folder: the bundled default
# input (a torus with a varying tube radius, made by make_default_surface.cpp).

# bcc_mesh_3_add_example(<target> [<source>])
#   Adds the program <target> built from <source> (default: <target>.cpp). Every example sees the macro BCC_DEFAULT_SURFACE (absolute
#   path of the bundled default input) and CGAL_DATA_DIR (through CGAL::Data, for CGAL::data_file_path()).
#   Name targets with the bcc_mesh_3 prefix: target names are global in a CGAL-wide build.
function(bcc_mesh_3_add_example target)
  if(ARGC GREATER 1)
    set(source "${ARGV1}")
  else()
    set(source "${target}.cpp")
  endif()
  add_executable(${target} "${source}")
  target_link_libraries(${target} PRIVATE CGAL::BCC_mesh_3 CGAL::CGAL CGAL::Data)
  target_compile_definitions(${target} PRIVATE "BCC_DEFAULT_SURFACE=\"${BCC_DEFAULT_SURFACE}\"")
endfunction()

# One line per program.
bcc_mesh_3_add_example(bcc_mesh_3)                                            # the command-line tool
bcc_mesh_3_add_example(bcc_mesh_3_example)                                    # the first example: mesh, write Medit
bcc_mesh_3_add_example(bcc_mesh_3_make_default_surface make_default_surface.cpp) # writes data/bcc_default_surface.off

# The committed default surface must be exactly what its generator writes (same source, same platform).
if(TARGET bcc_mesh_3_make_default_surface)
  set(_bcc_regenerated "${CMAKE_CURRENT_BINARY_DIR}/bcc_default_surface.regenerated.off")
  add_test(NAME bcc_mesh_3_default_surface_generate
           COMMAND bcc_mesh_3_make_default_surface "${_bcc_regenerated}")
  add_test(NAME bcc_mesh_3_default_surface_matches_committed
           COMMAND "${CMAKE_COMMAND}" -E compare_files "${_bcc_regenerated}" "${BCC_DEFAULT_SURFACE}")
  set_tests_properties(bcc_mesh_3_default_surface_generate PROPERTIES
                       FIXTURES_SETUP bcc_default_surface TIMEOUT 120)
  set_tests_properties(bcc_mesh_3_default_surface_matches_committed PROPERTIES
                       FIXTURES_REQUIRED bcc_default_surface TIMEOUT 60)
endif()
