# One Boost.Test executable per module; each test ends with check_validity()
# and the property under test.
function(intact_test name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE intact Boost::unit_test_framework ${ARGN})
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name} --color_output=no --log_level=test_suite)
  set_tests_properties(${name} PROPERTIES LABELS "unit")
endfunction()

intact_test(test_predicates CGAL::CGAL)
# The box filters are private to the library (source/geometry/exact_predicates.h).
target_include_directories(test_predicates PRIVATE ${PROJECT_SOURCE_DIR}/source)
intact_test(test_tet_mesh)
intact_test(test_delaunay CGAL::CGAL)
target_include_directories(test_delaunay PRIVATE ${PROJECT_SOURCE_DIR}/source)
intact_test(test_delaunay_vs_cgal CGAL::CGAL)

# The installed CMake package works for a project outside this tree.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS "unit")

intact_test(test_relocation)
intact_test(test_chebyshev_ball)
intact_test(test_flips)
intact_test(test_find_missing_constraints)
intact_test(test_recover_edge)
intact_test(test_recover_patch)
intact_test(test_constrained_insertion)
intact_test(test_io_off)
intact_test(test_io_obj)
intact_test(test_io_stl)
intact_test(test_io_ply)
intact_test(test_io_medit)
intact_test(test_io_tetgen)
intact_test(test_validate_surface)
intact_test(test_quality)
intact_test(test_refinement)
intact_test(test_insert_in_cavity)
intact_test(test_worst_tets)
intact_test(test_mesh_changes)
# The tests' surface models are carried in tests/data (SOURCES.tsv gives
# each file's origin, licence and checksum; NOTICE the attributions), so a
# clone with nothing beside it passes its tests.  Benchmarks read the
# larger public corpus beside the checkout when it is there.
set(INTACT_CORPUS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_definitions(test_io_off PRIVATE INTACT_CORPUS_DIR="${INTACT_CORPUS_DIR}")
target_compile_definitions(test_io_stl PRIVATE INTACT_CORPUS_DIR="${INTACT_CORPUS_DIR}")
target_compile_definitions(test_io_ply PRIVATE INTACT_CORPUS_DIR="${INTACT_CORPUS_DIR}")

# Corpus runs: label "corpus" (ctest -L corpus); CI runs every label.
add_executable(test_corpus_edge_recovery test_corpus_edge_recovery.cc)
target_link_libraries(test_corpus_edge_recovery PRIVATE intact Boost::unit_test_framework)
target_compile_definitions(test_corpus_edge_recovery PRIVATE BOOST_TEST_DYN_LINK INTACT_CORPUS_DIR="${INTACT_CORPUS_DIR}")
add_test(NAME test_corpus_edge_recovery COMMAND test_corpus_edge_recovery --color_output=no --log_level=message)
set_tests_properties(test_corpus_edge_recovery PROPERTIES LABELS "corpus")

intact_test(test_steiner_suppression)
intact_test(test_recover_boundary)
target_compile_definitions(test_recover_boundary PRIVATE INTACT_CORPUS_DIR="${INTACT_CORPUS_DIR}" INTACT_MESHES_DIR="${PROJECT_SOURCE_DIR}/meshes")

# The optimisation's worst angle, round by round, on corpus models.
add_executable(test_corpus_optimization test_corpus_optimization.cc)
target_link_libraries(test_corpus_optimization PRIVATE intact Boost::unit_test_framework)
target_compile_definitions(test_corpus_optimization PRIVATE BOOST_TEST_DYN_LINK INTACT_CORPUS_DIR="${INTACT_CORPUS_DIR}")
add_test(NAME test_corpus_optimization COMMAND test_corpus_optimization --color_output=no --log_level=message)
set_tests_properties(test_corpus_optimization PROPERTIES LABELS "corpus")

add_executable(test_corpus_recovery test_corpus_recovery.cc)
target_link_libraries(test_corpus_recovery PRIVATE intact Boost::unit_test_framework)
target_compile_definitions(test_corpus_recovery PRIVATE BOOST_TEST_DYN_LINK INTACT_CORPUS_DIR="${INTACT_CORPUS_DIR}")
add_test(NAME test_corpus_recovery COMMAND test_corpus_recovery --color_output=no --log_level=message)
set_tests_properties(test_corpus_recovery PROPERTIES LABELS "corpus")

# The command-line tool from the outside.
add_test(NAME test_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:intact-mesh>
                               $<TARGET_FILE:intact-check> ${PROJECT_SOURCE_DIR}/meshes ${INTACT_CORPUS_DIR}
                               ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(test_cli PROPERTIES LABELS "corpus")

# The deal.II hand-off (library intact_dealii); a deal.II TU compiles slowly.
add_executable(test_dealii_handoff test_dealii_handoff.cc)
target_link_libraries(test_dealii_handoff PRIVATE intact_dealii Boost::unit_test_framework)
target_compile_definitions(test_dealii_handoff PRIVATE BOOST_TEST_DYN_LINK INTACT_MESHES_DIR="${PROJECT_SOURCE_DIR}/meshes")
add_test(NAME test_dealii_handoff COMMAND test_dealii_handoff --color_output=no --log_level=test_suite)
set_tests_properties(test_dealii_handoff PROPERTIES LABELS "unit")

# A deal.II solver on an intact mesh (FE_SimplexP, MappingFE, Trilinos AMG).
add_executable(test_dealii_poisson test_dealii_poisson.cc)
target_link_libraries(test_dealii_poisson PRIVATE intact_dealii Boost::unit_test_framework)
target_compile_definitions(test_dealii_poisson PRIVATE BOOST_TEST_DYN_LINK INTACT_CORPUS_DIR="${INTACT_CORPUS_DIR}")
add_test(NAME test_dealii_poisson COMMAND test_dealii_poisson --color_output=no --log_level=message)
set_tests_properties(test_dealii_poisson PROPERTIES LABELS "corpus")
target_compile_definitions(test_refinement PRIVATE INTACT_MESHES_DIR="${PROJECT_SOURCE_DIR}/meshes")

# Gmsh-driven preprocessing end to end (Debian's python3-gmsh, hence the
# system interpreter): Gmsh meshes a channel with an embedded sphere, intact
# fills both regions, Gmsh reads the result back and every triangle is checked.
add_test(NAME test_gmsh_pipeline
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/applications/gmsh_pipeline.py $<TARGET_FILE:intact-mesh>
          ${CMAKE_CURRENT_BINARY_DIR}/gmsh_pipeline)
set_tests_properties(test_gmsh_pipeline PROPERTIES LABELS "unit")

# The catalogue of malformed inputs: exit code, message, no output file.
add_test(NAME test_malformed_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_malformed_inputs.sh
                                            $<TARGET_FILE:intact-mesh> ${CMAKE_CURRENT_BINARY_DIR}/malformed
                                            ${INTACT_CORPUS_DIR} $<TARGET_FILE:intact-check>)
set_tests_properties(test_malformed_inputs PROPERTIES LABELS "unit")

# The project's own inputs: meshes/hard_cases.py and the Gmsh .geo models.
add_test(NAME test_project_meshes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_project_meshes.sh
                                          $<TARGET_FILE:intact-mesh> $<TARGET_FILE:intact-check>
                                          ${PROJECT_SOURCE_DIR}/meshes ${CMAKE_CURRENT_BINARY_DIR}/project_meshes)
set_tests_properties(test_project_meshes PROPERTIES LABELS "unit")

# Field transfer between meshes for FE_SimplexP fields (issue 7).
add_executable(test_field_transfer test_field_transfer.cc)
target_link_libraries(test_field_transfer PRIVATE intact_dealii Boost::unit_test_framework)
target_compile_definitions(test_field_transfer PRIVATE BOOST_TEST_DYN_LINK)
add_test(NAME test_field_transfer COMMAND test_field_transfer --color_output=no --log_level=message)
set_tests_properties(test_field_transfer PROPERTIES LABELS "unit")
intact_test(test_remesh)

# The FSI time loop, a short run (issue 7).
add_test(NAME test_fsi_demo COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_fsi_demo.sh
                                    $<TARGET_FILE:fsi-moving-interface> ${CMAKE_CURRENT_BINARY_DIR}/fsi_demo)
set_tests_properties(test_fsi_demo PROPERTIES LABELS "unit")

# The file route: Gmsh surfaces -> intact -> .msh -> deal.II's GridIn and Gmsh.
add_executable(test_file_route test_file_route.cc)
target_link_libraries(test_file_route PRIVATE intact_dealii Boost::unit_test_framework ${GMSH_LIBRARY})
target_include_directories(test_file_route PRIVATE ${GMSH_INCLUDE_DIR})
target_compile_definitions(test_file_route PRIVATE BOOST_TEST_DYN_LINK)
add_dependencies(test_file_route intact_gmsh)
add_test(NAME test_file_route COMMAND test_file_route --color_output=no --log_level=test_suite)
set_tests_properties(test_file_route PROPERTIES LABELS "unit")

# Hostile inputs and runs: scripts in .msh files, planted links, damaged
# binary Gmsh files, hangs, endless lines, outputs over inputs, signals.
add_test(NAME test_hostile_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_hostile_inputs.sh
                                          $<TARGET_FILE:intact-mesh> $<TARGET_FILE:intact-check>
                                          ${CMAKE_CURRENT_BINARY_DIR}/hostile)
set_tests_properties(test_hostile_inputs PROPERTIES LABELS "unit")

# The library's one call, mesh_surface().
intact_test(test_mesh_surface)
