# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# EpiCell2D: a LAMMPS plugin package for growing 2D epithelial tissue.
#
#   cmake -S . -B build -D LAMMPS_SOURCE_DIR=/path/to/lammps/src   (plugin convention)
#   cmake --build build && ctest --test-dir build
#
# tools/setup/setup.sh builds a matching LAMMPS from Debian's source package; its
# prefix holds src/ (headers), lib/liblammps.so (for the in-process tests) and bin/lmp.
cmake_minimum_required(VERSION 3.16)
project(EpiCell2D VERSION 0.1 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "Build out of source: cmake -S . -B build ...")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS src/ folder whose headers the plugin is built against")
if(NOT LAMMPS_SOURCE_DIR OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/lammps.h")
  message(FATAL_ERROR "Set -D LAMMPS_SOURCE_DIR=<lammps>/src (found no lammps.h in "
    "'${LAMMPS_SOURCE_DIR}'); tools/setup/setup.sh --print-prefix builds one: use <prefix>/src")
endif()
get_filename_component(LAMMPS_PREFIX "${LAMMPS_SOURCE_DIR}/.." ABSOLUTE)

# The plugin must use the host's integer sizes and MPI; the plugin also checks the
# sizes when it is loaded and refuses to register on a mismatch.
set(LAMMPS_SIZES "smallbig" CACHE STRING "LAMMPS integer sizes of the host (smallbig, bigbig, smallsmall)")
set_property(CACHE LAMMPS_SIZES PROPERTY STRINGS smallbig bigbig smallsmall)
string(TOUPPER "${LAMMPS_SIZES}" LAMMPS_SIZES_UPPER)
option(LAMMPS_MPI "Host LAMMPS is built with MPI (off: STUBS)" ON)

# LAMMPS version as YYYYMMDD, for the compatibility layer (src/compat). version.h holds
#   #define LAMMPS_VERSION "29 Sep 2021"      (or "4 Feb 2025": the day may have one digit)
#   #define LAMMPS_UPDATE "Update 2"          (stable releases only; may be absent)
# Some builds carry a suffix in the string itself ("4 Feb 2025 - Update 1"); only the
# leading date counts. Month names may be spelled out ("February").
file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _lmp_version_line
  REGEX "^[ \t]*#[ \t]*define[ \t]+LAMMPS_VERSION[ \t]")
file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _lmp_update_line
  REGEX "^[ \t]*#[ \t]*define[ \t]+LAMMPS_UPDATE[ \t]")
string(REGEX MATCH "\"[ \t]*([0-9]+)[ \t]+([A-Za-z]+)[ \t]+([0-9][0-9][0-9][0-9])" _m
  "${_lmp_version_line}")
set(_day "${CMAKE_MATCH_1}")
set(_mon "${CMAKE_MATCH_2}")
set(_year "${CMAKE_MATCH_3}")
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
set(_mi -1)
if(_mon)
  string(SUBSTRING "${_mon}" 0 3 _mon3)
  string(TOLOWER "${_mon3}" _mon3)
  foreach(_i RANGE 11)
    list(GET _months ${_i} _name)
    string(TOLOWER "${_name}" _name)
    if(_name STREQUAL _mon3)
      set(_mi ${_i})
    endif()
  endforeach()
endif()
if(_mi LESS 0 OR NOT _year OR NOT _day OR _day GREATER 31)
  message(FATAL_ERROR "Cannot read the LAMMPS version from ${LAMMPS_SOURCE_DIR}/version.h "
    "(LAMMPS_VERSION line: '${_lmp_version_line}')")
endif()
math(EXPR _mi "${_mi} + 1")
math(EXPR EPICELL_LAMMPS_VERSION "${_year} * 10000 + ${_mi} * 100 + ${_day}")
set(EPICELL_LAMMPS_UPDATE "")
if(_lmp_update_line MATCHES "\"([^\"]*)\"")
  set(EPICELL_LAMMPS_UPDATE "${CMAKE_MATCH_1}")
elseif(_lmp_version_line MATCHES "[0-9][0-9][0-9][0-9][ \t-]+([A-Za-z][^\"]*)\"")
  set(EPICELL_LAMMPS_UPDATE "${CMAKE_MATCH_1}")
endif()

