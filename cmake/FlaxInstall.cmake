# Install rules (FLAX_INSTALL): the command, the libraries and headers as the exported package
# Flax (find_package(Flax) gives flax::flax), a pkg-config file, the shipped data, and the CPack
# Debian package. Included from the top CMakeLists.txt after the targets exist.
set(FLAX_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Flax)
set(FLAX_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/flax/data)

set(room_targets "")
foreach(room IN LISTS FLAX_ROOMS)
  list(APPEND room_targets flax_${room})
endforeach()
install(TARGETS ${room_targets} flax_library EXPORT FlaxTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS flax RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/flax DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${FLAX_DATA_INSTALL_DIR})

# How a consumer finds each third-party target the rooms link (LINKS of flax_room()), for
# FlaxConfig.cmake and flax.pc; a target missing here stops the configure, so the installed
# package never lacks a dependency the libraries need.
set(flax_find_fmt::fmt "find_dependency(fmt)")
set(flax_pc_fmt::fmt "fmt")
set(flax_find_Eigen3::Eigen "find_dependency(Eigen3 3.4 NO_MODULE)")
set(flax_pc_Eigen3::Eigen "eigen3")
set(flax_find_nlohmann_json::nlohmann_json "find_dependency(nlohmann_json 3)")
set(flax_pc_nlohmann_json::nlohmann_json "nlohmann_json")
set(flax_find_Threads::Threads "find_dependency(Threads)")
set(flax_pc_Threads::Threads "")  # -pthread in Libs
set(flax_find_ZLIB::ZLIB "find_dependency(ZLIB)")
set(flax_pc_ZLIB::ZLIB "zlib")
# The drawing rooms load libcairo at run time (src/mazenamo/cairo_runtime.cpp): dlopen, in libc
# since glibc 2.34, in libdl before (-ldl in flax.pc either way).
set(flax_find_dl "")
set(flax_pc_dl "")
set(FLAX_FIND_DEPENDENCIES "")
set(FLAX_PC_REQUIRES "")
set(third_party ${FLAX_THIRD_PARTY})
list(REMOVE_DUPLICATES third_party)
foreach(dependency IN LISTS third_party)
  if(NOT DEFINED flax_find_${dependency})
    message(FATAL_ERROR "cmake/FlaxInstall.cmake: say how a consumer finds ${dependency} "
                        "(flax_find_${dependency} and flax_pc_${dependency})")
  endif()
  string(APPEND FLAX_FIND_DEPENDENCIES "${flax_find_${dependency}}\n")
  if(flax_pc_${dependency})
    string(APPEND FLAX_PC_REQUIRES " ${flax_pc_${dependency}}")
  endif()
endforeach()
string(STRIP "${FLAX_PC_REQUIRES}" FLAX_PC_REQUIRES)

install(EXPORT FlaxTargets NAMESPACE flax:: DESTINATION ${FLAX_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/FlaxConfig.cmake.in
  ${PROJECT_BINARY_DIR}/FlaxConfig.cmake INSTALL_DESTINATION ${FLAX_CMAKE_DIR}
  PATH_VARS FLAX_DATA_INSTALL_DIR CMAKE_INSTALL_INCLUDEDIR)
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FlaxConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FlaxConfig.cmake ${PROJECT_BINARY_DIR}/FlaxConfigVersion.cmake
        DESTINATION ${FLAX_CMAKE_DIR})

# pkg-config: the prefix is found from the .pc file's own place, so the file stays right when the
# tree is installed with `cmake --install --prefix` elsewhere or packaged under /usr.
file(RELATIVE_PATH FLAX_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" FLAX_PC_TO_PREFIX "${FLAX_PC_TO_PREFIX}")
set(FLAX_PC_LIBS "")
set(static_rooms ${FLAX_STATIC_ROOMS})
list(REVERSE static_rooms)  # a static library before the ones it uses
foreach(room IN LISTS static_rooms)
  string(APPEND FLAX_PC_LIBS " -lflax_${room}")
endforeach()
set(FLAX_PC_SANITIZE "")
if(FLAX_SANITIZE)
  string(REPLACE ";" " " FLAX_PC_SANITIZE " ${FLAX_SANITIZE_FLAGS}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/flax.pc.in ${PROJECT_BINARY_DIR}/flax.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/flax.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The Debian package: `cpack -G DEB` in the build tree writes flax_<version>_<arch>.deb.
set(FLAX_PACKAGE_MAINTAINER
    "Flax maintainers <maintainers@users.noreply.flax.example>"
    CACHE STRING "The Maintainer field of the Debian package")
set(CPACK_VERBATIM_VARIABLES ON)  # the description quotes the paper's title
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME flax)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The Flax project")
set(CPACK_PACKAGE_CONTACT "${FLAX_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "task planner: fast task planning with neuro-symbolic relaxation")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${FLAX_PACKAGE_MAINTAINER}")
# The run-time libraries of the command, as dpkg-shlibdeps reads them from the binary, and
# libcairo, which the binary loads only when it draws (dpkg-shlibdeps cannot see it).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libcairo2 (>= 1.16)")
# What a program built against the static libraries and headers needs (FlaxConfig.cmake, flax.pc).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "g++ (>= 4:12), cmake (>= 3.25), pkg-config, libfmt-dev, libeigen3-dev, nlohmann-json3-dev")
# CPack puts the summary first and indents these lines as the extended description.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"Flax implements \"Fast Task Planning with Neuro-Symbolic Relaxation\": a graph neural
network scores the objects of a PDDL task, a rule-relaxed rough plan and complementary rules
restore what pruning lost, and LAMA-style or optimal A* search plans on the result. Every plan
it returns has been validated against the full task.

The package holds the flax command, the static C++ library with its headers, its CMake package
(find_package(Flax)) and pkg-config file, and the shipped domains, rules, trained models and
example tasks under /usr/share/flax/data.")
include(CPack)
