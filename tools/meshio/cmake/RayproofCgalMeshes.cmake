# RayproofCgalMeshes.cmake — real meshes nobody here wrote, for tests: Debian's libcgal-demo
# ships CGAL's data archive (/usr/share/doc/libcgal-dev/data.tar.gz). rayproof_cgal_meshes()
# extracts its data/meshes/ directory (OFF, PLY, STL files) into the build tree at configure
# time, once, and sets in the cache:
#   RAYPROOF_CGAL_MESH_DIR   the directory holding the extracted files
#   RAYPROOF_CGAL_MESHES     the chosen closed meshes (names without .off) the tests pin down
# It stops with a clear message when the package is missing.
set(RAYPROOF_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data archive (Debian package libcgal-demo)")

function(rayproof_cgal_meshes)
  set(archive "${RAYPROOF_CGAL_DATA_ARCHIVE}")
  if(NOT EXISTS "${archive}")
    message(FATAL_ERROR
      "rayproof_meshio's tests read real meshes from CGAL's data archive, which was not found at\n"
      "  ${archive}\n"
      "Install it with `apt-get install libcgal-demo` (Debian/Ubuntu), or point "
      "RAYPROOF_CGAL_DATA_ARCHIVE at a copy of CGAL's data.tar.gz.")
  endif()
  set(root "${CMAKE_BINARY_DIR}/cgal-data")
  set(dir "${root}/data/meshes")
  set(stamp "${root}/extracted.stamp")
  # Re-extract when the archive changes (its path and timestamp are the stamp's content).
  file(TIMESTAMP "${archive}" archive_time "%Y-%m-%dT%H:%M:%S" UTC)
  set(stamp_text "${archive} ${archive_time}")
  set(have "")
  if(EXISTS "${stamp}")
    file(READ "${stamp}" have)
  endif()
  if(NOT have STREQUAL stamp_text OR NOT IS_DIRECTORY "${dir}")
    file(REMOVE_RECURSE "${root}")
    file(MAKE_DIRECTORY "${root}")
    message(STATUS "Extracting CGAL's data/meshes from ${archive}")
    execute_process(COMMAND "${CMAKE_COMMAND}" -E tar xzf "${archive}" data/meshes
                    WORKING_DIRECTORY "${root}" RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT IS_DIRECTORY "${dir}")
      message(FATAL_ERROR "Extracting data/meshes from ${archive} failed (${rc}): ${err}")
    endif()
    file(WRITE "${stamp}" "${stamp_text}")
  endif()
  # The closed meshes the tests pin down (vertex and triangle counts, closedness): the six of
  # issue 3 first, then the other closed ones of the archive (see tools/meshio/tests/test_cgal_meshes.cpp).
  set(chosen elephant armadillo bunny00 refined_elephant cheese sphere)
  foreach(name IN LISTS chosen)
    if(NOT EXISTS "${dir}/${name}.off")
      message(FATAL_ERROR "CGAL's data archive ${archive} has no data/meshes/${name}.off")
    endif()
  endforeach()
  set(RAYPROOF_CGAL_MESH_DIR "${dir}" CACHE INTERNAL "CGAL's data/meshes, extracted")
  set(RAYPROOF_CGAL_MESHES "${chosen}" CACHE INTERNAL "CGAL meshes the tests pin down")
endfunction()
