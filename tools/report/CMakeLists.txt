# rayproof-report: the main job — the sphereflake speed-vs-accuracy report (table + charts).
find_package(CLI11 REQUIRED)

# Charts are drawn by charts.py with Debian's python3-matplotlib. Prefer the system interpreter:
# a python3 earlier on PATH (pyenv, venv) usually lacks the Debian module.
find_program(RAYPROOF_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RAYPROOF_PYTHON)
  find_program(RAYPROOF_PYTHON NAMES python3 REQUIRED)
endif()
execute_process(COMMAND "${RAYPROOF_PYTHON}" -c "import matplotlib" RESULT_VARIABLE _mpl OUTPUT_QUIET ERROR_QUIET)
if(NOT _mpl EQUAL 0)
  message(WARNING "${RAYPROOF_PYTHON} cannot import matplotlib (apt install python3-matplotlib): the report will skip charts")
endif()

set(REPORT_PYTHON "${RAYPROOF_PYTHON}")
set(REPORT_CHARTS "${CMAKE_CURRENT_SOURCE_DIR}/charts.py")
configure_file(report_paths.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/report_paths.hpp" @ONLY)

add_executable(rayproof-report main.cpp)
target_include_directories(rayproof-report PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
target_link_libraries(rayproof-report PRIVATE rayproof::conformance CLI11::CLI11)
rayproof_target_options(rayproof-report)
rayproof_harness_options(rayproof-report)

# The report at a tiny scale, charts included: checks the whole pipeline end to end.
add_test(NAME report.smoke
  COMMAND rayproof-report --scale 0.003 --flake-width 16 --image-size 24 --levels 1-3 --min-time 0.001
          --meshes elephant
          --out "${CMAKE_CURRENT_BINARY_DIR}/smoke")
set_tests_properties(report.smoke PROPERTIES LABELS "report" TIMEOUT 600)
add_test(NAME report.smoke.outputs
  COMMAND "${RAYPROOF_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/charts.py" --check "${CMAKE_CURRENT_BINARY_DIR}/smoke")
set_tests_properties(report.smoke.outputs PROPERTIES LABELS "report" DEPENDS report.smoke)
