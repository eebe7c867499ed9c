# A project outside holdfast that uses the installed package.
cmake_minimum_required(VERSION 3.16)
project(holdfast_consumer CXX)
find_package(holdfast 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE holdfast::core)
