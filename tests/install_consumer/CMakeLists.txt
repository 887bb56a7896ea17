# A project outside intact's tree that uses the installed package only.
cmake_minimum_required(VERSION 3.25)
project(intact_consumer LANGUAGES CXX)
find_package(intact 0.1 REQUIRED)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE intact::intact)
add_executable(consumer_dealii consumer_dealii.cc)
target_link_libraries(consumer_dealii PRIVATE intact::intact_dealii)
