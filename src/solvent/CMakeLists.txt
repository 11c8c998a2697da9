add_library(clogsim_solvent STATIC CellList.cpp FlowDriving.cpp ReferenceCollision.cpp SrdCollision.cpp SlotCollision.cpp Srd3d.cpp)
clogsim_layer(clogsim_solvent solvent)
target_link_libraries(clogsim_solvent PUBLIC clogsim_geometry)
# The 3-D slot's collision runs in one process (Srd3d.cpp) and on MPI ranks
# (parallel/DistributedSlot.cpp) through the same inline rule
# (SlotCollision.h). With contraction of a * b + c into fused multiply-adds
# left to the compiler, the two copies got different bits depending on what
# else was inlined around them (seen 2026-12-24); without it, the same
# source gives the same bits wherever it is compiled.
set_source_files_properties(SlotCollision.cpp Srd3d.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
