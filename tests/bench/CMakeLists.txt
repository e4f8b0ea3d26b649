# The bench's tests (label bench) and the mesh throughput harness.
#
# bench_mesh: Lucent's Scene::intersect against a bare Embree rtcIntersect1
# loop on the same mesh and rays (reference/bench/bench.py --suite mesh runs
# it at 1M triangles). It includes Embree itself: it is the bare program.
add_executable(bench_mesh bench_mesh.cpp)
target_link_libraries(bench_mesh PRIVATE lucent_render embree TBB::tbb)
target_include_directories(bench_mesh PRIVATE ${PROJECT_SOURCE_DIR})

# `lucent bench --quick` on one small scene, its files checked; skips (77)
# without povray.
add_test(NAME bench.quick
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/reference/bench/check_bench.py
                 $<TARGET_FILE:lucent> ${CMAKE_BINARY_DIR}/bench/quick quadric_shapes)
set_tests_properties(bench.quick PROPERTIES LABELS bench SKIP_RETURN_CODE 77 TIMEOUT 60)

# The harness on a small mesh: both rates positive, the hit counts equal (no
# speed assertion).
add_test(NAME bench.mesh
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/reference/bench/check_bench_mesh.py
                 $<TARGET_FILE:bench_mesh> ${CMAKE_BINARY_DIR}/bench/mesh)
set_tests_properties(bench.mesh PROPERTIES LABELS bench TIMEOUT 60)

# The figures (Pareto front, speed ratios, auto) on made-up rows; no renders.
add_test(NAME bench.analysis
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/reference/bench/check_bench_analysis.py)
set_tests_properties(bench.analysis PROPERTIES LABELS bench TIMEOUT 60)

# `lucent bench --suite gltf --quick`: the path tracer's spp sweep on one
# reference/cycles scene; skips (77) when the scenes are absent.
add_test(NAME bench.gltf_quick
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/reference/bench/check_bench.py
                 $<TARGET_FILE:lucent> ${CMAKE_BINARY_DIR}/bench/gltf_quick --gltf)
set_tests_properties(bench.gltf_quick PROPERTIES LABELS bench SKIP_RETURN_CODE 77 TIMEOUT 60)

# `lucent bench --suite corpus` on two small POV-Ray sample scenes at 160x120:
# corpus.csv's columns, the bench.csv rows, the ratio charts, the slowest list
# with its profile's top entry (or the skip said); skips (77) without povray or
# povray-examples.
add_test(NAME bench.corpus_quick
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/reference/bench/check_bench_corpus.py
                 $<TARGET_FILE:lucent> ${CMAKE_BINARY_DIR}/bench/corpus_quick)
set_tests_properties(bench.corpus_quick PROPERTIES LABELS bench SKIP_RETURN_CODE 77 TIMEOUT 60)
