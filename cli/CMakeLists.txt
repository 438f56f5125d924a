find_package(CLI11 REQUIRED)

# The command line: one file per subcommand binding its options to the application layer's inputs (app/).
add_executable(graspkit_cli
  main.cpp
  options.cpp
  inspect_command.cpp
  repair_command.cpp
  split_command.cpp
  quality_command.cpp
  plan_command.cpp
  handover_command.cpp
  hand_command.cpp
  batch_command.cpp
  export_command.cpp
)
set_target_properties(graspkit_cli PROPERTIES OUTPUT_NAME graspkit)
target_link_libraries(graspkit_cli PRIVATE graspkit_app CLI11::CLI11)
target_compile_definitions(graspkit_cli PRIVATE GRASPKIT_VERSION="${PROJECT_VERSION}")
target_compile_options(graspkit_cli PRIVATE ${GRASPKIT_WARNINGS})
target_precompile_headers(graspkit_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
install(TARGETS graspkit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
