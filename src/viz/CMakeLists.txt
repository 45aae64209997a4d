# Pictures of runs. armswing_viz and armswing_render draw run directories with MuJoCo's own
# renderer, offscreen on a hidden GLFW window (headless: under Xvfb with Mesa), write PNGs with
# lodepng and MP4s through ffmpeg. armswing_view walks live in a GLFW window. Built only when GLFW and lodepng are installed (Debian:
# libglfw3-dev liblodepng-dev); running needs xvfb xauth ffmpeg libgl1-mesa-dri.

find_package(glfw3 3.3 QUIET)
find_path(LODEPNG_INCLUDE_DIR lodepng.h)
find_library(LODEPNG_LIBRARY NAMES lodepng)

if(glfw3_FOUND AND LODEPNG_INCLUDE_DIR AND LODEPNG_LIBRARY)
  add_library(armswing_viz STATIC display.cpp glfw_display.cpp renderer.cpp live_plot.cpp viewer.cpp)
  target_include_directories(armswing_viz PUBLIC "${CMAKE_SOURCE_DIR}/src" PRIVATE "${LODEPNG_INCLUDE_DIR}")
  target_link_libraries(armswing_viz PUBLIC armswing_experiment mujoco_lib PRIVATE glfw "${LODEPNG_LIBRARY}")

  add_executable(armswing_render render_main.cpp)
  target_link_libraries(armswing_render PRIVATE armswing_viz CLI11::CLI11)

  add_executable(armswing_view view_main.cpp)
  target_link_libraries(armswing_view PRIVATE armswing_viz CLI11::CLI11)

  find_program(XVFB_RUN xvfb-run)
  if(BUILD_TESTING AND XVFB_RUN)
    add_test(NAME Viz.Render
             COMMAND bash ${CMAKE_SOURCE_DIR}/tests/viz/render_test.sh ${CMAKE_SOURCE_DIR}
                     $<TARGET_FILE:armswing> $<TARGET_FILE:armswing_render>)
    set_tests_properties(Viz.Render PROPERTIES TIMEOUT 300)
    add_test(NAME Viz.Viewer
             COMMAND bash ${CMAKE_SOURCE_DIR}/tests/viz/viewer_test.sh ${CMAKE_SOURCE_DIR}
                     $<TARGET_FILE:armswing> $<TARGET_FILE:armswing_view>)
    set_tests_properties(Viz.Viewer PROPERTIES TIMEOUT 300)
  elseif(BUILD_TESTING)
    message(STATUS "Viz.Render and Viz.Viewer tests skipped: xvfb-run not found (apt-get install xvfb xauth)")
  endif()
else()
  message(STATUS "armswing_render and armswing_view skipped: needs GLFW 3.3 and lodepng (apt-get install libglfw3-dev liblodepng-dev)")
endif()

# The plotting part and the report page (Python), maintained separately.
include("${CMAKE_CURRENT_SOURCE_DIR}/plots.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/report.cmake")
