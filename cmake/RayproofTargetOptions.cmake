# rayproof_target_options(<target>): warnings, language level and sanitizers for rayproof's own
# compiled targets (tests, tools, conformance, fuzz). Never applied globally.
function(rayproof_target_options target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${RAYPROOF_WERROR}>:-Werror>)
  endif()
  if(RAYPROOF_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${RAYPROOF_SANITIZE} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${RAYPROOF_SANITIZE})
  endif()
endfunction()

# rayproof_harness_options(<target>): for the measuring side (oracle, runner, fuzz), which must
# never be wrong about the values it hands to the oracle. GCC 12's SLP vectoriser drops
# double(float(x)) round trips at -O2 (reproducer in lib/tests/test_regressions.cpp); the library
# defends itself with RAYPROOF_FP_BARRIER, the harness also turns the pass off. The library's own
# unit tests keep default flags: they must see what users compile.
function(rayproof_harness_options target)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -fno-tree-slp-vectorize)
  endif()
endfunction()
