# One folder per pipeline step; each mirrors include/intact/<module>/.
# Compiled once, position-independent, into the shared library that users
# link and, in Release, into the static one the command-line tools link
# (applications/CMakeLists.txt says why).
add_library(intact_objects OBJECT
  base/exceptions.cc
  base/large_array_allocator.cc
  base/json.cc
  geometry/predicates.cc
  geometry/order_around_edge.cc
  mesh/tet_mesh.cc
  mesh/build_from_tets.cc
  mesh/check_validity.cc
  mesh/vertex_star.cc
  mesh/renumber_vertices.cc
  mesh/find_simplex.cc
  mesh/edge_ring.cc
  mesh/locate_in_mesh.cc
  mesh/pinched_vertices.cc
  mesh/triangle_sides.cc
  mesh/ray_parity.cc
  delaunay/spatial_sort.cc
  delaunay/locate_point.cc
  delaunay/insert_point.cc
  delaunay/shrink_cavity.cc
  delaunay/delaunay_tetrahedralize.cc
  geometry/quality.cc
  geometry/apex_dihedral.cc
  geometry/mesh_quality.cc
  relocation/star.cc
  relocation/star_angles.cc
  relocation/smart_laplacian.cc
  relocation/chebyshev_ball.cc
  relocation/feasible_region.cc
  relocation/relocate_point.cc
  recovery/relink_cavity.cc
  recovery/flip_23.cc
  recovery/flip_in_plane.cc
  recovery/flip_32.cc
  recovery/remove_edge.cc
  recovery/remove_segment_point.cc
  recovery/remove_vertex_by_flips.cc
  recovery/remove_edge_recursively.cc
  recovery/find_missing_constraints.cc
  recovery/triangle_index.cc
  recovery/recover_edge_by_flips.cc
  recovery/recover_edge_by_volume_point.cc
  recovery/recover_face_by_flips.cc
  recovery/recover_edge_in_plane.cc
  recovery/recover_segment.cc
  recovery/boundary_constraints.cc
  recovery/split_edge.cc
  recovery/split_face.cc
  recovery/collapse_point.cc
  recovery/recover_facet.cc
  recovery/recover_patch_by_cavity.cc
  recovery/facet_pieces.cc
  recovery/coplanar_patches.cc
  recovery/remove_exterior.cc
  recovery/suppress_steiner_point.cc
  recovery/suppression_order.cc
  recovery/equal_weight_point.cc
  recovery/remesh_locked_point.cc
  recovery/relocate_suppressed.cc
  recovery/name_regions.cc
  recovery/recover_boundary.cc
  refinement/domain_mesh.cc
  refinement/refine_interior.cc
  optimization/smooth_vertex.cc
  optimization/improve_by_flips.cc
  optimization/poor_tet_cache.cc
  optimization/polish_by_flips.cc
  optimization/insert_in_cavity.cc
  optimization/relocate_in_cavity.cc
  optimization/mesh_changes.cc
  optimization/climb_vertex.cc
  optimization/climb_after_neighbour.cc
  optimization/raise_worst_tets.cc
  optimization/optimize_mesh.cc
  refinement/refine_mesh.cc
  remesh/remesh_state.cc
  remesh/relax_vertices.cc
  remesh/find_cavities.cc
  remesh/remesh_cavity.cc
  remesh/optimize_region.cc
  remesh/moving_mesh.cc
  io/input_error.cc
  io/facet_projection.cc
  io/triangulate_polygon.cc
  io/triangulate_facet.cc
  io/read_off.cc
  io/read_obj.cc
  io/read_stl.cc
  io/read_smesh.cc
  io/read_ply.cc
  io/read_medit.cc
  io/read_surface.cc
  io/find_self_intersections.cc
  io/surface_checks.cc
  io/validate_surface.cc
  io/write_atomically.cc
  io/write_msh.cc
  io/write_vtu.cc
  io/write_quality_plot.cc
  mesh_surface.cc
  mesh_report.cc
)
set_target_properties(intact_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(intact_objects PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(intact_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${GLPK_INCLUDE_DIR})
target_compile_features(intact_objects PUBLIC cxx_std_20)
target_compile_options(intact_objects PRIVATE -Wall -Wextra -fno-semantic-interposition)
target_link_libraries(intact_objects PRIVATE CGAL::CGAL intact_dealii_private)
target_compile_definitions(intact_objects PRIVATE INTACT_VERSION="${PROJECT_VERSION}")

add_library(intact SHARED $<TARGET_OBJECTS:intact_objects>)
add_library(intact::intact ALIAS intact)
target_include_directories(intact PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(intact PUBLIC cxx_std_20)
target_link_libraries(intact PRIVATE CGAL::CGAL ${GLPK_LIBRARY} ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:intact_dealii_private>)
# Not CGAL_USE_SSE2_MAX: in CGAL 5.5 it makes side_of_oriented_sphere return
# +1 for exactly cospherical points (tests/test_predicates.cc, regression
# from cgal/cheese.off), although it is 10-15% faster.
# In Release the core calls nothing of deal.II (its Assert is compiled out),
# so the loader need not map deal.II, Trilinos and PETSc at start-up.
target_link_options(intact PRIVATE -Wl,--as-needed)
# Nor search deal.II's MPI and HDF5 directories for its own libraries (GLPK,
# GMP, the C++ runtime are all in system directories): the run path that
# deal.II's targets bring made the loader probe 179 missing files at every
# start (77 without it; intact-mesh --help 7.44 ms -> 7.13 ms, perf stat
# -r 100).  Debug builds call deal.II's Assert, so they keep it.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set_target_properties(intact PROPERTIES SKIP_BUILD_RPATH TRUE)
endif()
set_target_properties(intact PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# The same objects as an archive, for the release command-line tools, with
# the archives of everything the core loads (GLPK and what it needs, GMP).
# Debug builds call deal.II's Assert, which is only a shared library, so the
# tools link the shared core there.  Without one of the archives the tools
# link the shared core too (INTACT_STATIC_TOOLS says which was chosen).
set(INTACT_STATIC_TOOLS OFF)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set(_intact_archives)
  set(INTACT_STATIC_TOOLS ON)
  foreach(_name glpk colamd amd suitesparseconfig z ltdl gmp)
    find_library(INTACT_ARCHIVE_${_name} lib${_name}.a)
    if(INTACT_ARCHIVE_${_name})
      list(APPEND _intact_archives ${INTACT_ARCHIVE_${_name}})
    else()
      set(INTACT_STATIC_TOOLS OFF)
      message(STATUS "lib${_name}.a not found: the tools link the shared core")
    endif()
  endforeach()
  if(INTACT_STATIC_TOOLS)
    add_library(intact_static STATIC $<TARGET_OBJECTS:intact_objects>)
    target_include_directories(intact_static PUBLIC ${PROJECT_SOURCE_DIR}/include)
    target_compile_features(intact_static PUBLIC cxx_std_20)
    target_link_libraries(intact_static INTERFACE ${_intact_archives} ${CMAKE_DL_LIBS} m)
  endif()
endif()
set(INTACT_STATIC_TOOLS ${INTACT_STATIC_TOOLS} PARENT_SCOPE)

# The hand-off to deal.II is a library of its own: its headers include
# deal.II, which the core's never do; installed as intact::intact_dealii.
add_library(intact_dealii SHARED
  dealii/triangulation_from_mesh.cc
  dealii/mesh_from_triangulation.cc
  dealii/transfer_field.cc
)
target_link_libraries(intact_dealii PUBLIC intact intact_dealii_private)
# Installed beside libintact, which it finds there even when the consumer's
# own run path is a RUNPATH (deal.II links with new dtags), not inherited.
set_target_properties(intact_dealii PROPERTIES INSTALL_RPATH "$ORIGIN")
target_compile_options(intact_dealii PRIVATE -Wall -Wextra)

# Reading Gmsh files goes through the Gmsh SDK, in a library of its own so
# that the core never loads Gmsh.
add_library(intact_gmsh SHARED gmsh/read_gmsh_surface.cc)
target_link_libraries(intact_gmsh PUBLIC intact PRIVATE ${GMSH_LIBRARY})
target_include_directories(intact_gmsh PRIVATE ${GMSH_INCLUDE_DIR})
target_compile_options(intact_gmsh PRIVATE -Wall -Wextra)
# The static tools open it without libintact loaded: it finds its own.
set_target_properties(intact_gmsh PROPERTIES INSTALL_RPATH "$ORIGIN")
