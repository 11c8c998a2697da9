# MPI: the world of a run and the decomposed solvent. Built with Debian's
# OpenMPI when CMake finds MPI (CLOGSIM_MPI=AUTO, the default; ON insists,
# OFF builds the one-process program only).
add_library(clogsim_parallel STATIC MpiWorld.cpp SlabDecomposition.cpp DistributedSolvent.cpp DistributedSlot.cpp)
clogsim_layer(clogsim_parallel parallel)
target_link_libraries(clogsim_parallel PUBLIC clogsim_sim PRIVATE OpenMP::OpenMP_CXX)
if(CLOGSIM_HAVE_MPI)
  target_link_libraries(clogsim_parallel PUBLIC MPI::MPI_C)
  # The C API only: OpenMPI's header would pull in its deprecated C++ bindings.
  target_compile_definitions(clogsim_parallel PUBLIC CLOGSIM_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
