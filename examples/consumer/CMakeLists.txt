# A project of a user's own that takes an nhgen controller home: it finds the
# installed package, generates the car's controller from a bundled spec at
# build time, and runs closed loops of its own, from C++ (the classes) and from
# C (the C ABI). Build it against an install (docs/packaging.md):
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-consumer && build-consumer/car_loop && build-consumer/car_loop_c
# -DCONSUMER_PYTHON=ON also builds the Python module (pybind11, numpy).
cmake_minimum_required(VERSION 3.22)
project(nhgen_consumer LANGUAGES C CXX)

find_package(nhgen 0.1 REQUIRED)

option(CONSUMER_PYTHON "also build the Python module of the car" OFF)
if(CONSUMER_PYTHON)
  nhgen_generate(car SPEC ${CMAKE_CURRENT_SOURCE_DIR}/../four_wheel_car.yaml PYTHON)
else()
  nhgen_generate(car SPEC ${CMAKE_CURRENT_SOURCE_DIR}/../four_wheel_car.yaml)
endif()

add_executable(car_loop car_loop.cpp)
target_link_libraries(car_loop PRIVATE car)

add_executable(car_loop_c car_loop.c)
set_target_properties(car_loop_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(car_loop_c PRIVATE car m)
