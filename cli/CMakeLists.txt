find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(graspkit_cli
  main.cpp
  mesh_report.cpp
  grasp_report.cpp
  inspect_command.cpp
  repair_command.cpp
  split_command.cpp
  quality_command.cpp
  plan_command.cpp
  handover_command.cpp
  hand_command.cpp
  planning_options.cpp
)
set_target_properties(graspkit_cli PROPERTIES OUTPUT_NAME graspkit)
target_link_libraries(graspkit_cli PRIVATE graspkit::graspkit CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(graspkit_cli PRIVATE GRASPKIT_VERSION="${PROJECT_VERSION}")
target_compile_options(graspkit_cli PRIVATE ${GRASPKIT_WARNINGS})
target_precompile_headers(graspkit_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
install(TARGETS graspkit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
