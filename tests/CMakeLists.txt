# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# Every test runs under CTest: GoogleTest for C++ (in-process LAMMPS like LAMMPS's own
# unittest), pytest for the MPI comparisons (through mpirun) and the Python tools.
find_package(GTest REQUIRED)

find_program(EPICELL_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT EPICELL_PYTHON)
  find_program(EPICELL_PYTHON NAMES python3 REQUIRED)
endif()

add_executable(test_unit unit/test_ring_geometry.cpp unit/test_param_file.cpp unit/test_id_index.cpp
  unit/test_dump_frame.cpp
  unit/test_contact_tally.cpp)
target_link_libraries(test_unit PRIVATE epicell_core lammps_headers GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_unit DISCOVERY_TIMEOUT 30)

# found again when the build folder is pointed at another LAMMPS (find_* cache their result)
foreach(_var LAMMPS_LIBRARY LAMMPS_EXECUTABLE)
  string(FIND "${${_var}}" "${LAMMPS_PREFIX}/" _at)
  if(${_var} AND NOT _at EQUAL 0)
    unset(${_var} CACHE)
  endif()
endforeach()
find_library(LAMMPS_LIBRARY NAMES lammps HINTS "${LAMMPS_PREFIX}/lib" "${LAMMPS_PREFIX}/lib64"
  NO_DEFAULT_PATH)
find_program(LAMMPS_EXECUTABLE NAMES lmp lmp_mpi lmp_serial HINTS "${LAMMPS_PREFIX}/bin"
  NO_DEFAULT_PATH)

if(LAMMPS_LIBRARY)
  file(GLOB LAMMPS_TEST_SOURCES CONFIGURE_DEPENDS lammps/test_*.cpp)
  add_executable(test_lammps lammps/main.cpp lammps/lammps_session.cpp ${LAMMPS_TEST_SOURCES})
  target_include_directories(test_lammps PRIVATE lammps)
  target_link_libraries(test_lammps PRIVATE epicell_core lammps_headers "${LAMMPS_LIBRARY}"
    GTest::gtest)
  target_compile_definitions(test_lammps PRIVATE
    EPICELL_PLUGIN="$<TARGET_FILE:epicell2dplugin>"
    EPICELL_POTENTIALS="${PROJECT_SOURCE_DIR}/potentials")
  if(EPICELL_OMP)
    target_compile_definitions(test_lammps PRIVATE EPICELL_HAVE_OMP=1)
  endif()
  if(EPICELL_HAVE_KOKKOS)
    target_compile_definitions(test_lammps PRIVATE EPICELL_HAVE_KOKKOS=1)
  endif()
  add_dependencies(test_lammps epicell2dplugin)
  gtest_discover_tests(test_lammps DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
else()
  message(WARNING "No liblammps found under ${LAMMPS_PREFIX}: in-process LAMMPS tests skipped")
endif()

# pytest, one CTest test per test_*.py file (python.test_cli, mpi.test_mpi_data, ...),
# labelled python or mpi (ctest -L mpi). PYTHONPATH puts this checkout's package root
# first: the tests run tools/epicell2d, never an installed copy (README.md, "The Python tools").
set(_pytest_env "PYTHONPATH=${PROJECT_SOURCE_DIR}/tools" "PYTHONDONTWRITEBYTECODE=1")
if(LAMMPS_EXECUTABLE)
  find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec)
  list(APPEND _pytest_env
    "EPICELL_LMP=${LAMMPS_EXECUTABLE}"
    "EPICELL_PLUGIN=$<TARGET_FILE:epicell2dplugin>"
    "EPICELL_MPIRUN=${MPIEXEC_EXECUTABLE}"
    "EPICELL_POTENTIALS=${PROJECT_SOURCE_DIR}/potentials"
    "EPICELL_KOKKOS=$<BOOL:${EPICELL_HAVE_KOKKOS}>"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    "OMPI_MCA_rmaps_base_oversubscribe=1" "OMPI_MCA_mpi_yield_when_idle=1")
  # seconds per file, 1200 in all as when they were one test: the division tests grow
  # tissues on 1, 2 and 4 ranks, the others run small tissues for a few thousand steps
  set(_mpi_timeout_test_mpi_division 600)
  file(GLOB _mpi_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/mpi/test_*.py")
  foreach(_file IN LISTS _mpi_tests)
    get_filename_component(_name "${_file}" NAME_WE)
    set(_timeout 120)
    if(DEFINED _mpi_timeout_${_name})
      set(_timeout ${_mpi_timeout_${_name}})
    endif()
    add_test(NAME mpi.${_name} COMMAND ${EPICELL_PYTHON} -m pytest -q -p no:cacheprovider "${_file}")
    # one mpi file at a time, as in the one test they were: each runs up to 4 ranks
    set_tests_properties(mpi.${_name} PROPERTIES ENVIRONMENT "${_pytest_env}" TIMEOUT ${_timeout}
      LABELS mpi RESOURCE_LOCK epicell_mpirun)
  endforeach()
endif()

file(GLOB _python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
foreach(_file IN LISTS _python_tests)
  get_filename_component(_name "${_file}" NAME_WE)
  add_test(NAME python.${_name} COMMAND ${EPICELL_PYTHON} -m pytest -q -p no:cacheprovider "${_file}")
  set_tests_properties(python.${_name} PROPERTIES ENVIRONMENT "${_pytest_env}" TIMEOUT 1200
    LABELS python)
endforeach()

# LAMMPS built without MPI (its serial STUBS, LAMMPS_MPI=OFF) is a supported host: the
# styles must compile against STUBS/mpi.h too, whose calls take no const buffers. The
# test compiles them that way (unoptimised, not linked) when this build uses MPI.
if(LAMMPS_MPI)
  add_library(epicell_stubs_check OBJECT EXCLUDE_FROM_ALL
    "${PROJECT_SOURCE_DIR}/src/plugin/epicell2d_plugin.cpp" ${EPICELL_STYLE_SOURCES})
  target_include_directories(epicell_stubs_check PRIVATE "${PROJECT_SOURCE_DIR}/src"
    "${LAMMPS_SOURCE_DIR}/STUBS")
  target_link_libraries(epicell_stubs_check PRIVATE lammps_api)
  target_compile_options(epicell_stubs_check PRIVATE -O0 ${EPICELL_WARNINGS})
  if(EPICELL_OMP)    # the /omp styles too (the /kk ones need Kokkos, built with MPI here)
    target_sources(epicell_stubs_check PRIVATE ${EPICELL_OMP_SOURCES})
    target_include_directories(epicell_stubs_check PRIVATE "${LAMMPS_SOURCE_DIR}/OPENMP")
    target_compile_definitions(epicell_stubs_check PRIVATE EPICELL_HAVE_OMP=1 LMP_OPENMP)
    target_link_libraries(epicell_stubs_check PRIVATE OpenMP::OpenMP_CXX)
  endif()
  add_test(NAME build.stubs_compile
    COMMAND ${CMAKE_COMMAND} --build "${PROJECT_BINARY_DIR}" --target epicell_stubs_check)
endif()
