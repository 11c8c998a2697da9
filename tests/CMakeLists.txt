find_package(Catch2 2 REQUIRED)
include(Catch)
file(GLOB CLOGSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT TARGET clogsim_render)  # CLOGSIM_RENDER=OFF
  list(FILTER CLOGSIM_TEST_SOURCES EXCLUDE REGEX "/test_render_[^/]*\\.cpp$")
  list(FILTER CLOGSIM_TEST_SOURCES EXCLUDE REGEX "/test_catalyst_render_[^/]*\\.cpp$")
endif()
if(NOT CLOGSIM_HAVE_CATALYST)  # no ParaView Catalyst: src/catalyst built its stub
  list(FILTER CLOGSIM_TEST_SOURCES EXCLUDE REGEX "/test_catalyst[^/]*\\.cpp$")
endif()
add_executable(clogsim_tests ${CLOGSIM_TEST_SOURCES})
clogsim_layer(clogsim_tests app)  # the tests see every folder
target_link_libraries(clogsim_tests PRIVATE clogsim_study clogsim_vtkio clogsim_parallel Catch2::Catch2 $<TARGET_NAME_IF_EXISTS:clogsim_render>)
target_compile_definitions(clogsim_tests PRIVATE
  CLOGSIM_BINARY="$<TARGET_FILE:clogsim>" CLOGSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CLOGSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(clogsim_tests clogsim)
catch_discover_tests(clogsim_tests)

# ---- HDF5 checkpoints and the ParaView check ----
# test_checkpoint.cpp damages checkpoints with the HDF5 C API.
target_include_directories(clogsim_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(clogsim_tests PRIVATE ${HDF5_C_LIBRARIES})
# ParaView opens a short run's VTK series, continued once by a restart:
# pipelines/paraview/check_run.py under pvpython (installed by .ci/install-deps.sh;
# a missing pvpython is a configure error, not a skipped test).
find_program(CLOGSIM_PVPYTHON pvpython REQUIRED)
set(CLOGSIM_PV_RUN ${CMAKE_CURRENT_BINARY_DIR}/paraview-run)
set(CLOGSIM_PV_ARGS -q --set box.lx=20 --set box.ly=30 --set solvent.body_force=0.001
                    --set output.vtk_interval=50 --set output.checkpoint_interval=60)
add_test(NAME paraview_run_first_half
         COMMAND clogsim run ${CLOGSIM_PV_ARGS} --set run.steps=130 --overwrite -o ${CLOGSIM_PV_RUN})
add_test(NAME paraview_run_restart COMMAND clogsim run -q --restart ${CLOGSIM_PV_RUN} --set run.steps=250)
add_test(NAME paraview_check_run
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CLOGSIM_PVPYTHON}
                 ${CMAKE_SOURCE_DIR}/pipelines/paraview/check_run.py ${CLOGSIM_PV_RUN})
set_tests_properties(paraview_run_first_half PROPERTIES FIXTURES_SETUP "paraview_run;paraview_run_half")
set_tests_properties(paraview_run_restart PROPERTIES FIXTURES_SETUP paraview_run FIXTURES_REQUIRED paraview_run_half)
set_tests_properties(paraview_check_run PROPERTIES FIXTURES_REQUIRED paraview_run)
# A 3-D slot with two spheres: its 3-D field series and its sphere series open in
# ParaView with the documented arrays.
set(CLOGSIM_PV_SLOT_RUN ${CMAKE_CURRENT_BINARY_DIR}/paraview-slot-run)
add_test(NAME paraview_slot_run
         COMMAND clogsim run -q --set box.lx=10 --set box.ly=16 --set box.lz=6 --set solvent.density=10
                 --set flow.mean_velocity=0.1 --set colloids.count=2 --set run.steps=400
                 --set output.vtk_interval=200 --overwrite -o ${CLOGSIM_PV_SLOT_RUN})
add_test(NAME paraview_check_slot_run
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY CLOGSIM_DENSITY=10 CLOGSIM_SPHERES=2 ${CLOGSIM_PVPYTHON}
                 ${CMAKE_SOURCE_DIR}/pipelines/paraview/check_slot_run.py ${CLOGSIM_PV_SLOT_RUN} 10 16 6)
set_tests_properties(paraview_slot_run PROPERTIES FIXTURES_SETUP paraview_slot_run)
set_tests_properties(paraview_check_slot_run PROPERTIES FIXTURES_REQUIRED paraview_slot_run)
# The same with colloids: the colloid and deposit series too, continued by a restart.
set(CLOGSIM_PV_COLLOID_RUN ${CMAKE_CURRENT_BINARY_DIR}/paraview-colloid-run)
set(CLOGSIM_PV_COLLOID_ARGS ${CLOGSIM_PV_ARGS} --set colloids.count=4 --set colloids.insert_gap=0.05)
add_test(NAME paraview_colloid_run_first_half
         COMMAND clogsim run ${CLOGSIM_PV_COLLOID_ARGS} --set run.steps=130 --overwrite -o ${CLOGSIM_PV_COLLOID_RUN})
add_test(NAME paraview_colloid_run_restart
         COMMAND clogsim run -q --restart ${CLOGSIM_PV_COLLOID_RUN} --set run.steps=250)
add_test(NAME paraview_check_colloid_run
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CLOGSIM_PVPYTHON}
                 ${CMAKE_SOURCE_DIR}/pipelines/paraview/check_run.py ${CLOGSIM_PV_COLLOID_RUN})
