# Figures of run directories drawn by src/viz/plots.py (Python 3, matplotlib, numpy), and the
# CTest test Viz.Plots that draws them from a small walk and tiny sweeps.
# include()d from src/viz/CMakeLists.txt. Without matplotlib the test reports "skipped" (77).
find_package(Python3 COMPONENTS Interpreter)

if(BUILD_TESTING)
  # The interpreter CMake found is tried first; plots_test.sh falls back to python3 on PATH and
  # /usr/bin/python3 when that one lacks matplotlib (e.g. a pyenv or venv Python).
  set(_armswing_plots_python "")
  if(Python3_Interpreter_FOUND)
    set(_armswing_plots_python "${Python3_EXECUTABLE}")
  else()
    message(STATUS "armswing viz: no Python 3 interpreter found; Viz.Plots will look for python3 itself")
  endif()
  add_test(NAME Viz.Plots
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/viz/plots_test.sh ${CMAKE_SOURCE_DIR}
                   $<TARGET_FILE:armswing> ${_armswing_plots_python})
  set_tests_properties(Viz.Plots PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  unset(_armswing_plots_python)
endif()
