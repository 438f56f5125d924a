find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # Debian's libhdf5-dev (FindHDF5 needs the C language)

# The commands as a library: the CLI is main.cpp over it, and the Python package calls the same functions, so both
# answer with the same JSON for the same inputs.
add_library(graspkit_commands STATIC
  mesh_report.cpp
  grasp_report.cpp
  inspect_command.cpp
  repair_command.cpp
  split_command.cpp
  quality_command.cpp
  plan_command.cpp
  handover_command.cpp
  hand_command.cpp
  batch_command.cpp
  export_command.cpp
  planning_options.cpp
  physics_report.cpp
)
target_include_directories(graspkit_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspkit_commands PUBLIC graspkit::graspkit CLI11::CLI11 nlohmann_json::nlohmann_json
                                        PRIVATE PkgConfig::HDF5)
target_compile_options(graspkit_commands PRIVATE ${GRASPKIT_WARNINGS})
target_precompile_headers(graspkit_commands PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
set_target_properties(graspkit_commands PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(graspkit_cli main.cpp)
set_target_properties(graspkit_cli PROPERTIES OUTPUT_NAME graspkit)
target_link_libraries(graspkit_cli PRIVATE graspkit_commands)
target_compile_definitions(graspkit_cli PRIVATE GRASPKIT_VERSION="${PROJECT_VERSION}")
target_compile_options(graspkit_cli PRIVATE ${GRASPKIT_WARNINGS})
install(TARGETS graspkit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
