# Benchmarks measure intact against a peer in the same process or run and
# print ratios; they are programs, never unit tests with time limits.
add_executable(intact-bench-delaunay bench_delaunay.cc)
target_link_libraries(intact-bench-delaunay PRIVATE intact CGAL::CGAL)
# Both sides use CGAL's default static filters (see source/CMakeLists.txt
# for why not CGAL_USE_SSE2_MAX).

add_executable(intact-bench-relocation bench_relocation.cc)
target_link_libraries(intact-bench-relocation PRIVATE intact CGAL::CGAL)

# Local remeshing against meshing the whole domain again (issue 7).
add_executable(intact-bench-remesh bench_remesh.cc)
target_link_libraries(intact-bench-remesh PRIVATE intact)
