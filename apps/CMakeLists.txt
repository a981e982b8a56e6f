add_executable(belt_sim belt_sim/main.cpp)
target_link_libraries(belt_sim PRIVATE vbelt::vbelt CLI11::CLI11)
vbelt_project_warnings(belt_sim)
# Put belt_sim at the top of the build tree: build/belt_sim
set_target_properties(belt_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
