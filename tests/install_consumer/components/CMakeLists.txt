# A project outside intact's tree that asks for both components.
cmake_minimum_required(VERSION 3.25)
project(intact_components_consumer LANGUAGES CXX)
find_package(intact 0.1 CONFIG REQUIRED COMPONENTS dealii gmsh)
add_executable(consumer_dealii consumer_dealii.cc)
target_link_libraries(consumer_dealii PRIVATE intact::intact_dealii)
add_executable(consumer_gmsh consumer_gmsh.cc)
target_link_libraries(consumer_gmsh PRIVATE intact::intact_gmsh)
