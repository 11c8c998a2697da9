# The study: physical units and the time mapping, laboratory logs and
# matching, study files, Darcy curves, the outcome rule of a run and the
# data and page of a study report. No rendering.
add_library(clogsim_study STATIC
  Darcy.cpp ExperimentLog.cpp Matching.cpp Outcome.cpp PhysicalUnits.cpp ReportPage.cpp StudyFile.cpp
  StudyReport.cpp UnitsReport.cpp)
clogsim_layer(clogsim_study study)
target_link_libraries(clogsim_study PUBLIC clogsim_io PRIVATE tomlplusplus::tomlplusplus)
