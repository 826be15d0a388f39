# tools/: command-line programs.
add_subdirectory(bench)
if(TARGET rayproof::conformance)
  add_subdirectory(report)
endif()
