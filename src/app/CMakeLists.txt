# The command-line program: one file per command (Command.h).
add_executable(clogsim
  main.cpp Commands.cpp Bench.cpp BenchCommand.cpp CalibrateCommand.cpp CliConfig.cpp CompareCommand.cpp
  DarcyCommand.cpp InspectCommand.cpp KeysCommand.cpp MeasureCommand.cpp MemoryBandwidth.cpp NumberOptions.cpp RunCommand.cpp
  StudyCommand.cpp UnitsCommand.cpp)
clogsim_layer(clogsim app)
# build/clogsim, where the README, the pipelines and the tests expect it.
set_target_properties(clogsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(clogsim PRIVATE clogsim_study clogsim_vtkio clogsim_catalyst clogsim_parallel CLI11::CLI11)
if(CLOGSIM_RENDER)
  # The program links the renderer (plot, movie, render, frames, report); the libraries do not.
  target_sources(clogsim PRIVATE RenderCommand.cpp ReportCommand.cpp)
  target_link_libraries(clogsim PRIVATE clogsim_render)
  target_compile_definitions(clogsim PRIVATE CLOGSIM_HAVE_RENDER)
endif()
