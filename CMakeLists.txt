cmake_minimum_required(VERSION 3.25)
project(flax VERSION 0.1.0
        DESCRIPTION "Fast task planning with neuro-symbolic relaxation"
        LANGUAGES CXX)

# Every path below is relative to this project, never to CMAKE_SOURCE_DIR, so that Flax builds
# the same as the top-level project, under add_subdirectory() and under FetchContent.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release)
  endif()
endif()

# Tests, micro-benchmarks, -Werror and install rules are for Flax's own build; a project that
# embeds Flax gets the library and the command and needs neither GoogleTest nor Google Benchmark.
option(FLAX_TESTS "Build the GoogleTest suites and register the ctest tests" ${PROJECT_IS_TOP_LEVEL})
option(FLAX_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(FLAX_WERROR "Treat compiler warnings as errors" ${PROJECT_IS_TOP_LEVEL})
option(FLAX_INSTALL "Generate the install rules and the CPack package" ${PROJECT_IS_TOP_LEVEL})
option(FLAX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLAX_FUZZ "Build the libFuzzer targets (needs clang); alone: only them, for campaigns" OFF)

# Directory-scoped, so an embedding project's own targets keep their flags.
add_compile_options(-Wall -Wextra)
# Not for the fuzz build: clang warns where g++ (the compiler -Werror is held to) does not.
if(FLAX_WERROR AND NOT FLAX_FUZZ)
  add_compile_options(-Werror)
endif()
set(FLAX_SANITIZE_FLAGS -fsanitize=address,undefined)
if(FLAX_SANITIZE)
  add_compile_options(${FLAX_SANITIZE_FLAGS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # The sanitizers' instrumentation makes g++ 12 report -Wmaybe-uninitialized falsely (inside
  # std::regex and std::optional, for example), and -Werror would turn that into a failed build.
  # The Release build keeps the warning, where it is reliable.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(${FLAX_SANITIZE_FLAGS})
endif()

set(FLAX_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The project's shared/ material")

if(FLAX_FUZZ AND FLAX_SANITIZE)
  # The test command's sanitizer build (scripts/test.sh): one clang build serves the tests under
  # ASan+UBSan and the short fuzz runs. Only libFuzzer's cheap edge counters are compiled in (no
  # comparison tracing), so the tests run at close to a plain sanitizer build's speed.
  add_compile_options(-fsanitize-coverage=inline-8bit-counters,pc-table)
  set(FLAX_INSTALL OFF)
elseif(FLAX_FUZZ)
  # The campaign build (fuzz/, docs/hardening.md): the whole library instrumented for libFuzzer's
  # full coverage (comparisons traced too) and the sanitizers, one fuzzer per reader; no tests,
  # command or package.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(FLAX_TESTS OFF)
  set(FLAX_BENCHMARKS OFF)
  set(FLAX_INSTALL OFF)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

# The library: one static library flax_<room> per folder src/<room> (docs/modules.md; the
# design's table of rooms). A room sees the public headers (include/flax/) and its own folder,
# nothing else: its private include directory holds a single link, <room> -> src/<room>, so it
# includes its own headers as "<room>/x.hpp" while "<other room>/x.hpp" does not compile; and
# tests/layering checks that public headers are only included down the table.
#
#   flax_room(ROOM [INTERNAL] [USES room...] [LINKS target...] [HEADERS header...])
#
# USES are the rooms below it that ROOM may use (linked PUBLIC: the public headers include each
# other down the table); LINKS third-party targets; HEADERS the public headers in include/flax/
# that ROOM owns besides include/flax/ROOM.hpp. INTERNAL marks a room of shared primitives whose
# headers the rooms above it include as "ROOM/x.hpp" (they are never installed). A room without
# sources yet is an interface library, so the graph stays the same while rooms fill. All are
# position-independent, so a shared module (the Python binding) can link them.
set(FLAX_ROOMS "")
set(FLAX_STATIC_ROOMS "")
set(FLAX_INTERNAL_ROOMS "")
set(FLAX_THIRD_PARTY "")
function(flax_room room)
  cmake_parse_arguments(PARSE_ARGV 1 arg "INTERNAL" "" "USES;LINKS;HEADERS")
  set(target flax_${room})
  set(uses "")
  foreach(used IN LISTS arg_USES)
    if(NOT TARGET flax_${used})
      message(FATAL_ERROR "flax_room(${room}): room '${used}' must be declared before it")
    endif()
    list(APPEND uses flax_${used})
  endforeach()
  # The room's own folder, alone in an include directory of the build tree.
  set(private_dir ${PROJECT_BINARY_DIR}/private_include/${room})
  file(MAKE_DIRECTORY ${private_dir})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${room} ${private_dir}/${room} SYMBOLIC)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${room}/*.cpp)
  set(public_includes $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(arg_INTERNAL)
    list(APPEND public_includes $<BUILD_INTERFACE:${private_dir}>)
    set(FLAX_INTERNAL_ROOMS ${FLAX_INTERNAL_ROOMS} ${room} PARENT_SCOPE)
  endif()
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${public_includes} PRIVATE ${private_dir})
    target_compile_features(${target} PUBLIC cxx_std_20)
    target_link_libraries(${target} PUBLIC ${uses} ${arg_LINKS})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    set(FLAX_STATIC_ROOMS ${FLAX_STATIC_ROOMS} ${room} PARENT_SCOPE)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${public_includes})
    target_compile_features(${target} INTERFACE cxx_std_20)
    target_link_libraries(${target} INTERFACE ${uses} ${arg_LINKS})
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${room})
  add_library(flax::${room} ALIAS ${target})

  # The transitive closure of USES, for the layering check.
  set(closure ${arg_USES})
  foreach(used IN LISTS arg_USES)
    list(APPEND closure ${FLAX_ROOM_USES_${used}})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set(FLAX_ROOM_USES_${room} ${closure} PARENT_SCOPE)
  set(FLAX_ROOM_HEADERS_${room} ${arg_HEADERS} PARENT_SCOPE)
  set(FLAX_THIRD_PARTY ${FLAX_THIRD_PARTY} ${arg_LINKS} PARENT_SCOPE)
  set(FLAX_ROOMS ${FLAX_ROOMS} ${room} PARENT_SCOPE)
endfunction()


# Bottom to top; a room may use only rooms declared above it in this list. base: the primitives
# several rooms share (state packing, bucket queue, id hash table, parallel-for).
flax_room(base INTERNAL LINKS Threads::Threads)
flax_room(pddl LINKS fmt::fmt HEADERS lifted_task.hpp errors.hpp names.hpp deadline.hpp work_meter.hpp)
# jsonio: reading JSON other programs wrote, with Flax's errors (file:line:column, JSON paths).
flax_room(jsonio INTERNAL USES pddl LINKS nlohmann_json::nlohmann_json)
flax_room(ground USES pddl base HEADERS ground_task.hpp ground_restrict.hpp)
flax_room(search USES ground base LINKS Threads::Threads HEADERS expansion_hook.hpp)
flax_room(plan USES pddl)
flax_room(learn USES pddl jsonio LINKS Eigen3::Eigen nlohmann_json::nlohmann_json)
flax_room(rules USES pddl jsonio LINKS nlohmann_json::nlohmann_json)
flax_room(mazenamo USES pddl plan jsonio base LINKS nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
flax_room(methods USES search plan learn rules jsonio LINKS Threads::Threads HEADERS run_record.hpp solve.hpp portfolio.hpp)
flax_room(training USES methods learn mazenamo base jsonio)
flax_room(domains USES training methods plan pddl base)
flax_room(scene USES pddl plan methods mazenamo jsonio base LINKS nlohmann_json::nlohmann_json)
# The rooms that draw compile against cairo's headers but do not link it: libcairo and its 17
# libraries are loaded on the first drawing (src/mazenamo/cairo_runtime.cpp), not at every start.
foreach(drawing_room mazenamo scene)
  target_include_directories(flax_${drawing_room} SYSTEM PRIVATE ${CAIRO_INCLUDE_DIRS})
endforeach()
flax_room(harness USES methods base jsonio LINKS nlohmann_json::nlohmann_json ZLIB::ZLIB HEADERS slurm.hpp)

# The commit of the binary, for the record of every run (flax/run_record.hpp, build_commit()):
# captured at configure time into a header only the record's writer includes.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE FLAX_BUILD_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE flax_git_result)
if(NOT flax_git_result EQUAL 0 OR FLAX_BUILD_COMMIT STREQUAL "")
  set(FLAX_BUILD_COMMIT unknown)
endif()
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/generated/flax_build_commit.hpp
     CONTENT "#define FLAX_BUILD_COMMIT \"${FLAX_BUILD_COMMIT}\"\n")
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/methods/run_record.cpp PROPERTIES
                            INCLUDE_DIRECTORIES ${PROJECT_BINARY_DIR}/generated)

# The data locator is the one file that knows where this build and its install live; keeping the
# paths off every other file's command line lets a compiler cache share objects between checkouts.
# The source tree is used only by programs inside this build tree (src/methods/data_files.cpp).
set(FLAX_INSTALL_DATA_DIRS "${CMAKE_INSTALL_FULL_DATADIR}/flax/data")
if(FLAX_INSTALL)
  # A .deb installs under /usr whatever this tree's prefix is; a program linking the packaged
  # library must find the packaged data too.
  list(APPEND FLAX_INSTALL_DATA_DIRS "/usr/${CMAKE_INSTALL_DATADIR}/flax/data")
  list(REMOVE_DUPLICATES FLAX_INSTALL_DATA_DIRS)
endif()
string(REPLACE ";" ":" flax_install_data_path "${FLAX_INSTALL_DATA_DIRS}")
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/methods/data_files.cpp PROPERTIES
  COMPILE_DEFINITIONS "FLAX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";FLAX_BUILD_DIR=\"${CMAKE_BINARY_DIR}\";FLAX_INSTALL_DATA_DIRS=\"${flax_install_data_path}\"")

# flax::flax: every room, for programs that link Flax (exported under the same name).
add_library(flax_library INTERFACE)
list(REVERSE FLAX_ROOMS)
foreach(room IN LISTS FLAX_ROOMS)
  target_link_libraries(flax_library INTERFACE flax_${room})
endforeach()
list(REVERSE FLAX_ROOMS)
if(FLAX_SANITIZE)
  # Instrumented objects need the sanitizer runtimes in whatever program links them.
  target_link_options(flax_library INTERFACE ${FLAX_SANITIZE_FLAGS})
endif()
set_target_properties(flax_library PROPERTIES EXPORT_NAME flax)
add_library(flax::flax ALIAS flax_library)

# The fuzz targets (fuzz/targets.hpp), shared by the libFuzzer executables of the fuzz build and
# the corpus replay of the tests (tests/fuzz).
file(GLOB FLAX_FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*_target*.cpp)
if(FLAX_FUZZ OR FLAX_TESTS)
  add_library(flax_fuzz_targets STATIC ${FLAX_FUZZ_TARGET_SOURCES}
              ${PROJECT_SOURCE_DIR}/fuzz/fixtures.cpp ${PROJECT_SOURCE_DIR}/fuzz/targets.cpp)
  target_include_directories(flax_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR}/fuzz)
  target_link_libraries(flax_fuzz_targets PUBLIC flax::flax)
  target_compile_definitions(flax_fuzz_targets PRIVATE FLAX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(FLAX_FUZZ)
  foreach(name pddl plan rules model map_text map_json stats scene)
    add_executable(${name}_fuzzer ${PROJECT_SOURCE_DIR}/fuzz/libfuzzer_main.cpp)
    target_compile_definitions(${name}_fuzzer PRIVATE FLAX_FUZZ_TARGET=${name})
    target_link_libraries(${name}_fuzzer PRIVATE flax_fuzz_targets)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endforeach()
  if(NOT FLAX_SANITIZE)
    return()
  endif()
endif()

# The command: one file per subcommand; it may use every room, but only through public headers.
file(GLOB FLAX_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(flax ${FLAX_CLI_SOURCES})
set(cli_dir ${PROJECT_BINARY_DIR}/private_include/cli)
file(MAKE_DIRECTORY ${cli_dir})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/cli ${cli_dir}/cli SYMBOLIC)
target_include_directories(flax PRIVATE ${cli_dir})
set(FLAX_LAYERING_EXCEPTIONS "")
target_link_libraries(flax PRIVATE flax::flax)
if(FLAX_SANITIZE)
  # What the command and its tests check for a sanitizer build, whichever compiler made it (g++
  # says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer)).
  target_compile_definitions(flax PRIVATE FLAX_SANITIZED=1)
endif()

if(FLAX_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/FlaxInstall.cmake)
endif()

if(FLAX_TESTS)
  include(${PROJECT_SOURCE_DIR}/cmake/FlaxTests.cmake)
  # The methods tests build their tasks from MazeNamo maps: a fixture of the tests, not a
  # dependency of the planner library (which does not link MazeNamo or cairo).
  target_link_libraries(test_methods PRIVATE flax_mazenamo)
  target_link_libraries(test_fuzz PRIVATE flax_fuzz_targets)
  if(FLAX_SANITIZE)
    target_compile_definitions(test_cli_hardening PRIVATE FLAX_SANITIZED=1)
    target_compile_definitions(test_cli_bench PRIVATE FLAX_SANITIZED=1)
  endif()
endif()

# Micro-benchmarks: one executable per file of bench/ (white-box: they see src/).
if(FLAX_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB FLAX_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${FLAX_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(bench_${name} ${src})
    target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(bench_${name} PRIVATE flax::flax benchmark::benchmark)
    target_compile_definitions(bench_${name} PRIVATE
      FLAX_SHARED_DIR="${FLAX_SHARED_DIR}" FLAX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      FLAX_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  endforeach()
endif()

# ---- Python module (python/, docs/python.md) -------------------------------------------------
# `import flax`: on by default where pybind11 (Debian: pybind11-dev) and the Python headers are
# installed. python/CMakeLists.txt makes the room libraries position independent.
find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 QUIET CONFIG)
endif()
if(pybind11_FOUND)
  set(FLAX_PYTHON_DEFAULT ON)
else()
  set(FLAX_PYTHON_DEFAULT OFF)
endif()
option(FLAX_PYTHON "Build the Python module flax (needs pybind11 and the Python headers)"
       ${FLAX_PYTHON_DEFAULT})
if(FLAX_PYTHON)
  add_subdirectory(python)
else()
  message(STATUS "flax: Python module off (install pybind11-dev and python3-dev, or "
                 "-DFLAX_PYTHON=ON)")
endif()
