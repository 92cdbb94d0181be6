# Examples of BCC_mesh_3: one use case per .cpp, plus the command-line tool `bcc_mesh_3`.
# Configures alone (`cmake -S examples/BCC_mesh_3 -B build-examples`) or from the top-level CMakeLists.txt.

cmake_minimum_required(VERSION 3.16)
project(BCC_mesh_3_Examples CXX)

if(NOT TARGET BCC_mesh_3) # standalone: do what the top-level CMakeLists.txt would have done
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type: Release, Debug, RelWithDebInfo or MinSizeRel" FORCE)
  endif()
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  get_filename_component(BCC_MESH_3_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
  find_package(CGAL REQUIRED)
  add_library(BCC_mesh_3 INTERFACE)
  add_library(CGAL::BCC_mesh_3 ALIAS BCC_mesh_3)
  target_include_directories(BCC_mesh_3 BEFORE INTERFACE "${BCC_MESH_3_SOURCE_DIR}/include")
  target_compile_features(BCC_mesh_3 INTERFACE cxx_std_17)
  target_link_libraries(BCC_mesh_3 INTERFACE CGAL::CGAL)
endif()

# The package headers come before any installed CGAL (benchmark/Alpha_wrap_3 habit).
include_directories(BEFORE ../../include)

# The bundled default input (a torus with a varying tube radius, made by make_default_surface.cpp).
set(BCC_DEFAULT_SURFACE "${CMAKE_CURRENT_SOURCE_DIR}/data/bcc_default_surface.off")

# bcc_mesh_3_add_example(<target> [<source>])
#   Adds the program <target> built from <source> (default: <target>.cpp) if that file exists, so that the
#   configuration works before someone has written it. Every example sees the macro BCC_DEFAULT_SURFACE (absolute
#   path of the bundled default input) and CGAL_DATA_DIR (through CGAL::Data, for CGAL::data_file_path()).
#   Name targets with the bcc_mesh_3 prefix: target names are global in a CGAL-wide build.
function(bcc_mesh_3_add_example target)
  if(ARGC GREATER 1)
    set(source "${ARGV1}")
  else()
    set(source "${target}.cpp")
  endif()
  if(NOT IS_ABSOLUTE "${source}")
    set(source "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
  endif()
  if(NOT EXISTS "${source}")
    message(STATUS "NOTICE: ${source} does not exist yet; target ${target} will not be compiled.")
    return()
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
