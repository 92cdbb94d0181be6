# Comparison with CGAL Mesh_3 and TetGen (run_comparison.sh drives it). Added by ../CMakeLists.txt only with
# -DBCC_BUILD_COMPARISON=ON, so that CI and scripts/build.sh never compile make_mesh_3 (~66 s, 3.8 GB).
#   bcc_runner      BCC_mesh_3: make_tetrahedron_soup or make_bcc_mesh_3
#   tetgen_runner   TetGen 1.5 through Debian's libtet (libtet1.5-dev)
#   mesh_3_runner   CGAL Mesh_3 (make_mesh_3, perturb, exude)
#   histogram_svg   side-by-side histograms through <CGAL/BCC_mesh_3/IO/write_angle_histogram_svg.h>

find_path(BCC_TETGEN_INCLUDE_DIR tetgen.h)
find_library(BCC_TETGEN_LIBRARY tet)
if(NOT BCC_TETGEN_INCLUDE_DIR OR NOT BCC_TETGEN_LIBRARY)
  message(FATAL_ERROR "BCC_BUILD_COMPARISON needs TetGen (Debian: libtet1.5-dev, installed by scripts/setup.sh)")
endif()

bcc_mesh_3_add_benchmark(bcc_runner bcc_runner.cpp)
bcc_mesh_3_add_benchmark(tetgen_runner tetgen_runner.cpp)
target_include_directories(tetgen_runner PRIVATE "${BCC_TETGEN_INCLUDE_DIR}")
target_link_libraries(tetgen_runner PRIVATE "${BCC_TETGEN_LIBRARY}")
bcc_mesh_3_add_benchmark(mesh_3_runner mesh_3_runner.cpp)
bcc_mesh_3_add_benchmark(histogram_svg histogram_svg.cpp)
