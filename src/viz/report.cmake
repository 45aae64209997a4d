# The CTest test Viz.Report: src/viz/report.py writes one HTML page for a shortened
# `armswing reproduce` run (figures from plots.py, snapshots and one video from armswing_render)
# and headless Chromium checks it (tests/viz/report_test.sh). Skipped (77) without chromium,
# xvfb-run or a Python 3 with matplotlib. include()d from src/viz/CMakeLists.txt.
if(BUILD_TESTING AND TARGET armswing_render)
  add_test(NAME Viz.Report
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/viz/report_test.sh ${CMAKE_SOURCE_DIR}
                   $<TARGET_FILE:armswing> $<TARGET_FILE:armswing_render>)
  set_tests_properties(Viz.Report PROPERTIES TIMEOUT 400 SKIP_RETURN_CODE 77)
endif()
