# intact: tetrahedral meshing that keeps every input triangle intact.
#
# deal.II must initialise its cached variables (compiler, flags) before
# project(); see the dependency notes (shared/notes/dependencies.md beside the checkout).
cmake_minimum_required(VERSION 3.25)

find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II)
# deal.II would default to Debug (its library is then about ten times
# slower): choose Release unless the caller chose.
set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type: Release or Debug")
deal_ii_initialize_cached_variables()

project(intact VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# deal.II's initialisation fills CMAKE_CXX_FLAGS with its own -std=c++17 and
# -O2 -g; our standard and optimisation level are set per target instead.
string(REGEX REPLACE "-std=c\\+\\+[0-9a-z]+" "" CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS}")
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# --- dependencies (Debian 12 packages only) -------------------------------
include(${DEAL_II_TARGET_CONFIG})
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY NAMES gmsh libgmsh.so.4.8 REQUIRED)

# deal.II's exceptions (Assert/AssertThrow) are used inside source files
# only: its exceptions.h pulls in MPI and Sacado and costs about 4.6 s per
# translation unit, so no public header of the core includes it.
add_library(intact_dealii_private INTERFACE)
target_include_directories(intact_dealii_private SYSTEM INTERFACE ${DEAL_II_INCLUDE_DIRS})
target_link_libraries(intact_dealii_private INTERFACE ${DEAL_II_TARGET})
target_compile_definitions(intact_dealii_private INTERFACE $<$<CONFIG:Debug>:DEBUG>)

# --- the library ------------------------------------------------------------
add_subdirectory(source)

# --- command-line tools, benchmarks and tests -------------------------------
add_subdirectory(applications)

# CGAL's configuration declares BUILD_TESTING off by default, so the test
# switch has a name of its own.
option(INTACT_BUILD_TESTS "Build the test suite" ON)
if(INTACT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- install: headers, library and a CMake package --------------------------
install(DIRECTORY include/intact DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS intact EXPORT intactTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The Gmsh reader: opened at run time by read_surface() (beside libintact),
# and the component intact::intact_gmsh for direct use.
install(TARGETS intact_gmsh EXPORT intactGmshTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT intactGmshTargets NAMESPACE intact::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/intact)
install(EXPORT intactTargets NAMESPACE intact::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/intact)
# The deal.II hand-off (triangulations, field transfer) is a component of its
# own, intact::intact_dealii: only its consumers need deal.II.
install(TARGETS intact_dealii intact_dealii_private EXPORT intactDealiiTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT intactDealiiTargets NAMESPACE intact::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/intact)
configure_package_config_file(cmake/intactConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/intactConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/intact)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/intactConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/intactConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/intactConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/intact)
