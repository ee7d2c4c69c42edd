# Google Benchmark programs; each benchmark also checks its result.
file(GLOB bench_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${bench_fragments})
  include(${f})
endforeach()
