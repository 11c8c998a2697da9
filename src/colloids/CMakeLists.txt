add_library(clogsim_colloids STATIC
  ColloidDynamics.cpp ColloidInsertion.cpp ColloidParams.cpp DoubleYukawa.cpp NearSolvent.cpp PairForces.cpp
  ReachList.cpp SolventSubcycling.cpp SphereDynamics.cpp SphereForces.cpp SphereReach.cpp SphereInsertion.cpp)
clogsim_layer(clogsim_colloids colloids)
target_link_libraries(clogsim_colloids PUBLIC clogsim_solvent)
