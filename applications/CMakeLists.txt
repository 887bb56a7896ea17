add_subdirectory(benchmarks)

# The two tools link the core, GLPK, GMP and the C++ runtime statically in
# Release (source/CMakeLists.txt), as a position-dependent executable: the
# loader then maps libc and libm only.  On this VM each shared library
# costs a few tenths of a millisecond to map and relocate, and the twelve
# the shared build loads made intact-mesh --help take 7.4-8.0 ms against
# 3.5-4.0 ms static (perf stat -r 300, three rounds; tetgen -h 5.9-6.2 ms in
# the same rounds).
# That start-up is most of the time on small models, and people mesh many
# small components from scripts.  Debian's libglpk.a is not
# position-independent, hence -no-pie.  The Gmsh reader, opened at run time,
# brings the shared runtime with it; no exception crosses that boundary.
foreach(_tool intact-mesh intact-check)
  string(REPLACE "-" "_" _dir ${_tool})
  add_executable(${_tool} ${_dir}/${_dir}.cc)
  if(INTACT_STATIC_TOOLS)
    target_link_libraries(${_tool} PRIVATE intact_static)
    target_link_options(${_tool} PRIVATE -no-pie -static-libstdc++ -static-libgcc)
    # Where dlopen() finds libintact_gmsh.so: no shared library of ours is
    # linked, so CMake would give the tool no run path of its own.
    set_target_properties(${_tool} PROPERTIES POSITION_INDEPENDENT_CODE OFF
      BUILD_RPATH ${PROJECT_BINARY_DIR}/source
      INSTALL_RPATH "\$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  else()
    target_link_libraries(${_tool} PRIVATE intact ${CMAKE_DL_LIBS})
  endif()
  add_dependencies(${_tool} intact_gmsh) # opened at run time for .msh input
endforeach()
install(TARGETS intact-mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS intact-check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
target_include_directories(intact-mesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(intact-mesh PRIVATE INTACT_VERSION="${PROJECT_VERSION}")
target_compile_definitions(intact-check PRIVATE INTACT_VERSION="${PROJECT_VERSION}")
target_include_directories(intact-check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The FSI time loop (issue 7): remesh, check, transfer, solve, every step.
add_executable(fsi-moving-interface fsi_moving_interface/fsi_moving_interface.cc)
target_link_libraries(fsi-moving-interface PRIVATE intact_dealii)
set_target_properties(fsi-moving-interface PROPERTIES INSTALL_RPATH "\$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS fsi-moving-interface RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
