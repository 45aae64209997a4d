cmake_minimum_required(VERSION 3.22)
project(armswing VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Debian's mujoco CMake package lists a qhull include folder it does not need; use the library directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY NAMES mujoco REQUIRED)
add_library(mujoco_lib INTERFACE)
target_include_directories(mujoco_lib INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mujoco_lib INTERFACE ${MUJOCO_LIBRARY})
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# Where the shared data (de Leva table) lives; the default is the workplace layout.
set(ARMSWING_DATA_DIR "${CMAKE_SOURCE_DIR}/data" CACHE PATH "armswing data folder")

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# One static library per room; each room's sources are its folder's .cpp files.
function(armswing_room name)
  file(GLOB _src CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/${name}/*.cpp")
  add_library(armswing_${name} STATIC ${_src})
  target_include_directories(armswing_${name} PUBLIC "${CMAKE_SOURCE_DIR}/src")
  target_link_libraries(armswing_${name} PUBLIC ${ARGN})
endfunction()

armswing_room(model)
target_compile_definitions(armswing_model PUBLIC ARMSWING_DATA_DIR="${ARMSWING_DATA_DIR}")
armswing_room(gait Eigen3::Eigen)
armswing_room(robot mujoco_lib Eigen3::Eigen)
armswing_room(wbc armswing_robot)
armswing_room(sim armswing_robot armswing_model)
armswing_room(experiment armswing_model armswing_gait armswing_wbc armswing_sim yaml-cpp nlohmann_json::nlohmann_json)

add_executable(armswing src/app/main.cpp)
target_link_libraries(armswing PRIVATE armswing_experiment CLI11::CLI11)
target_compile_definitions(armswing PRIVATE ARMSWING_CONFIG_DIR="${CMAKE_SOURCE_DIR}/configs")

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(room model robot wbc gait sim experiment app)
    file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/${room}/*.cpp")
    if(_tests)
      add_executable(test_${room} ${_tests})
      target_link_libraries(test_${room} PRIVATE armswing_experiment GTest::gtest_main)
      target_compile_definitions(test_${room} PRIVATE
        ARMSWING_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ARMSWING_BINARY="$<TARGET_FILE:armswing>")
      add_dependencies(test_${room} armswing)
      gtest_discover_tests(test_${room} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
    endif()
  endforeach()
  # The config loader's fuzzer (clang++/libFuzzer, its own build in build/fuzz).
  add_subdirectory(tests/fuzz)
  # A study through a real single-node Slurm cluster.
  add_subdirectory(tests/slurm)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB _bench CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/bench/*.cpp")
  if(_bench)
    add_executable(armswing_bench ${_bench})
    target_link_libraries(armswing_bench PRIVATE armswing_experiment benchmark::benchmark)
    target_compile_definitions(armswing_bench PRIVATE ARMSWING_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()

# One control tick per support under callgrind (bench/callgrind/tick_callgrind.cpp), where
# valgrind's client-request header is installed: the instruction counts of docs/performance.md.
find_file(ARMSWING_CALLGRIND_H valgrind/callgrind.h)
if(ARMSWING_CALLGRIND_H)
  add_executable(armswing_tick_callgrind bench/callgrind/tick_callgrind.cpp)
  target_link_libraries(armswing_tick_callgrind PRIVATE armswing_experiment)
  target_compile_definitions(armswing_tick_callgrind PRIVATE ARMSWING_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# Pictures of runs (figures, snapshots, video): its own CMake file, optional parts inside.
add_subdirectory(src/viz)
# `armswing report` runs src/viz/report.py with the renderer built here.
target_compile_definitions(armswing PRIVATE ARMSWING_VIZ_DIR="${CMAKE_SOURCE_DIR}/src/viz")
if(TARGET armswing_render)
  target_compile_definitions(armswing PRIVATE ARMSWING_RENDER_BINARY="$<TARGET_FILE:armswing_render>")
  add_dependencies(armswing armswing_render)
endif()
# `armswing view` runs the live viewer built here.
if(TARGET armswing_view)
  target_compile_definitions(armswing PRIVATE ARMSWING_VIEW_BINARY="$<TARGET_FILE:armswing_view>")
  add_dependencies(armswing armswing_view)
endif()
