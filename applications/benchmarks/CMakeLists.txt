# Benchmarks measure intact against a peer in the same process or run and
# print ratios; they are programs, never unit tests with time limits.
add_executable(intact-bench-delaunay bench_delaunay.cc)
target_link_libraries(intact-bench-delaunay PRIVATE intact CGAL::CGAL)
# The peer gets the same branch-free static filters as intact's predicates
# (see source/CMakeLists.txt), so the ratio compares the algorithms.
target_compile_definitions(intact-bench-delaunay PRIVATE CGAL_USE_SSE2_MAX)

add_executable(intact-bench-relocation bench_relocation.cc)
target_link_libraries(intact-bench-relocation PRIVATE intact CGAL::CGAL)
