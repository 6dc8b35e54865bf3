# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
# Included into LAMMPS's CMake project (CMAKE_PROJECT_INCLUDE) when tools/setup/setup.sh
# builds the KOKKOS variant against Debian's Kokkos (libtrilinos-kokkos-dev 13.2, Kokkos
# 3.4.01). Debian's KokkosConfig.cmake computes its install prefix one directory too high
# for a multiarch library path and so gives Kokkos::kokkos the include folder
# /usr/lib/include, which does not exist; CMake then refuses to generate. Its target is
# only created when none exists yet, so this defines it first with Debian's real paths:
# the headers in /usr/include/trilinos, the three Kokkos libraries of the package.
if(NOT TARGET Kokkos::kokkos)
  set(_epicell_kokkos_libdir /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
  if(NOT CMAKE_LIBRARY_ARCHITECTURE)
    set(_epicell_kokkos_libdir /usr/lib/x86_64-linux-gnu)
  endif()
  foreach(_lib kokkosalgorithms kokkoscontainers kokkoscore)
    if(NOT EXISTS ${_epicell_kokkos_libdir}/libtrilinos_${_lib}.so)
      message(FATAL_ERROR "debian-kokkos.cmake: ${_epicell_kokkos_libdir}/libtrilinos_${_lib}.so "
                          "not found: install libtrilinos-kokkos-dev")
    endif()
  endforeach()
  add_library(Kokkos::kokkos INTERFACE IMPORTED)
  set_target_properties(Kokkos::kokkos PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES /usr/include/trilinos
    INTERFACE_COMPILE_FEATURES cxx_std_14
    INTERFACE_LINK_LIBRARIES
      "${_epicell_kokkos_libdir}/libtrilinos_kokkosalgorithms.so;${_epicell_kokkos_libdir}/libtrilinos_kokkoscontainers.so;${_epicell_kokkos_libdir}/libtrilinos_kokkoscore.so;${CMAKE_DL_LIBS}")
endif()
