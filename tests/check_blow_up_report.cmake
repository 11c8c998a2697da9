# A colloid MD step far too long for a small disc's solvent repulsion: the run
# must stop with one line naming the particle and what to change, exit 1 (not
# a signal, not a hang: the error is raised inside the step's parallel
# region), and name the same particle on 1 and 2 threads.
set(args run -q --set box.lx=25 --set box.ly=50 --set box.x_boundary=walls --set colloids.area_fraction=0.04
    --set colloids.diameter=1 --set colloids.sigma_cs=0.433333 --set colloids.well_gap=0.033333
    --set colloids.k_repulsive=36 --set colloids.k_attractive=18 --set colloids.cutoff=1.5
    --set colloids.insert_gap=0.166667 --set colloids.md_steps=1 --set run.steps=200 --set flow.mean_velocity=0.3)
foreach(t 1 2)
  file(REMOVE_RECURSE ${OUT}/t${t})
  execute_process(COMMAND ${CLOGSIM} ${args} -t ${t} -o ${OUT}/t${t} RESULT_VARIABLE rc ERROR_VARIABLE err
                  OUTPUT_QUIET TIMEOUT 120)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "${t} thread(s): exit '${rc}', expected 1: ${err}")
  endif()
  string(REGEX MATCH "clogsim: error: numerical blow-up at MD step [0-9]+: solvent particle [0-9]+[^\n]*raise colloids.md_steps"
         line${t} "${err}")
  if(NOT line${t})
    message(FATAL_ERROR "${t} thread(s): no blow-up report in: ${err}")
  endif()
endforeach()
if(NOT line1 STREQUAL line2)
  message(FATAL_ERROR "the reports differ:\n 1 thread:  ${line1}\n 2 threads: ${line2}")
endif()
