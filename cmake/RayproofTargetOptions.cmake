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
