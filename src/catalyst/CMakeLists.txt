# clogsim_catalyst: ParaView Catalyst in situ (`clogsim run --catalyst SCRIPT.py`).
#
# Debian 12 ships Catalyst only inside ParaView 5.11 (paraview-dev,
# python3-paraview: libvtkPVCatalyst, libvtkPVPythonCatalyst; there is no
# Catalyst 2 / Conduit package), so this uses its legacy API: vtkCPProcessor
# and vtkCPPythonPipeline, which also runs paraview.catalyst (version 2) scripts.
#
# CLOGSIM_CATALYST: AUTO (default) builds the adaptor when ParaView's Catalyst
# libraries are found and says so either way; ON requires them; OFF never
# builds it. Without it the library holds only CatalystStub.cpp, so the
# program builds the same and `--catalyst` stops with a message saying why.
set(CLOGSIM_CATALYST AUTO CACHE STRING "ParaView Catalyst in situ: AUTO, ON or OFF")
set_property(CACHE CLOGSIM_CATALYST PROPERTY STRINGS AUTO ON OFF)
set(CLOGSIM_PARAVIEW_DIR /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11
    CACHE PATH "Folder with ParaView's paraview-config.cmake")

set(_catalyst_found FALSE)
if(NOT CLOGSIM_CATALYST STREQUAL "OFF")
  # ParaView's VTK is built with MPI; see render/CMakeLists.txt.
  find_package(MPI QUIET COMPONENTS C)
  find_package(ParaView 5.11 CONFIG QUIET COMPONENTS Catalyst PythonCatalyst
               PATHS ${CLOGSIM_PARAVIEW_DIR} NO_DEFAULT_PATH)
  if(ParaView_FOUND AND TARGET ParaView::Catalyst AND TARGET ParaView::PythonCatalyst AND TARGET Python3::Python)
    set(_catalyst_found TRUE)
  elseif(CLOGSIM_CATALYST STREQUAL "ON")
    message(FATAL_ERROR "CLOGSIM_CATALYST=ON but ParaView 5.11's Catalyst was not found in "
                        "${CLOGSIM_PARAVIEW_DIR} (Debian: paraview-dev python3-paraview)")
  endif()
endif()

if(_catalyst_found)
  message(STATUS "clogsim_catalyst: ParaView ${ParaView_VERSION} Catalyst (legacy API) from ${ParaView_DIR}")
  # ParaView's package config pulls in the module closure of Catalyst, whose
  # imported targets name third-party targets that only exist with their -dev
  # packages (not dependencies of paraview-dev). The shared libraries already
  # record those as their own dependencies, so empty stand-ins are all the
  # link needs (as in render/CMakeLists.txt).
  foreach(_dep Boost::boost Freetype::Freetype GLEW::GLEW LibXml2::LibXml2 NetCDF::NetCDF X11::X11
               hdf5::hdf5 hdf5::hdf5_hl MPI::MPI_C TIFF::TIFF)
    if(NOT TARGET ${_dep})
      add_library(${_dep} INTERFACE IMPORTED)
    endif()
  endforeach()
  # ParaView's side, a module the program loads only for --catalyst
  # (CatalystBackend.h): linking its 300 libraries into clogsim would add a
  # second to the start of every command. Built next to clogsim. It includes
  # only this folder's headers (and core/Errors.h, vtkio/VtkMessages.h's inline
  # verboseRequested) and links no clogsim library.
  add_library(clogsim_catalyst_paraview MODULE CatalystParaView.cpp CatalystGrids.cpp CatalystMessages.cpp)
  clogsim_layer(clogsim_catalyst_paraview catalyst)
  # libvtkPythonInterpreter leaves libpython to the program (pvpython links
  # it): the module names it itself, or loading it fails on Python's symbols.
  target_link_libraries(clogsim_catalyst_paraview PRIVATE
    ParaView::Catalyst ParaView::PythonCatalyst VTK::CommonCore VTK::CommonDataModel VTK::PythonInterpreter
    -Wl,--no-as-needed Python3::Python)
  set_target_properties(clogsim_catalyst_paraview PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  # Under mpirun Catalyst runs on rank 0 alone (the gathered state): it is
  # given MPI_COMM_SELF, or ParaView would wait for the other ranks.
  if(CLOGSIM_HAVE_MPI AND TARGET VTK::ParallelMPI)
    target_link_libraries(clogsim_catalyst_paraview PRIVATE VTK::ParallelMPI MPI::MPI_C)
    target_compile_definitions(clogsim_catalyst_paraview PRIVATE CLOGSIM_CATALYST_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  endif()
  # clogsim's side: the hook and the channels, without ParaView.
  add_library(clogsim_catalyst STATIC CatalystHook.cpp CatalystChannels.cpp)
  target_compile_definitions(clogsim_catalyst
    PUBLIC CLOGSIM_HAVE_CATALYST
    PRIVATE CLOGSIM_CATALYST_MODULE="$<TARGET_FILE_NAME:clogsim_catalyst_paraview>")
  target_link_libraries(clogsim_catalyst PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(clogsim_catalyst clogsim_catalyst_paraview)
else()
  if(CLOGSIM_CATALYST STREQUAL "OFF")
    message(STATUS "clogsim_catalyst: off (CLOGSIM_CATALYST=OFF); clogsim run --catalyst will say so")
  else()
    message(STATUS "clogsim_catalyst: off (ParaView 5.11's Catalyst not found in ${CLOGSIM_PARAVIEW_DIR}); "
                   "clogsim run --catalyst will say so")
  endif()
  add_library(clogsim_catalyst STATIC CatalystStub.cpp)
endif()
clogsim_layer(clogsim_catalyst catalyst)
target_link_libraries(clogsim_catalyst PUBLIC clogsim_io)
set(CLOGSIM_HAVE_CATALYST ${_catalyst_found} PARENT_SCOPE)
