cmake_minimum_required(VERSION 3.20)
project(clogsim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulator is useless unoptimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CLOGSIM_NATIVE "Optimise for the building machine (-march=native)" ON)
option(CLOGSIM_WERROR "Treat warnings as errors" OFF)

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
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

# The code revision is stamped into every output file. It is read at build
# time (not configure time) so it follows new commits without a re-configure.
add_custom_target(clogsim_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/clogsim_revision.h
          -P ${CMAKE_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/clogsim_revision.h
  COMMENT "Stamping the git revision")

# ---- core library: physics + I/O, no rendering --------------------------------
file(GLOB_RECURSE CLOGSIM_CORE_SOURCES CONFIGURE_DEPENDS
  src/core/*.cpp src/solvent/*.cpp src/colloids/*.cpp src/sim/*.cpp src/io/*.cpp)
add_library(clogsim_core STATIC ${CLOGSIM_CORE_SOURCES})
add_dependencies(clogsim_core clogsim_revision)
target_include_directories(clogsim_core PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_include_directories(clogsim_core SYSTEM PUBLIC ${RANDOM123_INCLUDE_DIR})
target_link_libraries(clogsim_core PUBLIC OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus Eigen3::Eigen)
target_compile_definitions(clogsim_core PUBLIC CLOGSIM_VERSION="${PROJECT_VERSION}")

# ---- the study: physical units, experiment logs, matching (no rendering) -------
file(GLOB CLOGSIM_STUDY_SOURCES CONFIGURE_DEPENDS src/study/*.cpp)
add_library(clogsim_study STATIC ${CLOGSIM_STUDY_SOURCES})
target_link_libraries(clogsim_study PUBLIC clogsim_core)

# ---- HDF5 checkpoints (C API; Debian libhdf5-dev, serial) ------------------------
enable_language(C)  # FindHDF5 compiles a C probe
find_package(HDF5 REQUIRED COMPONENTS C)
target_include_directories(clogsim_core SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(clogsim_core PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(clogsim_core PRIVATE ${HDF5_DEFINITIONS})

# ---- VTK output for ParaView (src/vtkio; kept out of clogsim_core) --------------
add_subdirectory(src/vtkio)

# ---- the command-line program -------------------------------------------------
file(GLOB CLOGSIM_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(clogsim ${CLOGSIM_APP_SOURCES})
target_link_libraries(clogsim PRIVATE clogsim_core clogsim_study clogsim_vtkio CLI11::CLI11)

# ---- off-screen rendering (VTK; kept out of clogsim_core) -----------------------
option(CLOGSIM_RENDER "Build the headless VTK renderer in render/" ON)
if(CLOGSIM_RENDER)
  add_subdirectory(render)
  # The program links the renderer (plot, movie, bench render); the core does not.
  target_link_libraries(clogsim PRIVATE clogsim_render)
  target_compile_definitions(clogsim PRIVATE CLOGSIM_HAVE_RENDER)
endif()

# ---- tests ---------------------------------------------------------------------
option(CLOGSIM_TESTS "Build the tests" ON)
if(CLOGSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
