cmake_minimum_required(VERSION 3.25)
project(flax VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FLAX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLAX_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)
option(FLAX_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)

add_compile_options(-Wall -Wextra -Werror)
if(FLAX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

set(FLAX_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The project's shared/ material")

if(FLAX_FUZZ)
  # libFuzzer target for the PDDL front-end only: it needs just src/pddl.
  file(GLOB FLAX_PDDL_SOURCES CONFIGURE_DEPENDS src/pddl/*.cpp)
  add_executable(pddl_fuzzer fuzz/pddl_fuzzer.cpp ${FLAX_PDDL_SOURCES})
  target_include_directories(pddl_fuzzer PRIVATE include src)
  target_compile_options(pddl_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
  target_link_options(pddl_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)

# The library, one static library per room of src/ (DESIGN.md: arrows point down the table).
# A room with no sources yet is an interface library, so the graph stays the same as rooms fill.
function(flax_room room)
  file(GLOB room_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${room}/*.cpp)
  if(room_sources)
    add_library(flax_${room} STATIC ${room_sources})
    target_include_directories(flax_${room} PUBLIC ${CMAKE_SOURCE_DIR}/include
                               PRIVATE ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(flax_${room} PUBLIC ${ARGN})
  else()
    add_library(flax_${room} INTERFACE)
    target_include_directories(flax_${room} INTERFACE ${CMAKE_SOURCE_DIR}/include)
    target_link_libraries(flax_${room} INTERFACE ${ARGN})
  endif()
endfunction()

# base: the primitives several rooms share (state packing, bucket queue, id hash table,
# parallel-for); it depends on nothing of Flax.
flax_room(base Threads::Threads)
flax_room(pddl fmt::fmt)
flax_room(plan flax_pddl)
flax_room(ground flax_pddl flax_base)
flax_room(search flax_ground flax_base Threads::Threads)
flax_room(learn flax_pddl Eigen3::Eigen nlohmann_json::nlohmann_json)
flax_room(rules flax_pddl nlohmann_json::nlohmann_json)
flax_room(mazenamo flax_pddl flax_plan PkgConfig::CAIRO nlohmann_json::nlohmann_json)
flax_room(methods flax_search flax_plan flax_learn flax_rules flax_mazenamo)
flax_room(bench flax_methods)
# Only the data locator needs the source tree's path; keeping it off every other file's command
# line lets a compiler cache share objects between checkouts.
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/methods/data_files.cpp PROPERTIES
                            COMPILE_DEFINITIONS FLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_library(flax_core INTERFACE)
target_link_libraries(flax_core INTERFACE flax_bench flax_methods flax_mazenamo flax_rules
                      flax_learn flax_search flax_ground flax_plan flax_pddl flax_base)

# The command: one file per subcommand.
file(GLOB FLAX_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(flax ${FLAX_CLI_SOURCES})
target_include_directories(flax PRIVATE src)
target_link_libraries(flax PRIVATE flax_core)

# Tests: one GoogleTest executable per folder of tests/.
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB FLAX_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*)
foreach(dir ${FLAX_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(room ${dir} NAME)
    file(GLOB room_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(room_sources)
      add_executable(test_${room} ${room_sources})
      target_include_directories(test_${room} PRIVATE src tests)
      # tests/<room> and tests/<room>_<topic> test the library of <room>; others link everything.
      string(REGEX REPLACE "_.*" "" library_room ${room})
      if(TARGET flax_${library_room})
        target_link_libraries(test_${room} PRIVATE flax_${library_room} GTest::gtest GTest::gtest_main)
      else()
        target_link_libraries(test_${room} PRIVATE flax_core GTest::gtest GTest::gtest_main)
      endif()
      target_compile_definitions(test_${room} PRIVATE
        FLAX_SHARED_DIR="${FLAX_SHARED_DIR}" FLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
        FLAX_BINARY="$<TARGET_FILE:flax>")
      if(room MATCHES "^cli")
        add_dependencies(test_${room} flax)
      endif()
      gtest_discover_tests(test_${room} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    endif()
  endif()
endforeach()

# Micro-benchmarks: one executable per file of bench/.
if(FLAX_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB FLAX_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
  foreach(src ${FLAX_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(bench_${name} ${src})
    target_include_directories(bench_${name} PRIVATE src)
    target_link_libraries(bench_${name} PRIVATE flax_core benchmark::benchmark)
    target_compile_definitions(bench_${name} PRIVATE
      FLAX_SHARED_DIR="${FLAX_SHARED_DIR}" FLAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endforeach()
endif()
