# A program that uses an installed Flax the way a robot program would: find_package(Flax) and
# flax::flax. Built and run by tests/package/package_test.sh against a temporary install prefix.
cmake_minimum_required(VERSION 3.25)
project(flax_consumer LANGUAGES CXX)

find_package(Flax 0.1 REQUIRED)

add_executable(flax_consumer main.cpp)
target_link_libraries(flax_consumer PRIVATE flax::flax)
