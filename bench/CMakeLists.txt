find_package(benchmark REQUIRED)

# Each binary compares graspkit with a baseline run in the same process (the machines are noisy).
function(graspkit_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE graspkit_test_support benchmark::benchmark benchmark::benchmark_main)
endfunction()

if(TARGET graspkit_test_support)
  graspkit_benchmark(bench_mass_properties mass_properties_bench.cpp)
  graspkit_benchmark(bench_mesh_io mesh_io_bench.cpp)
  graspkit_benchmark(bench_split split_bench.cpp)
  target_link_libraries(bench_split PRIVATE CGAL::CGAL)  # the PMP::clip baseline
  graspkit_benchmark(bench_paper_table1 paper_table1_bench.cpp)
  graspkit_benchmark(bench_quality quality_bench.cpp)
  target_link_libraries(bench_quality PRIVATE graspkit_qhull_reference)
  graspkit_benchmark(bench_physics physics_bench.cpp)
  graspkit_benchmark(bench_plan plan_bench.cpp)
  # The workplace's robot descriptions, when the source tree has them beside it (the Franka hand's URDF).
  target_compile_definitions(bench_plan PRIVATE GRASPKIT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endif()
