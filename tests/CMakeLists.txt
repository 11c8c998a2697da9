find_package(Catch2 2 REQUIRED)
include(Catch)
file(GLOB CLOGSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT TARGET clogsim_render)  # CLOGSIM_RENDER=OFF
  list(FILTER CLOGSIM_TEST_SOURCES EXCLUDE REGEX "/test_render_[^/]*\\.cpp$")
endif()
add_executable(clogsim_tests ${CLOGSIM_TEST_SOURCES})
target_link_libraries(clogsim_tests PRIVATE clogsim_core Catch2::Catch2 $<TARGET_NAME_IF_EXISTS:clogsim_render>)
target_compile_definitions(clogsim_tests PRIVATE
  CLOGSIM_BINARY="$<TARGET_FILE:clogsim>" CLOGSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CLOGSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(clogsim_tests clogsim)
catch_discover_tests(clogsim_tests)
