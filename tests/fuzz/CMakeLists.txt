# libFuzzer targets (clang; scripts/fuzz.sh builds them with GRASPKIT_FUZZ=ON and runs each for a while). They
# link a library of just the sources they reach, so that the instrumented build stays a few minutes on 2 cores.
set(fuzzed_sources
  common/parallel_for.cpp
  geometry/triangle_mesh.cpp
  geometry/primitives.cpp
  geometry/mass_properties.cpp
  geometry/plane_split.cpp
  geometry/detail/cut_cap.cpp
  geometry/detail/mesh_topology.cpp
  geometry/convex_hull_6d.cpp
  geometry/detail/hyperplane_6d.cpp
  io/units.cpp
  io/mesh_reader.cpp
  io/detail/native_readers.cpp
  io/detail/assimp_reader.cpp
  grasp/wrench/wrench_space.cpp
  grasp/wrench/contact_sets.cpp
  geometry/sphere_tree.cpp
  grasp/kinematics/kinematic_tree.cpp
  grasp/descriptions/detail/description_json.cpp
  grasp/hands/hand_model.cpp
  grasp/robots/robot_model.cpp
  grasp/descriptions/hand_loading.cpp
  grasp/descriptions/robot_loading.cpp
  grasp/descriptions/urdf_import.cpp
)
list(TRANSFORM fuzzed_sources PREPEND ${PROJECT_SOURCE_DIR}/)
add_library(graspkit_fuzzed STATIC ${fuzzed_sources})
target_include_directories(graspkit_fuzzed PUBLIC ${GRASPKIT_BUILD_INCLUDE})
target_link_libraries(graspkit_fuzzed
  PUBLIC Eigen3::Eigen CGAL::CGAL assimp::assimp NLopt::nlopt nlohmann_json::nlohmann_json Threads::Threads
         urdfdom::urdfdom_model)
get_target_property(definitions graspkit COMPILE_DEFINITIONS)
target_compile_definitions(graspkit_fuzzed PRIVATE ${definitions})

function(graspkit_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE graspkit_fuzzed)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ${ARGN})
  list(APPEND GRASPKIT_FUZZ_TARGETS ${name})
  set(GRASPKIT_FUZZ_TARGETS ${GRASPKIT_FUZZ_TARGETS} PARENT_SCOPE)
endfunction()

foreach(format obj off ply stl)
  graspkit_fuzz_target(fuzz_${format} fuzz_mesh_reader.cpp GRASPKIT_FUZZ_FORMAT="${format}")
endforeach()
graspkit_fuzz_target(fuzz_file fuzz_file.cpp)
graspkit_fuzz_target(fuzz_hand fuzz_description.cpp GRASPKIT_FUZZ_ROBOT=0)
graspkit_fuzz_target(fuzz_robot fuzz_description.cpp GRASPKIT_FUZZ_ROBOT=1)
graspkit_fuzz_target(fuzz_urdf fuzz_description.cpp GRASPKIT_FUZZ_ROBOT=2)
graspkit_fuzz_target(fuzz_contacts fuzz_contacts.cpp)
graspkit_fuzz_target(fuzz_split fuzz_split.cpp)
add_custom_target(fuzz_targets DEPENDS ${GRASPKIT_FUZZ_TARGETS})
