find_package(Catch2 2 REQUIRED)
include(Catch)
file(GLOB CLOGSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT TARGET clogsim_render)  # CLOGSIM_RENDER=OFF
  list(FILTER CLOGSIM_TEST_SOURCES EXCLUDE REGEX "/test_render_[^/]*\\.cpp$")
endif()
add_executable(clogsim_tests ${CLOGSIM_TEST_SOURCES})
clogsim_layer(clogsim_tests app)  # the tests see every folder
target_link_libraries(clogsim_tests PRIVATE clogsim_study clogsim_vtkio Catch2::Catch2 $<TARGET_NAME_IF_EXISTS:clogsim_render>)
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
set_tests_properties(paraview_run_first_half PROPERTIES FIXTURES_SETUP paraview_run)
set_tests_properties(paraview_run_restart PROPERTIES FIXTURES_SETUP paraview_run DEPENDS paraview_run_first_half)
set_tests_properties(paraview_check_run PROPERTIES FIXTURES_REQUIRED paraview_run)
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
set_tests_properties(paraview_colloid_run_first_half PROPERTIES FIXTURES_SETUP paraview_colloid_run)
set_tests_properties(paraview_colloid_run_restart PROPERTIES FIXTURES_SETUP paraview_colloid_run
                     DEPENDS paraview_colloid_run_first_half)
set_tests_properties(paraview_check_colloid_run PROPERTIES FIXTURES_REQUIRED paraview_colloid_run)
