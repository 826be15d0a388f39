cmake_minimum_required(VERSION 3.16)
project(rayproof_consumer CXX)

find_package(rayproof 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rayproof::rayproof)
