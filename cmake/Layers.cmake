# The layers of clogsim, lowest first. A folder's code may include headers of
# its own folder and of the folders before it in this list, never of one
# after it: the physics knows nothing of config files, the simulation nothing
# of HDF5 or VTK, the library nothing of the command line.
#   core      Box, errors, files, CSV, counter-based random numbers, threads, units, stop signal, memory
#   geometry  the channel: where the walls are and every rule that follows
#   solvent   SRD particles, cell list, streaming, collision, thermostat, driving
#   colloids  discs, potentials, MD with the near solvent, wall binding
#   deposits  bonds, clusters, deposits, coverage, open width, deposit map
#   sim       config structs, state, integrator, run loop, its own outputs
#   parallel  MPI: the run's ranks, the slab decomposition of the solvent, gathers for output
#   io        config files and key registry, validation, HDF5 checkpoints, restart
#   vtkio     VTK series for ParaView
#   catalyst  ParaView Catalyst in situ: the channels, the hook, the ParaView module
#   study     physical units, experiment logs, matching, study files, Darcy
#   render    off-screen views, plots, movies, image comparison (render/)
#   app       the command line (one file per command)
set(CLOGSIM_LAYERS core geometry solvent colloids deposits sim parallel io vtkio catalyst study render app)

# clogsim_layer(<target> <layer>): compiles <target> against a view of the
# source tree that holds only its own folder and the folders below it
# (symbolic links under build/layers/<layer>/), so an #include of a folder
# above fails to compile. .ci/check-layers names such includes directly.
function(clogsim_layer target layer)
  list(FIND CLOGSIM_LAYERS ${layer} top)
  if(top LESS 0)
    message(FATAL_ERROR "clogsim_layer: unknown layer '${layer}'")
  endif()
  set(view ${CMAKE_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${view})
  foreach(i RANGE ${top})
    list(GET CLOGSIM_LAYERS ${i} below)
    if(IS_DIRECTORY ${CMAKE_SOURCE_DIR}/src/${below} AND NOT EXISTS ${view}/${below})
      file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${below} ${view}/${below} SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(${target} PRIVATE ${view})
endfunction()
