# clogsim_render: off-screen VTK rendering (frames, movies, image comparison).
#
# Debian packages: paraview-dev, libosmesa6-dev.
# VTK comes from Debian's ParaView 5.11 (VTK 9.2, paraview-dev), not
# libvtk9-dev, which conflicts with python3-paraview. It is X-only; the
# OSMesa workaround in HeadlessGL.cpp makes it render with no X server.
set(CLOGSIM_VTK_DIR /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk
    CACHE PATH "Folder with ParaView's vtk-config.cmake")
# The chart modules make VTK's config look for MPI (ParaView's VTK is built
# with it). OpenMPI's compiler wrapper comes with Debian's lammps; without
# libopenmpi-dev (installed by .ci/install-deps.sh) FindMPI fails outright.
# On a machine with no MPI at all an empty stand-in target is enough.
find_package(MPI QUIET COMPONENTS C)
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(VTK REQUIRED
  COMPONENTS CommonCore CommonDataModel FiltersSources ImagingCore ImagingGeneral IOImage IOXML
             RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
             ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2 IOOggTheora
  PATHS ${CLOGSIM_VTK_DIR} NO_DEFAULT_PATH)
message(STATUS "clogsim_render: VTK ${VTK_VERSION} from ${VTK_DIR}")

# VTK's imported targets name GLEW::GLEW and TIFF::TIFF, which only exist
# when the -dev packages (libglew-dev, libtiff-dev) are installed; paraview-dev
# does not pull them in. We include neither header, and VTK's shared libraries
# already record libGLEW.so.2.2 and libtiff.so.6 as their own dependencies, so
# empty stand-ins are all the link needs. The same holds for MPI::MPI_C,
# named by VTK::mpi, which the chart modules pull in (ParaView's VTK is built
# with MPI; libvtkParallelMPI records libmpi itself).
foreach(_dep GLEW::GLEW TIFF::TIFF MPI::MPI_C)
  if(NOT TARGET ${_dep})
    add_library(${_dep} INTERFACE IMPORTED)
  endif()
endforeach()

# PNG files are read with libpng's simplified API and their chunks checked
# with zlib's crc32 (render/PngFile.cpp): libpng-dev, zlib1g-dev.
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)

find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)

add_library(clogsim_render STATIC
  BaselineCheck.cpp DemoScene.cpp DepositKymograph.cpp DiscSet.cpp FlowView.cpp FrameWriter.cpp HeadlessGL.cpp
  ImageCompare.cpp ImageIO.cpp LabelCanvas.cpp LinePlot.cpp MicrographCompare.cpp MicroscopeView.cpp Montage.cpp
  MovieEncoder.cpp PngFile.cpp RenderBench.cpp RenderCommands.cpp ReportCommands.cpp ReportFigures.cpp
  PerspectiveView.cpp RunFolder.cpp RunPlots.cpp SlotMicroscope.cpp SpeedVolume.cpp SphereShadow.cpp ViewParts.cpp)
clogsim_layer(clogsim_render render)
target_include_directories(clogsim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                          SYSTEM PRIVATE ${OSMESA_INCLUDE_DIR})
# Order matters: libOSMesa must come before the VTK libraries (which bring the
# glvnd GL libraries as dependencies) so that plain gl* calls bind to OSMesa.
target_link_libraries(clogsim_render PUBLIC ${OSMESA_LIBRARY} ${VTK_LIBRARIES} clogsim_study clogsim_vtkio
                                      PRIVATE CLI11::CLI11 PNG::PNG ZLIB::ZLIB)
# Every program linking this exports the GLX answers of HeadlessGL.cpp, so
# that GLEW (a shared library) binds to them rather than to libGLX. GNU ld
# already does so when it sees libGLEW (through VTK's DT_NEEDED) at link
# time; the options make it independent of that.
target_link_options(clogsim_render INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glXGetCurrentDisplay"
  "LINKER:--export-dynamic-symbol=glXQueryVersion"
  "LINKER:--export-dynamic-symbol=glXGetClientString")
# Registers the object-factory overrides (vtkRenderer -> vtkOpenGLRenderer,
# text rendering through FreeType, ...) in the sources that include VTK headers.
vtk_module_autoinit(TARGETS clogsim_render MODULES ${VTK_LIBRARIES})

add_executable(headless_demo headless_demo.cpp)
clogsim_layer(headless_demo render)
target_link_libraries(headless_demo PRIVATE clogsim_render)

# The colloid pair potential as a chart: media/potential.png.
add_executable(potential_plot potential_plot.cpp)
clogsim_layer(potential_plot render)
target_link_libraries(potential_plot PRIVATE clogsim_render)
vtk_module_autoinit(TARGETS potential_plot MODULES ${VTK_LIBRARIES})
