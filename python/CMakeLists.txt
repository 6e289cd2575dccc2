# The Python package `flax` (docs/python.md): python/flax/*.py and the extension flax._flax built
# from python/src/, laid out under <build>/python/flax so that PYTHONPATH=<build>/python imports
# it, plus the unittest suites of python/tests/ registered with ctest.

if(FLAX_SANITIZE)
  # The interpreter is not built with the sanitizers, so an instrumented extension could only be
  # loaded by preloading the runtime into it. The Release build runs the Python tests instead;
  # ctest lists this one as skipped so that the sanitizer run says what it left out.
  message(STATUS "flax: Python module and its tests not built in the sanitizer build "
                 "(the Python interpreter is not ASan-instrumented); the Release build runs them")
  add_test(NAME python_skipped_under_sanitizers
           COMMAND sh -c "echo 'Python tests run in the Release build only'; exit 77")
  set_tests_properties(python_skipped_under_sanitizers PROPERTIES SKIP_RETURN_CODE 77)
  return()
endif()

find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

# The extension is a shared object, so the room libraries it links are compiled position
# independent. -fno-semantic-interposition lets GCC inline and call directly across them as it
# does without -fPIC, so the `flax` binary built from the same objects keeps its speed.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fno-semantic-interposition FLAX_HAVE_NO_SEMANTIC_INTERPOSITION)
foreach(room pddl plan ground search learn rules mazenamo methods)
  get_target_property(room_type flax_${room} TYPE)
  if(room_type STREQUAL "STATIC_LIBRARY")
    set_target_properties(flax_${room} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    if(FLAX_HAVE_NO_SEMANTIC_INTERPOSITION)
      target_compile_options(flax_${room} PRIVATE -fno-semantic-interposition)
    endif()
  endif()
endforeach()

set(FLAX_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/flax)
file(GLOB FLAX_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation of the module (it would not reach into the static
# libraries, and it slows every build).
pybind11_add_module(_flax MODULE NO_EXTRAS ${FLAX_PYTHON_SOURCES})
target_link_libraries(_flax PRIVATE flax_methods flax_mazenamo flax_scene)
target_compile_definitions(_flax PRIVATE FLAX_VERSION="${PROJECT_VERSION}")
# Keep the library's own symbols out of the module's dynamic symbol table: only PyInit__flax.
target_link_options(_flax PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(_flax PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FLAX_PYTHON_PACKAGE_DIR})

file(GLOB FLAX_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/flax
     ${CMAKE_CURRENT_SOURCE_DIR}/flax/*.py)
foreach(file ${FLAX_PYTHON_FILES})
  configure_file(flax/${file} ${FLAX_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# One ctest entry per test file, run by the interpreter the module was built for.
set(FLAX_PYTHON_TEST_ENV "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "PYTHONDONTWRITEBYTECODE=1"
    "FLAX_BINARY=$<TARGET_FILE:flax>")
file(GLOB FLAX_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(test ${FLAX_PYTHON_TESTS})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME python_${name} COMMAND ${Python_EXECUTABLE} -m unittest -v ${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${FLAX_PYTHON_TEST_ENV}")
endforeach()
