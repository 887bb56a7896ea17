add_subdirectory(benchmarks)

add_executable(intact-mesh intact_mesh/intact_mesh.cc)
target_link_libraries(intact-mesh PRIVATE intact)
install(TARGETS intact-mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(intact-check intact_check/intact_check.cc)
target_link_libraries(intact-check PRIVATE intact)
install(TARGETS intact-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