set_tests_properties(paraview_colloid_run_first_half PROPERTIES FIXTURES_SETUP "paraview_colloid_run;paraview_colloid_run_half")
set_tests_properties(paraview_colloid_run_restart PROPERTIES FIXTURES_SETUP paraview_colloid_run
                     FIXTURES_REQUIRED paraview_colloid_run_half)
set_tests_properties(paraview_check_colloid_run PROPERTIES FIXTURES_REQUIRED paraview_colloid_run)

# ---- MPI (src/parallel) ----
# tests/mpi/decomposition.sh: the same state on 1-4 ranks, a restart on another
# number of ranks, SIGTERM, SIGKILL of a rank, an error on one rank, bad input
# (mpirun --oversubscribe --allow-run-as-root). ParaView then reads the 1-rank
# and the 2-rank run's series and finds the same counts and values.
if(CLOGSIM_HAVE_MPI AND CLOGSIM_MPIEXEC)
  set(CLOGSIM_MPI_WORK ${CMAKE_CURRENT_BINARY_DIR}/mpi-decomposition)
  add_test(NAME mpi_decomposition
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CMAKE_SOURCE_DIR}/tests/mpi/decomposition.sh
                   $<TARGET_FILE:clogsim> ${CLOGSIM_MPIEXEC} ${CLOGSIM_MPI_WORK} ${CLOGSIM_PVPYTHON})
  add_test(NAME mpi_paraview_compare
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CLOGSIM_PVPYTHON}
                   ${CMAKE_SOURCE_DIR}/pipelines/paraview/compare_runs.py ${CLOGSIM_MPI_WORK}/np1/run
                   ${CLOGSIM_MPI_WORK}/np2/run)
  set_tests_properties(mpi_decomposition PROPERTIES FIXTURES_SETUP mpi_runs TIMEOUT 600 RUN_SERIAL TRUE)
  add_test(NAME mpi_paraview_compare_colloids
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CLOGSIM_PVPYTHON}
                   ${CMAKE_SOURCE_DIR}/pipelines/paraview/compare_runs.py ${CLOGSIM_MPI_WORK}/c1/run
                   ${CLOGSIM_MPI_WORK}/c2/run)
  set_tests_properties(mpi_paraview_compare mpi_paraview_compare_colloids PROPERTIES FIXTURES_REQUIRED mpi_runs)
  # tests/mpi/slot3d.sh: the 3-D slot's solvent likewise (1-4 ranks, restart, SIGTERM, bad input).
  add_test(NAME mpi_slot3d
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CMAKE_SOURCE_DIR}/tests/mpi/slot3d.sh
                   $<TARGET_FILE:clogsim> ${CLOGSIM_MPIEXEC} ${CMAKE_CURRENT_BINARY_DIR}/mpi-slot3d ${CLOGSIM_PVPYTHON})
  set_tests_properties(mpi_slot3d PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
else()
  add_test(NAME mpi_skipped COMMAND ${CMAKE_COMMAND} -E echo "built without MPI (CLOGSIM_MPI=OFF or no MPI found)")
  set_tests_properties(mpi_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "built without MPI")
endif()

# ---- ParaView Catalyst in situ ----
# pipelines/catalyst/extracts.py during a colloid run that is stopped and
# continued (the fields channel's average spans the restart), every 50 steps
# with the script's own frequency of 100; pvpython then compares the extracts
# with the run's own series of the same steps. Beside it runs a script as
# ParaView's File > Save Catalyst State writes it for a pipeline on the run's
# fields.pvd (tests/data/catalyst_saved_state.py), unchanged.
# Without ParaView's Catalyst (CLOGSIM_CATALYST=OFF or not found) the Catalyst
# tests are not built; catalyst_skipped says so as a skipped test, and
# catalyst_unavailable checks that --catalyst says why it cannot run.
if(CLOGSIM_HAVE_CATALYST)
  set(CLOGSIM_CATALYST_RUN ${CMAKE_CURRENT_BINARY_DIR}/catalyst-extracts-run)
  set(CLOGSIM_CATALYST_ENV ${CMAKE_COMMAND} -E env --unset=DISPLAY CLOGSIM_EXTRACTS_EVERY=100)
  set(CLOGSIM_CATALYST_ARGS -q --catalyst ${CMAKE_SOURCE_DIR}/pipelines/catalyst/extracts.py
                            --catalyst ${CMAKE_SOURCE_DIR}/tests/data/catalyst_saved_state.py)
  add_test(NAME catalyst_extracts_first_half
           COMMAND ${CLOGSIM_CATALYST_ENV} $<TARGET_FILE:clogsim> run ${CLOGSIM_CATALYST_ARGS}
                   --set box.lx=10 --set box.ly=60 --set colloids.count=16 --set colloids.insert_gap=0.05
                   --set run.seed=3 --set solvent.body_force=0.001 --set output.vtk_interval=50
                   --set output.field_sample_interval=10 --set output.catalyst_interval=50
                   --set run.steps=180 --overwrite -o ${CLOGSIM_CATALYST_RUN})
  add_test(NAME catalyst_extracts_restart
           COMMAND ${CLOGSIM_CATALYST_ENV} $<TARGET_FILE:clogsim> run ${CLOGSIM_CATALYST_ARGS}
                   --restart ${CLOGSIM_CATALYST_RUN} --set run.steps=250)
  add_test(NAME catalyst_extracts_match_series
           COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CLOGSIM_PVPYTHON}
                   ${CMAKE_SOURCE_DIR}/pipelines/catalyst/check_extracts.py ${CLOGSIM_CATALYST_RUN}
                   --steps 100,200 --absent 50,150,250 --need-contour --saved-state)
  set_tests_properties(catalyst_extracts_first_half PROPERTIES FIXTURES_SETUP "catalyst_extracts;catalyst_extracts_half")
  set_tests_properties(catalyst_extracts_restart PROPERTIES FIXTURES_SETUP catalyst_extracts
                       FIXTURES_REQUIRED catalyst_extracts_half)
  set_tests_properties(catalyst_extracts_match_series PROPERTIES FIXTURES_REQUIRED catalyst_extracts)
  # The same script in an MPI run of 2 ranks: Catalyst on rank 0, on the
  # gathered state (MPI_COMM_SELF); the extracts again match the series.
  if(CLOGSIM_HAVE_MPI AND CLOGSIM_MPIEXEC)
    set(CLOGSIM_CATALYST_MPI_RUN ${CMAKE_CURRENT_BINARY_DIR}/catalyst-mpi-run)
    add_test(NAME mpi_catalyst_extracts
             COMMAND ${CLOGSIM_CATALYST_ENV} ${CLOGSIM_MPIEXEC} --allow-run-as-root --oversubscribe -np 2
                     $<TARGET_FILE:clogsim> run -q --catalyst ${CMAKE_SOURCE_DIR}/pipelines/catalyst/extracts.py
                     --set box.lx=10 --set box.ly=60 --set colloids.count=16 --set colloids.insert_gap=0.05
                     --set run.seed=3 --set solvent.body_force=0.001 --set output.vtk_interval=50
                     --set output.field_sample_interval=10 --set output.catalyst_interval=50
                     --set run.steps=180 --overwrite -o ${CLOGSIM_CATALYST_MPI_RUN})
    add_test(NAME mpi_catalyst_extracts_match_series
             COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${CLOGSIM_PVPYTHON}
                     ${CMAKE_SOURCE_DIR}/pipelines/catalyst/check_extracts.py ${CLOGSIM_CATALYST_MPI_RUN}
                     --steps 100 --absent 50,150 --need-contour)
    set_tests_properties(mpi_catalyst_extracts PROPERTIES FIXTURES_SETUP catalyst_mpi TIMEOUT 300 RUN_SERIAL TRUE)
    set_tests_properties(mpi_catalyst_extracts_match_series PROPERTIES FIXTURES_REQUIRED catalyst_mpi)
  endif()
