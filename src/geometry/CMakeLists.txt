# Header-only: the channel's rules are inlined into the innermost loops.
add_library(clogsim_geometry INTERFACE)
target_link_libraries(clogsim_geometry INTERFACE clogsim_core)
