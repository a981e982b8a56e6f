# Benchmark programs: each bench/bench_*.cpp becomes a program that prints figures.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(src ${bench_sources})
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE vbelt::vbelt)
  target_compile_definitions(${name} PRIVATE VBELT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  vbelt_project_warnings(${name})
endforeach()
