add_library(clogsim_solvent STATIC CellList.cpp FlowDriving.cpp ReferenceCollision.cpp SrdCollision.cpp SlotCollision.cpp Srd3d.cpp)
clogsim_layer(clogsim_solvent solvent)
target_link_libraries(clogsim_solvent PUBLIC clogsim_geometry)
