# Case generators: header-only, no CGAL (shared by the conformance runner, tools/bench and fuzz/).
add_library(rayproof_cases INTERFACE)
add_library(rayproof::cases ALIAS rayproof_cases)
target_include_directories(rayproof_cases INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rayproof_cases INTERFACE rayproof::rayproof)
