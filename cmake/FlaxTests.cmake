# Flax's own tests (FLAX_TESTS): one GoogleTest executable per folder of tests/, the layering
# check and the install/consumer test. Included from the top CMakeLists.txt.
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB FLAX_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*)
foreach(dir ${FLAX_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(room ${dir} NAME)
    file(GLOB room_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(FLAX_SANITIZE AND room STREQUAL "cli_slurm")
      # Starts real Slurm daemons and runs sweeps end to end: the Release stage runs it; the
      # sanitizer stage lists it as skipped (as the Python tests). The sweep and collection code
      # it drives is covered under the sanitizers by tests/harness/slurm_test.cpp.
      add_test(NAME cli_slurm_skipped_under_sanitizers
               COMMAND sh -c "echo 'Slurm tests run in the Release build only'; exit 77")
      set_tests_properties(cli_slurm_skipped_under_sanitizers PROPERTIES SKIP_RETURN_CODE 77)
      continue()
    endif()
    if(room_sources)
      add_executable(test_${room} ${room_sources})
      # White-box: tests see the private headers of the rooms they test.
      target_include_directories(test_${room} PRIVATE ${PROJECT_SOURCE_DIR}/src
                                 ${PROJECT_SOURCE_DIR}/tests)
      # tests/<room> and tests/<room>_<topic> test the library of <room>; others link everything.
      string(REGEX REPLACE "_.*" "" library_room ${room})
      if(library_room IN_LIST FLAX_ROOMS)
        target_link_libraries(test_${room} PRIVATE flax_${library_room} GTest::gtest GTest::gtest_main)
      else()
        target_link_libraries(test_${room} PRIVATE flax::flax GTest::gtest GTest::gtest_main)
      endif()
      # Tests that read pictures back call cairo themselves (the library loads it at run time).
      foreach(source IN LISTS room_sources)
        file(STRINGS ${source} cairo_include REGEX "#include <cairo")
        if(cairo_include)
          target_link_libraries(test_${room} PRIVATE PkgConfig::CAIRO)
          break()
        endif()
      endforeach()
      # tests/data is in the repository; ../shared may be absent (tests/test_data.hpp).
      target_compile_definitions(test_${room} PRIVATE
        FLAX_SHARED_DIR="${FLAX_SHARED_DIR}" FLAX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        FLAX_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data" FLAX_BINARY="$<TARGET_FILE:flax>")
      if(room MATCHES "^cli")
        add_dependencies(test_${room} flax)
      endif()
      gtest_discover_tests(test_${room} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    endif()
  endif()
endforeach()

# The layering table, written from the flax_room() declarations so that the check and the build
# cannot disagree: "room NAME USES..." (transitive), "header FILE ROOM", "internal ROOM" (its
# headers are shared with the rooms above it), "exception ROOM INCLUDE" and "generated DIR" (where
# configure-time headers such as a build's commit are written).
set(table "# Written by CMake from flax_room(); read by tests/layering/check_layering.sh.\n")
foreach(room IN LISTS FLAX_ROOMS)
  string(REPLACE ";" " " uses "${FLAX_ROOM_USES_${room}}")
  string(APPEND table "room ${room} ${uses}\n")
  if(EXISTS ${PROJECT_SOURCE_DIR}/include/flax/${room}.hpp)
    string(APPEND table "header ${room}.hpp ${room}\n")
  endif()
  foreach(header IN LISTS FLAX_ROOM_HEADERS_${room})
    string(APPEND table "header ${header} ${room}\n")
  endforeach()
endforeach()
foreach(room IN LISTS FLAX_INTERNAL_ROOMS)
  string(APPEND table "internal ${room}\n")
endforeach()
string(REPLACE ";" " " all_rooms "${FLAX_ROOMS}")
string(APPEND table "room cli ${all_rooms}\n")
foreach(exception IN LISTS FLAX_LAYERING_EXCEPTIONS)
  string(APPEND table "exception ${exception}\n")
endforeach()
string(APPEND table "generated ${PROJECT_BINARY_DIR}/generated\n")
file(WRITE ${PROJECT_BINARY_DIR}/layering.table "${table}")

add_test(NAME layering
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/layering/check_layering.sh
                 ${PROJECT_BINARY_DIR}/layering.table ${PROJECT_SOURCE_DIR})
# The check must be able to fail: it runs again on a copy of the tree with violations planted.
add_test(NAME layering_catches_violations
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/layering/check_layering.sh --self-test
                 ${PROJECT_BINARY_DIR}/layering.table ${PROJECT_SOURCE_DIR})

# Install into a temporary prefix, build consumers against it (find_package and pkg-config), run
# them and the installed command on a bundled task; exit 77 means skipped.
if(FLAX_INSTALL)
  set(launcher "${CMAKE_CXX_COMPILER_LAUNCHER}")
  if(NOT launcher)
    set(launcher "$ENV{CMAKE_CXX_COMPILER_LAUNCHER}")
  endif()
  add_test(NAME package_consumer
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/package/package_test.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(package_consumer PROPERTIES SKIP_RETURN_CODE 77
    ENVIRONMENT "CMAKE_COMMAND=${CMAKE_COMMAND};FLAX_CXX=${CMAKE_CXX_COMPILER};FLAX_GENERATOR=${CMAKE_GENERATOR};FLAX_LAUNCHER=${launcher}")
endif()
