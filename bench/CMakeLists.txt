
# The metrics benchmark (issue 6): a plain program timing the hand and object metrics
# at the size of HO-3D v3's evaluation set; see the comment at the top of the file.
add_executable(hoikit_metrics_bench metrics_bench.cc)
target_link_libraries(hoikit_metrics_bench PRIVATE hoikit_metrics)
