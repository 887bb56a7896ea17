add_subdirectory(benchmarks)

add_executable(intact-mesh intact_mesh/intact_mesh.cc)
target_link_libraries(intact-mesh PRIVATE intact ${CMAKE_DL_LIBS})
add_dependencies(intact-mesh intact_gmsh) # opened at run time for .msh input
install(TARGETS intact-mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(intact-check intact_check/intact_check.cc)
target_link_libraries(intact-check PRIVATE intact ${CMAKE_DL_LIBS})
add_dependencies(intact-check intact_gmsh)
install(TARGETS intact-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_include_directories(intact-mesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(intact-check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The FSI time loop (issue 7): remesh, check, transfer, solve, every step.
add_executable(fsi-moving-interface fsi_moving_interface/fsi_moving_interface.cc)
target_link_libraries(fsi-moving-interface PRIVATE intact_dealii)
