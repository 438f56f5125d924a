find_package(GTest REQUIRED)
include(GoogleTest)

# Generators of meshes with known answers and paths to the test data, shared by every suite and the benchmarks.
add_library(graspkit_test_support STATIC support/mesh_generators.cpp support/test_paths.cpp)
target_link_libraries(graspkit_test_support PUBLIC graspkit::graspkit)
target_include_directories(graspkit_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(graspkit_test_support PUBLIC GRASPKIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# One binary per module: each links once, and CTest lists every test case on its own.
function(graspkit_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE graspkit_test_support GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${GRASPKIT_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

graspkit_test_suite(io_tests io/mesh_reader_test.cpp io/mesh_writer_test.cpp io/units_test.cpp
  io/scene_writer_test.cpp io/html_scene_test.cpp)
target_link_libraries(io_tests PRIVATE nlohmann_json::nlohmann_json)  # the page's data, read back
graspkit_test_suite(geometry_tests
  geometry/triangle_mesh_test.cpp
  geometry/primitives_test.cpp
  geometry/mass_properties_test.cpp
  geometry/mesh_validity_test.cpp
  geometry/self_intersections_test.cpp
  geometry/mesh_repair_test.cpp
  geometry/self_union_test.cpp
  geometry/plane_split_test.cpp
  geometry/surface_queries_test.cpp
  geometry/sphere_tree_test.cpp
  geometry/convex_hull_3d_test.cpp)
graspkit_test_suite(decomposition_tests decomposition/inertial_decomposition_test.cpp
  decomposition/convex_decomposition_test.cpp)
graspkit_test_suite(physics_tests physics/physics_scene_test.cpp physics/grasp_physics_test.cpp)
target_link_libraries(physics_tests PRIVATE mujoco::mujoco)  # the scene test compiles scenes itself

# qhull is the test oracle of the wrench space (what GraspIt, Simox, OpenRAVE and Dex-Net use); not a dependency.
find_library(GRASPKIT_QHULL_R qhull_r REQUIRED)
add_library(graspkit_qhull_reference STATIC support/qhull_reference.cpp)
target_link_libraries(graspkit_qhull_reference PUBLIC graspkit::graspkit ${GRASPKIT_QHULL_R})
target_include_directories(graspkit_qhull_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
graspkit_test_suite(grasp_tests
  geometry/convex_hull_6d_test.cpp
  grasp/wrench/wrench_space_test.cpp
  grasp/wrench/contact_sets_test.cpp
  grasp/kinematics/kinematic_tree_test.cpp
  grasp/kinematics/hand_collision_test.cpp
  grasp/hands/hand_model_test.cpp
  grasp/hands/finger_contacts_test.cpp
  grasp/robots/robot_model_test.cpp
  grasp/robots/inverse_kinematics_test.cpp
  grasp/robots/robot_reach_test.cpp
  grasp/descriptions/hand_loading_test.cpp
  grasp/descriptions/robot_loading_test.cpp
  grasp/descriptions/urdf_import_test.cpp
  grasp/planning/grasp_candidates_test.cpp
  grasp/planning/grasp_evaluator_test.cpp
  grasp/planning/grasp_planner_test.cpp
  grasp/planning/interactive_planner_test.cpp
  grasp/planning/robust_quality_test.cpp
  common/parallel_for_test.cpp)
target_link_libraries(grasp_tests PRIVATE graspkit_qhull_reference)
if(TARGET graspkit_app)
  # The application layer's functions, called as the command line and Python call them.
  graspkit_test_suite(app_tests app/mesh_report_test.cpp app/planning_inputs_test.cpp app/grasp_report_test.cpp
    app/hand_report_test.cpp app/physics_report_test.cpp app/repair_test.cpp app/plan_test.cpp app/handover_test.cpp
    app/batch_test.cpp app/export_test.cpp app/quality_report_test.cpp)
  target_link_libraries(app_tests PRIVATE graspkit_app PkgConfig::HDF5)
endif()
if(TARGET graspkit_cli)
  graspkit_test_suite(cli_tests cli/cli_test.cpp)
  target_compile_definitions(cli_tests PRIVATE GRASPKIT_CLI="$<TARGET_FILE:graspkit_cli>")
  add_dependencies(cli_tests graspkit_cli)
endif()

# The grasp suite at its CI size (bench/grasp_suite.py): each hand finds force closure on every object that fits.
if(TARGET graspkit_cli AND GRASPKIT_PYTHON)
  add_test(NAME grasp_suite COMMAND ${GRASPKIT_PYTHON} ${PROJECT_SOURCE_DIR}/bench/grasp_suite.py
                                    $<TARGET_FILE:graspkit_cli> --small --require 1.0)
  set_tests_properties(grasp_suite PROPERTIES TIMEOUT 600)
endif()

# The installed package works for a consumer: install into a scratch prefix, build and run the examples against it.
if(NOT GRASPKIT_SANITIZE)
  add_test(NAME package_consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-test -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
                   -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 300)
endif()

# The Python package with pytest (Debian's python3-pytest; Dask and h5py parts skip where those are missing).
if(TARGET _graspkit)
  add_test(NAME python COMMAND ${GRASPKIT_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GRASPKIT_CLI=$<TARGET_FILE:graspkit_cli>;GRASPKIT_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data;GRASPKIT_PYTHON=${GRASPKIT_PYTHON}")
endif()
