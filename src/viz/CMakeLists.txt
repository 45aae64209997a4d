# Pictures of runs. armswing_viz and armswing_render draw run directories with MuJoCo's own
# renderer, offscreen on a hidden GLFW window (headless: under Xvfb with Mesa), write PNGs with
# lodepng and MP4s through ffmpeg. armswing_view walks live in a GLFW window. Built only when GLFW and lodepng are installed (Debian:
# libglfw3-dev liblodepng-dev); running needs xvfb xauth ffmpeg libgl1-mesa-dri.

find_package(glfw3 3.3 QUIET)
find_path(LODEPNG_INCLUDE_DIR lodepng.h)
find_library(LODEPNG_LIBRARY NAMES lodepng)

if(glfw3_FOUND AND LODEPNG_INCLUDE_DIR AND LODEPNG_LIBRARY)
  add_library(armswing_viz STATIC display.cpp glfw_display.cpp renderer.cpp snapshot_placement.cpp live_plot.cpp scene_window.cpp viewer.cpp replay.cpp)
  target_include_directories(armswing_viz PUBLIC "${CMAKE_SOURCE_DIR}/src" PRIVATE "${LODEPNG_INCLUDE_DIR}")
  target_link_libraries(armswing_viz PUBLIC armswing_experiment mujoco_lib PRIVATE glfw "${LODEPNG_LIBRARY}")

  add_executable(armswing_render render_main.cpp)
  target_link_libraries(armswing_render PRIVATE armswing_viz CLI11::CLI11)

  add_executable(armswing_view view_main.cpp)
  target_link_libraries(armswing_view PRIVATE armswing_viz CLI11::CLI11)
else()
  string(CONCAT _armswing_viz_skip "armswing_render and armswing_view not built: they need GLFW 3.3 and lodepng "
                "(apt-get install libglfw3-dev liblodepng-dev, rerun cmake)")
  message(STATUS "${_armswing_viz_skip}")
endif()

# Viz.Render and Viz.Viewer are always registered; without their tools they report skipped (77)
# and print why, rather than vanish from the test list.
if(BUILD_TESTING)
  find_program(XVFB_RUN xvfb-run)
  if(NOT XVFB_RUN AND NOT _armswing_viz_skip)
    set(_armswing_viz_skip "xvfb-run not found (apt-get install xvfb xauth, rerun cmake)")
    message(STATUS "Viz.Render and Viz.Viewer will report skipped: ${_armswing_viz_skip}")
  endif()
  # Registers test NAME: tests/viz/SCRIPT run on armswing and TARGET, or a stand-in that prints
  # _armswing_viz_skip and exits 77 when that is set.
  function(armswing_viz_test name script target)
    if(_armswing_viz_skip)
      add_test(NAME ${name} COMMAND bash -c "echo '${name}: SKIP: ${_armswing_viz_skip}'; exit 77")
    else()
      add_test(NAME ${name}
               COMMAND bash ${CMAKE_SOURCE_DIR}/tests/viz/${script} ${CMAKE_SOURCE_DIR}
                       $<TARGET_FILE:armswing> $<TARGET_FILE:${target}>)
    endif()
    set_tests_properties(${name} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  endfunction()
  armswing_viz_test(Viz.Render render_test.sh armswing_render)
  armswing_viz_test(Viz.Viewer viewer_test.sh armswing_view)
  # Viz.Report: src/viz/report.py writes one HTML page for a shortened `armswing reproduce` run
  # (figures from plots.py, snapshots and one video from armswing_render) and headless Chromium
  # checks it (tests/viz/report_test.sh, which itself exits 77 without chromium, xvfb-run or a
  # Python 3 with matplotlib).
  armswing_viz_test(Viz.Report report_test.sh armswing_render)
  set_tests_properties(Viz.Report PROPERTIES TIMEOUT 400)
endif()
unset(_armswing_viz_skip)

# The plotting part (Python), maintained separately.
include("${CMAKE_CURRENT_SOURCE_DIR}/plots.cmake")
