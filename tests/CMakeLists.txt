# Every test runs under CTest: GoogleTest for C++ (in-process LAMMPS like LAMMPS's own
# unittest), pytest for the MPI comparisons (through mpirun) and the Python tools.
find_package(GTest REQUIRED)

find_program(EPICELL_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT EPICELL_PYTHON)
  find_program(EPICELL_PYTHON NAMES python3 REQUIRED)
endif()

add_executable(test_unit unit/test_ring_geometry.cpp unit/test_param_file.cpp)
target_link_libraries(test_unit PRIVATE epicell_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_unit DISCOVERY_TIMEOUT 30)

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
  add_dependencies(test_lammps epicell2dplugin)
  gtest_discover_tests(test_lammps DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
else()
  message(WARNING "No liblammps found under ${LAMMPS_PREFIX}: in-process LAMMPS tests skipped")
endif()

if(LAMMPS_EXECUTABLE)
  find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec)
  set(_pytest_env
    "EPICELL_LMP=${LAMMPS_EXECUTABLE}"
    "EPICELL_PLUGIN=$<TARGET_FILE:epicell2dplugin>"
    "EPICELL_MPIRUN=${MPIEXEC_EXECUTABLE}"
    "EPICELL_POTENTIALS=${PROJECT_SOURCE_DIR}/potentials"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    "OMPI_MCA_rmaps_base_oversubscribe=1" "OMPI_MCA_mpi_yield_when_idle=1"
    "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME mpi COMMAND ${EPICELL_PYTHON} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/mpi)
  set_tests_properties(mpi PROPERTIES ENVIRONMENT "${_pytest_env}" TIMEOUT 1200)
endif()

add_test(NAME python COMMAND ${EPICELL_PYTHON} -m pytest -q -p no:cacheprovider
  ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python PROPERTIES ENVIRONMENT "${_pytest_env};PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 1200)
