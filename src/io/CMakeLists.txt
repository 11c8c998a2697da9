# Config files (toml++), the key registry and validation, HDF5 checkpoints
# (the C API of Debian's libhdf5-dev, or of libhdf5-openmpi-dev in an MPI build, whose
# MPI-IO driver writes the ranks' particles into one file; checksummed with libxxhash), restart.
add_library(clogsim_io STATIC
  Checkpoint.cpp ConfigFile.cpp ConfigKeys.cpp ConfigValidation.cpp PvdIndex.cpp Restart.cpp RunRecord.cpp
  StateDigest.cpp)
clogsim_layer(clogsim_io io)
target_include_directories(clogsim_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(clogsim_io PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(clogsim_io PUBLIC clogsim_sim clogsim_parallel PRIVATE tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES} PkgConfig::XXHASH)
