add_library(clogsim_sim STATIC
  CleanReference.cpp ColloidVacf.cpp Config.cpp FieldAverager.cpp Integrator.cpp Observables.cpp ProfileHook.cpp
  MemoryEstimate.cpp Progress.cpp SettleDetector.cpp Simulation.cpp SolventSums.cpp SlotRun.cpp SlotSystem.cpp State.cpp TimeSeriesHook.cpp)
clogsim_layer(clogsim_sim sim)
target_link_libraries(clogsim_sim PUBLIC clogsim_deposits PRIVATE Eigen3::Eigen)
