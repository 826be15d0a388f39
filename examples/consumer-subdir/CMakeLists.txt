# The same consumer, taking rayproof from a source tree via add_subdirectory.
cmake_minimum_required(VERSION 3.16)
project(rayproof_consumer_subdir CXX)

set(RAYPROOF_SOURCE_DIR "" CACHE PATH "rayproof checkout")
add_subdirectory("${RAYPROOF_SOURCE_DIR}" rayproof EXCLUDE_FROM_ALL)

add_executable(consumer ../consumer/main.cpp)
target_link_libraries(consumer PRIVATE rayproof::rayproof)