# API features of the host, read from its headers (src/compat/epicell_compat.h falls
# back to release dates when these are not given).
file(STRINGS "${LAMMPS_SOURCE_DIR}/comm.h" _lmp_comm_pair REGEX "forward_comm\\(class Pair \\*")
file(STRINGS "${LAMMPS_SOURCE_DIR}/neighbor.h" _lmp_add_request REGEX "[ \t\*]add_request\\(")
set(EPICELL_HAVE_COMM_OVERLOADS 0)
if(_lmp_comm_pair)
  set(EPICELL_HAVE_COMM_OVERLOADS 1)
endif()
set(EPICELL_HAVE_NEIGH_ADD_REQUEST 0)
if(_lmp_add_request)
  set(EPICELL_HAVE_NEIGH_ADD_REQUEST 1)
endif()
# both came with feature release 24 Mar 2022: say so when a header disagrees
set(_after_20220324 0)
if(EPICELL_LAMMPS_VERSION GREATER_EQUAL 20220324)
  set(_after_20220324 1)
endif()
foreach(_f COMM_OVERLOADS NEIGH_ADD_REQUEST)
  if(NOT EPICELL_HAVE_${_f} EQUAL _after_20220324)
    message(WARNING "LAMMPS ${EPICELL_LAMMPS_VERSION}: its headers give EPICELL_HAVE_${_f}="
      "${EPICELL_HAVE_${_f}}, unlike the 24 Mar 2022 release date; using the headers")
  endif()
endforeach()
if(EPICELL_LAMMPS_UPDATE)
  set(_update " ${EPICELL_LAMMPS_UPDATE}")
else()
  set(_update "")
endif()
message(STATUS "LAMMPS version ${_day} ${_mon} ${_year}${_update} (${EPICELL_LAMMPS_VERSION}), "
  "sizes ${LAMMPS_SIZES}; API: comm overloads ${EPICELL_HAVE_COMM_OVERLOADS}, "
  "neighbor add_request ${EPICELL_HAVE_NEIGH_ADD_REQUEST}")

# lammps_api: the host's headers, sizes and API flags; lammps_headers adds its MPI (or
# LAMMPS's serial STUBS)
add_library(lammps_api INTERFACE)
target_include_directories(lammps_api INTERFACE "${LAMMPS_SOURCE_DIR}")
target_compile_definitions(lammps_api INTERFACE LAMMPS_${LAMMPS_SIZES_UPPER}
  EPICELL_LAMMPS_VERSION=${EPICELL_LAMMPS_VERSION}
  EPICELL_HAVE_COMM_OVERLOADS=${EPICELL_HAVE_COMM_OVERLOADS}
  EPICELL_HAVE_NEIGH_ADD_REQUEST=${EPICELL_HAVE_NEIGH_ADD_REQUEST})
add_library(lammps_headers INTERFACE)
target_link_libraries(lammps_headers INTERFACE lammps_api)
if(LAMMPS_MPI)
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(lammps_headers INTERFACE MPI::MPI_CXX)
else()
  target_include_directories(lammps_headers INTERFACE "${LAMMPS_SOURCE_DIR}/STUBS")
endif()

set(EPICELL_WARNINGS -Wall -Wextra -Wno-unused-parameter)

# Pure geometry and parameter parsing: no LAMMPS dependency, unit-tested alone.
add_library(epicell_core STATIC src/geometry/ring_geometry.cpp src/params/param_file.cpp
  src/params/dump_frame.cpp)
target_include_directories(epicell_core PUBLIC src)
target_compile_options(epicell_core PRIVATE ${EPICELL_WARNINGS})