else()
  message(STATUS "tests: the Catalyst tests are skipped (this build has no ParaView Catalyst)")
  add_test(NAME catalyst_skipped
           COMMAND ${CMAKE_COMMAND} -E echo "skipped: this build has no ParaView Catalyst (CLOGSIM_CATALYST=OFF or "
                   "ParaView 5.11's Catalyst libraries not found); install paraview-dev python3-paraview and re-configure")
  set_tests_properties(catalyst_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
  add_test(NAME catalyst_unavailable
           COMMAND clogsim run -q --set run.steps=1 --catalyst ${CMAKE_SOURCE_DIR}/pipelines/catalyst/extracts.py
                   -o ${CMAKE_CURRENT_BINARY_DIR}/catalyst-unavailable-run)
  set_tests_properties(catalyst_unavailable PROPERTIES
                       PASS_REGULAR_EXPRESSION "clogsim: error: --catalyst: this clogsim was built without ParaView Catalyst")
endif()

# ---- clogsim calibrate warns when the discs are too many to stay apart (5 discs of
# diameter 3 in 20 x 40: 4.4 % of the area; 1 disc suggested), and not for one disc ----
set(CLOGSIM_CALIBRATE_ARGS calibrate --set box.lx=20 --set box.ly=40 -n 200 --warmup 0 --lags 20)
add_test(NAME calibrate_warns_when_discs_crowd
         COMMAND clogsim ${CLOGSIM_CALIBRATE_ARGS} --set colloids.area_fraction=0.04
                 -o ${CMAKE_CURRENT_BINARY_DIR}/calibrate-crowded.toml)
set_tests_properties(calibrate_warns_when_discs_crowd PROPERTIES PASS_REGULAR_EXPRESSION
  "warning: the config puts 5 discs in the box \\(4.4 % of its area\\).*a cluster's, too low.*colloids.count=1")
add_test(NAME calibrate_quiet_for_one_disc
         COMMAND clogsim ${CLOGSIM_CALIBRATE_ARGS} --set colloids.count=1
                 -o ${CMAKE_CURRENT_BINARY_DIR}/calibrate-one.toml)
set_tests_properties(calibrate_quiet_for_one_disc PROPERTIES PASS_REGULAR_EXPRESSION "from 1 discs|measured D is"
                     FAIL_REGULAR_EXPRESSION "warning")
# ---- calibrate and measure k0 take a preset whose flow.k0 is "given" without a value
# (the blocking map's presets): calibrate has no flow, measure k0 measures it ----
add_test(NAME calibrate_ignores_the_presets_k0
         COMMAND clogsim calibrate -c ${CMAKE_SOURCE_DIR}/pipelines/blocking/quick.toml -n 20 --warmup 0 --lags 5
                 -o ${CMAKE_CURRENT_BINARY_DIR}/calibrate-given-k0.toml)
set_tests_properties(calibrate_ignores_the_presets_k0 PROPERTIES PASS_REGULAR_EXPRESSION "from 16 discs|measured D is"
                     FAIL_REGULAR_EXPRESSION "k0_value")
add_test(NAME measure_k0_measures_whatever_the_preset_says
         COMMAND clogsim measure k0 -c ${CMAKE_SOURCE_DIR}/pipelines/blocking/quick.toml --set flow.peclet=1
                 --set flow.colloid_diffusion=0.05 --set flow.k0_steps=50)
set_tests_properties(measure_k0_measures_whatever_the_preset_says PROPERTIES PASS_REGULAR_EXPRESSION
                     "k0 = [0-9.e+-]+ \\+- [0-9.e+-]+ a0/t0 \\(reference")
# ---- a blow-up of the colloid MD stops the run with its report, on 1 and 2 threads ----
add_test(NAME colloid_blow_up_report_any_threads
  COMMAND ${CMAKE_COMMAND} -DCLOGSIM=$<TARGET_FILE:clogsim> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/blow-up-report
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_blow_up_report.cmake)
# ---- the blocking map's figure and table (pipelines/blocking/map.py) ----
add_test(NAME blocking_map_figure_and_table
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_SOURCE_DIR}/pipelines/blocking/map.py
          -DRUNS=${CMAKE_SOURCE_DIR}/tests/data/blocking_map/runs.csv -DOUT=${CMAKE_BINARY_DIR}/blocking-map-test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_blocking_map.cmake)
# run.sh keeps finished runs' small files in results/ and reuses them.
add_test(NAME blocking_map_keeps_and_reuses_finished_runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_blocking_results.sh ${CMAKE_SOURCE_DIR}/pipelines/blocking/run.sh)
# compare.py pairs the runs of two maps and sums up how well one predicts the other.
add_test(NAME blocking_map_compare_boxes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_blocking_compare.sh ${CMAKE_SOURCE_DIR}/pipelines/blocking/compare.py)
