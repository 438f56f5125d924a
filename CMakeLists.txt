cmake_minimum_required(VERSION 3.18)
project(graspkit VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Grasp planning on triangle meshes: mass properties, plane splitting, wrench-space quality, hands")

set(GRASPKIT_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(GRASPKIT_TOP_LEVEL ON)
endif()
option(GRASPKIT_BUILD_CLI "Build the graspkit command-line tool" ON)
option(GRASPKIT_BUILD_TESTS "Build the GoogleTest suites" ${GRASPKIT_TOP_LEVEL})
option(GRASPKIT_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ${GRASPKIT_TOP_LEVEL})
option(GRASPKIT_BUILD_PYTHON "Build the Python package (pybind11) into <build>/python" ON)
option(GRASPKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASPKIT_WERROR "Treat warnings in graspkit's own code as errors (CI)" OFF)
option(GRASPKIT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; see scripts/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_program(GRASPKIT_CCACHE ccache)
if(GRASPKIT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${GRASPKIT_CCACHE})
endif()

# The warnings of graspkit's own targets (the libraries' headers come in as system headers). -Wshadow: names
# hiding names make one line mean two things (it found a crossing parameter named like its triangle).
set(GRASPKIT_WARNINGS -Wall -Wextra -Wshadow)
if(GRASPKIT_WERROR)
  list(APPEND GRASPKIT_WARNINGS -Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)
find_package(NLopt REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(urdfdom REQUIRED)
find_package(mujoco REQUIRED)  # Debian's libmujoco-dev (2.2.2): the physics test of SPEC §15

# Headers include each other relatively, so the installed tree (include/graspkit/...) and the source tree agree;
# in the build tree <graspkit/...> resolves through links to the source's module folders, exactly as a consumer
# sees it (links to the folders, not to the source root: a build tree inside the source would make a loop).
set(GRASPKIT_BUILD_INCLUDE ${PROJECT_BINARY_DIR}/include)
if(IS_SYMLINK ${GRASPKIT_BUILD_INCLUDE}/graspkit)
  file(REMOVE ${GRASPKIT_BUILD_INCLUDE}/graspkit)  # the single link of earlier builds
endif()
file(MAKE_DIRECTORY ${GRASPKIT_BUILD_INCLUDE}/graspkit)
foreach(entry graspkit.h common geometry io decomposition grasp physics app)
  if(NOT EXISTS ${GRASPKIT_BUILD_INCLUDE}/graspkit/${entry})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${entry} ${GRASPKIT_BUILD_INCLUDE}/graspkit/${entry} SYMBOLIC)
  endif()
endforeach()

if(GRASPKIT_FUZZ)
  # The library instrumented for libFuzzer's coverage and under the sanitizers; the targets add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # libFuzzer's convention: resource limits for inputs that are big by design (a few bytes of URDF can ask for a
  # long link's millions of proxies) shrink, so that a slow input is not mistaken for a hang.
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GRASPKIT_SANITIZE)
  # For every target: library, CLI, tests. GCC leaves float-cast-overflow out of "undefined" (clang, which the
  # fuzz build uses, does not): a NaN or out-of-range double cast to an integer is undefined too.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

set(GRASPKIT_PUBLIC_HEADERS
  graspkit.h
  common/error.h
  common/parallel_for.h
  geometry/triangle_mesh.h
  geometry/primitives.h
  geometry/mass_properties.h
  geometry/mesh_validity.h
  geometry/mesh_repair.h
  geometry/plane_split.h
  geometry/convex_hull_6d.h
  geometry/convex_hull_3d.h
  io/units.h
  decomposition/inertial_decomposition.h
  decomposition/convex_decomposition.h
  grasp/wrench/wrench_space.h
  grasp/wrench/contact_sets.h
  geometry/sphere_tree.h
  geometry/surface_queries.h
  grasp/kinematics/kinematic_tree.h
  grasp/hands/hand_model.h
  grasp/kinematics/hand_collision.h
  grasp/hands/finger_contacts.h
  grasp/planning/reachability.h
  grasp/robots/robot_model.h
  grasp/descriptions/hand_loading.h
  grasp/descriptions/robot_loading.h
  grasp/descriptions/urdf_import.h
  grasp/robots/inverse_kinematics.h
  grasp/robots/robot_reach.h
  grasp/planning/planner_options.h
  grasp/planning/grasp_candidates.h
  grasp/planning/grasp_evaluator.h
  grasp/planning/grasp_planner.h
  grasp/planning/interactive_planner.h
  grasp/planning/robust_quality.h
  physics/physics_scene.h
  physics/grasp_physics.h
  io/scene_writer.h
  io/mesh_reader.h
  io/mesh_writer.h
)
set(GRASPKIT_SOURCES
  common/parallel_for.cpp
  geometry/triangle_mesh.cpp
  geometry/primitives.cpp
  geometry/detail/cgal_kernel.cpp
  geometry/detail/mesh_topology.cpp
  geometry/mass_properties.cpp
  geometry/mesh_validity.cpp
  geometry/self_intersections.cpp
  geometry/self_union.cpp
  geometry/mesh_repair.cpp
  geometry/plane_split.cpp
  geometry/detail/cut_cap.cpp
  geometry/convex_hull_6d.cpp
  geometry/convex_hull_3d.cpp
  geometry/detail/hyperplane_6d.cpp
  io/units.cpp
  decomposition/inertial_decomposition.cpp
  decomposition/convex_decomposition.cpp
  grasp/wrench/wrench_space.cpp
  grasp/wrench/contact_sets.cpp
  geometry/sphere_tree.cpp
  geometry/surface_queries.cpp
  geometry/detail/triangle_bvh.cpp
  grasp/kinematics/kinematic_tree.cpp
  grasp/descriptions/detail/description_json.cpp
  grasp/hands/hand_model.cpp
  grasp/kinematics/hand_collision.cpp
  grasp/hands/finger_contacts.cpp
  grasp/robots/robot_model.cpp
  grasp/descriptions/hand_loading.cpp
  grasp/descriptions/robot_loading.cpp
  grasp/descriptions/urdf_import.cpp
  grasp/robots/inverse_kinematics.cpp
  grasp/robots/detail/ur_kinematics.cpp
  grasp/robots/robot_reach.cpp
  grasp/planning/grasp_candidates.cpp
  grasp/planning/grasp_evaluator.cpp
  grasp/planning/grasp_planner.cpp
  grasp/planning/interactive_planner.cpp
  grasp/planning/robust_quality.cpp
  physics/physics_scene.cpp
  physics/grasp_physics.cpp
  io/scene_writer.cpp
  io/html_scene.cpp
  io/mesh_reader.cpp
  io/detail/native_readers.cpp
  io/detail/assimp_reader.cpp
  io/mesh_writer.cpp
)

add_library(graspkit ${GRASPKIT_SOURCES})
add_library(graspkit::graspkit ALIAS graspkit)
target_include_directories(graspkit PUBLIC
  $<BUILD_INTERFACE:${GRASPKIT_BUILD_INCLUDE}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(graspkit
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL assimp::assimp NLopt::nlopt nlohmann_json::nlohmann_json Threads::Threads urdfdom::urdfdom_model
          mujoco::mujoco)
include(GNUInstallDirs)
# Shipped hands and robots: found in the source tree when run from the build, in share/graspkit/{hands,robots} when installed.
target_compile_definitions(graspkit PRIVATE
  GRASPKIT_HANDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/grasp/hands"
  GRASPKIT_HANDS_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/graspkit/hands"
  GRASPKIT_ROBOTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/grasp/robots"
  GRASPKIT_ROBOTS_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/graspkit/robots"
  GRASPKIT_VIEWER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/io/viewer"
  GRASPKIT_VIEWER_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/graspkit/viewer")
target_compile_options(graspkit PRIVATE ${GRASPKIT_WARNINGS} -Wno-unused-parameter)
set_target_properties(graspkit PROPERTIES POSITION_INDEPENDENT_CODE ON)


if(GRASPKIT_BUILD_CLI)
  add_subdirectory(app)
  add_subdirectory(cli)
  if(GRASPKIT_BUILD_PYTHON)
    # Debian's interpreter (numpy, pytest, Dask come from its packages), not one that happens to be first on PATH.
    if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
      set(PYTHON_EXECUTABLE /usr/bin/python3)
    endif()
    add_subdirectory(python)
  endif()
endif()
if(GRASPKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASPKIT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(GRASPKIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# --- installation and the CMake package config -----------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS graspkit EXPORT graspkitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(header ${GRASPKIT_PUBLIC_HEADERS})
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspkit/${dir})
endforeach()
install(DIRECTORY grasp/hands/ DESTINATION ${CMAKE_INSTALL_DATADIR}/graspkit/hands
        FILES_MATCHING PATTERN "*.json" PATTERN "*.stl" PATTERN "LICENSE*")
install(DIRECTORY grasp/robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/graspkit/robots
        FILES_MATCHING PATTERN "*.json" PATTERN "*.stl" PATTERN "LICENSE*")
install(FILES io/viewer/graspkit_viewer.js io/viewer/LICENSE-three.txt DESTINATION ${CMAKE_INSTALL_DATADIR}/graspkit/viewer)
install(EXPORT graspkitTargets NAMESPACE graspkit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspkit)
configure_package_config_file(cmake/graspkitConfig.cmake.in ${PROJECT_BINARY_DIR}/graspkitConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspkit)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/graspkitConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/graspkitConfig.cmake ${PROJECT_BINARY_DIR}/graspkitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/graspkit)