file(GLOB EPICELL_STYLE_SOURCES CONFIGURE_DEPENDS src/styles/*.cpp src/cells/*.cpp)
add_library(epicell2dplugin MODULE src/plugin/epicell2d_plugin.cpp ${EPICELL_STYLE_SOURCES})
target_include_directories(epicell2dplugin PRIVATE src)
target_link_libraries(epicell2dplugin PRIVATE epicell_core lammps_headers)
target_compile_options(epicell2dplugin PRIVATE ${EPICELL_WARNINGS})
# Calls between the plugin's own functions stay direct and may be inlined (a shared
# object otherwise calls its own exported functions through the PLT, in every bead loop)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fno-semantic-interposition EPICELL_HAVE_NO_SEMANTIC_INTERPOSITION)
if(EPICELL_HAVE_NO_SEMANTIC_INTERPOSITION)
  target_compile_options(epicell2dplugin PRIVATE -fno-semantic-interposition)
endif()

# The /omp styles (src/omp) build on LAMMPS's OPENMP package: its headers, and at load time
# its classes in the LAMMPS library. Off for a LAMMPS built without OPENMP (the plugin would
# not load there); tools/setup builds LAMMPS with it.
set(_omp_default OFF)
if(EXISTS "${LAMMPS_SOURCE_DIR}/OPENMP/thr_omp.h")
  set(_omp_default ON)
endif()
option(EPICELL_OMP "Build the /omp styles (needs LAMMPS with the OPENMP package)" ${_omp_default})
if(EPICELL_OMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  file(GLOB EPICELL_OMP_SOURCES CONFIGURE_DEPENDS src/omp/*.cpp)
  target_sources(epicell2dplugin PRIVATE ${EPICELL_OMP_SOURCES})
  target_include_directories(epicell2dplugin PRIVATE "${LAMMPS_SOURCE_DIR}/OPENMP")
  target_compile_definitions(epicell2dplugin PRIVATE EPICELL_HAVE_OMP=1 LMP_OPENMP)
  target_link_libraries(epicell2dplugin PRIVATE OpenMP::OpenMP_CXX)
endif()
message(STATUS "EpiCell2D /omp styles: ${EPICELL_OMP}")

# The /kk styles (src/kokkos) build on LAMMPS's KOKKOS package: its headers, Kokkos (the
# one the LAMMPS library links; tools/setup builds against Debian's, from Trilinos), and at
# load time the KOKKOS classes in the LAMMPS library. auto (the default): on when that
# library links a Kokkos core library, decided again at every configure, so a build folder
# pointed at another LAMMPS follows it.
set(EPICELL_KOKKOS auto CACHE STRING "Build the /kk styles: ON, OFF or auto (when LAMMPS has KOKKOS)")
set_property(CACHE EPICELL_KOKKOS PROPERTY STRINGS auto ON OFF)
set(EPICELL_HAVE_KOKKOS OFF)
if(EPICELL_KOKKOS STREQUAL "auto")
  find_program(EPICELL_READELF readelf)
  set(_liblammps "${LAMMPS_PREFIX}/lib/liblammps.so")
  if(EPICELL_READELF AND EXISTS "${_liblammps}" AND EXISTS "${LAMMPS_SOURCE_DIR}/KOKKOS/kokkos.h")
    execute_process(COMMAND ${EPICELL_READELF} -d "${_liblammps}" OUTPUT_VARIABLE _lmp_dynamic
      ERROR_QUIET)
    if(_lmp_dynamic MATCHES "kokkoscore")
      set(EPICELL_HAVE_KOKKOS ON)
    endif()
  endif()
elseif(EPICELL_KOKKOS)
  set(EPICELL_HAVE_KOKKOS ON)
endif()
if(EPICELL_HAVE_KOKKOS)
  if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/KOKKOS/kokkos.h")
    message(FATAL_ERROR "EPICELL_KOKKOS: no ${LAMMPS_SOURCE_DIR}/KOKKOS/kokkos.h")
  endif()
  if(EXISTS /usr/include/trilinos/Kokkos_Core.hpp)
    # Debian's Kokkos (Trilinos): its own KokkosConfig.cmake points the target at a folder
    # that does not exist; this defines the target with the real paths
    include(tools/setup/debian-kokkos.cmake)
  else()
    find_package(Kokkos 3.4 REQUIRED CONFIG)
  endif()
  file(GLOB EPICELL_KOKKOS_SOURCES CONFIGURE_DEPENDS src/kokkos/*.cpp)
  target_sources(epicell2dplugin PRIVATE ${EPICELL_KOKKOS_SOURCES})
  target_include_directories(epicell2dplugin PRIVATE "${LAMMPS_SOURCE_DIR}/KOKKOS")
  target_compile_definitions(epicell2dplugin PRIVATE EPICELL_HAVE_KOKKOS=1)
  set_source_files_properties(${EPICELL_KOKKOS_SOURCES} PROPERTIES COMPILE_DEFINITIONS LMP_KOKKOS)
  target_link_libraries(epicell2dplugin PRIVATE Kokkos::kokkos)
endif()
message(STATUS "EpiCell2D /kk styles: ${EPICELL_HAVE_KOKKOS} (EPICELL_KOKKOS ${EPICELL_KOKKOS})")
set_target_properties(epicell2dplugin PROPERTIES PREFIX "" LINK_FLAGS "-rdynamic")

install(TARGETS epicell2dplugin LIBRARY DESTINATION lib/epicell2d)
install(DIRECTORY potentials/ DESTINATION share/epicell2d/potentials)

option(EPICELL_TESTS "Build the tests" ON)
if(EPICELL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
