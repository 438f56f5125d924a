find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET GLOBAL hdf5)  # Debian's libhdf5-dev (FindHDF5 needs the C language)

# The application layer: plan, hand-over, batch, export and the reports as functions of typed inputs, answering
# with the JSON of SPEC §7. The command line and the Python package are its two front ends, so both answer with
# the same JSON for the same inputs.
add_library(graspkit_app STATIC
  mesh_report.cpp
  repair.cpp
  grasp_report.cpp
  hand_report.cpp
  physics_report.cpp
  planning_inputs.cpp
  plan.cpp
  handover.cpp
  batch.cpp
  export.cpp
  quality_report.cpp
)
target_link_libraries(graspkit_app PUBLIC graspkit::graspkit nlohmann_json::nlohmann_json PRIVATE PkgConfig::HDF5)
target_compile_options(graspkit_app PRIVATE ${GRASPKIT_WARNINGS})
target_precompile_headers(graspkit_app PRIVATE <nlohmann/json.hpp>)
set_target_properties(graspkit_app PROPERTIES POSITION_INDEPENDENT_CODE ON)
