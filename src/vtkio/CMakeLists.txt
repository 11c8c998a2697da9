# clogsim_vtkio: the VTK time series for ParaView (VTK's XML writers), kept
# out of the simulation libraries so that the physics does not link VTK.
#
# VTK 9.2 from Debian's ParaView 5.11 (paraview-dev), as in render/. Only the
# data-model and XML-writer modules: no OpenGL, so neither X nor OSMesa. Its
# own directory scope, because VTK's imported targets depend on the
# components asked for (render/ asks for more).
set(CLOGSIM_VTK_DIR /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk
    CACHE PATH "Folder with ParaView's vtk-config.cmake")
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML
             PATHS ${CLOGSIM_VTK_DIR} NO_DEFAULT_PATH)
add_library(clogsim_vtkio STATIC VtkColloidWriter.cpp VtkDepositWriter.cpp VtkFieldWriter.cpp VtkMessages.cpp
                              VtkSeries.cpp VtkSlotWriter.cpp VtkSphereWriter.cpp)
clogsim_layer(clogsim_vtkio vtkio)
# Public: the tests read the written files back with VTK's XML readers.
target_link_libraries(clogsim_vtkio PUBLIC clogsim_io VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
