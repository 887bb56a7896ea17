# A project outside intact's tree that uses the installed core alone: no
# component asked for, so neither deal.II nor Gmsh may be looked up.
cmake_minimum_required(VERSION 3.25)
project(intact_core_consumer LANGUAGES CXX)
find_package(intact 0.1 CONFIG REQUIRED)
if(TARGET deal_II OR TARGET intact::intact_dealii OR TARGET intact::intact_gmsh OR DEFINED deal.II_DIR)
  message(FATAL_ERROR "find_package(intact) without components brought deal.II or Gmsh in")
endif()
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE intact::intact)
