cmake_minimum_required(VERSION 3.20)
project(clogsim VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the simulator is useless unoptimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CLOGSIM_NATIVE "Optimise for the building machine (-march=native)" ON)
# Warnings are errors when asked, or when CLOGSIM_WERROR=1 is in the
# environment at configure time (CI sets it, so a new warning fails CI).
if(DEFINED ENV{CLOGSIM_WERROR} AND "$ENV{CLOGSIM_WERROR}")
  set(werror_default ON)
else()
  set(werror_default OFF)
endif()
option(CLOGSIM_WERROR "Treat warnings as errors" ${werror_default})

add_compile_options(-fno-math-errno -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 false positives inside its own headers: -Wrestrict in std::string
  # (GCC bug 105329) and -Wmaybe-uninitialized in Eigen's AVX-512 kernels.
  add_compile_options(-Wno-restrict -Wno-maybe-uninitialized)
endif()
if(CLOGSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(CLOGSIM_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
# MPI (Debian's OpenMPI): runs over several ranks (src/parallel). AUTO: when found.
set(CLOGSIM_MPI AUTO CACHE STRING "Build with MPI: AUTO, ON or OFF")
set(CLOGSIM_HAVE_MPI OFF)
if(NOT CLOGSIM_MPI STREQUAL "OFF")
  if(CLOGSIM_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS C)
  else()
    find_package(MPI COMPONENTS C)
  endif()
  if(MPI_C_FOUND)
    set(CLOGSIM_HAVE_MPI ON)
    find_program(CLOGSIM_MPIEXEC NAMES mpirun mpiexec)
  endif()
endif()
# HDF5 (checkpoints). An MPI build takes the parallel library (Debian:
# libhdf5-openmpi-dev), whose MPI-IO driver lets every rank write its
# particles into one checkpoint; the one-process build, the serial one
# (libhdf5-dev). Both read every checkpoint.
if(CLOGSIM_HAVE_MPI)
  set(HDF5_PREFER_PARALLEL TRUE)
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
if(CLOGSIM_HAVE_MPI AND NOT HDF5_IS_PARALLEL)
  if(CLOGSIM_MPI STREQUAL "ON")
    message(FATAL_ERROR "CLOGSIM_MPI=ON needs the parallel HDF5 library (Debian: libhdf5-openmpi-dev)")
  endif()
  message(STATUS "clogsim: MPI found but not the parallel HDF5 (libhdf5-openmpi-dev): building without MPI")
  set(CLOGSIM_HAVE_MPI OFF)
endif()
message(STATUS "clogsim: MPI ${CLOGSIM_HAVE_MPI}, HDF5 ${HDF5_VERSION} (parallel: ${HDF5_IS_PARALLEL})")
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)  # checkpoint checksums (XXH3)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

# The code revision is stamped into every output file. It is read at build
# time (not configure time) so it follows new commits without a re-configure.
add_custom_target(clogsim_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/clogsim_revision.h
          -P ${CMAKE_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/clogsim_revision.h
  COMMENT "Stamping the git revision")

# ---- the libraries, one per folder, each linking only the ones below it ------
include(cmake/Layers.cmake)
foreach(layer core geometry solvent colloids deposits sim parallel io vtkio study)
  add_subdirectory(src/${layer})
endforeach()

# ---- off-screen rendering (VTK; kept out of the simulation) --------------------
option(CLOGSIM_RENDER "Build the headless VTK renderer in render/" ON)
if(CLOGSIM_RENDER)
  add_subdirectory(render)
endif()

# ---- ParaView Catalyst in situ (src/catalyst; CLOGSIM_CATALYST AUTO/ON/OFF) ------
# After the renderer: libOSMesa must stay ahead of ParaView's GL libraries on the link line.
add_subdirectory(src/catalyst)

# ---- the command-line program --------------------------------------------------
add_subdirectory(src/app)

# ---- tests ---------------------------------------------------------------------
option(CLOGSIM_TESTS "Build the tests" ON)
if(CLOGSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
