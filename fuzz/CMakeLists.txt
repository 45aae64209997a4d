# The config loader's libFuzzer target: a project of its own, configured with clang++
# (tests/fuzz/config_fuzz_test.sh does it; see fuzz/README.md).
cmake_minimum_required(VERSION 3.22)
project(armswing_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "armswing fuzz: libFuzzer needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# yaml-cpp is Debian's (built with g++ against libstdc++, which clang++ uses too); not instrumented.
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# config.cpp and config_registry.cpp need only headers of the other rooms (model/human_model.hpp
# for BodyParams, gait/gait_plan.hpp for GaitParams) and gait/speed_relation.cpp (gait.speed).
set(ARMSWING_SRC "${CMAKE_CURRENT_SOURCE_DIR}/../src")
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
               -fno-omit-frame-pointer)

add_executable(config_fuzz config_fuzz.cpp "${ARMSWING_SRC}/experiment/config.cpp"
                           "${ARMSWING_SRC}/experiment/config_registry.cpp"
                           "${ARMSWING_SRC}/gait/speed_relation.cpp")
target_include_directories(config_fuzz PRIVATE "${ARMSWING_SRC}")
# human_model.hpp names the data folder in a default argument; the fuzzer never reads it.
target_compile_definitions(config_fuzz PRIVATE ARMSWING_DATA_DIR="${ARMSWING_SRC}/../data")
target_compile_options(config_fuzz PRIVATE ${FUZZ_FLAGS} -Wall -Wextra -Wno-unused-parameter)
target_link_options(config_fuzz PRIVATE ${FUZZ_FLAGS})
target_link_libraries(config_fuzz PRIVATE yaml-cpp Eigen3::Eigen)
