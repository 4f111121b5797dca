# Benchmarks: one *_bench program per file group; run with `make bench`.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE pairlab::dataset pairlab::capture pairlab::annotate
                        pairlab::trainer pairlab::formats pairlab::live cppzmq benchmark::benchmark)
  pairlab_warnings(${name})
endforeach()

# A subscriber of `pairlab live` for robots and engines to start from (docs/live.md).
add_executable(live_subscriber live_subscriber.cpp)
target_link_libraries(live_subscriber PRIVATE pairlab::live cppzmq)
pairlab_warnings(live_subscriber)

# One shared study under a recording day's load, file and server (bench/shared_study_soak.sh).
add_executable(shared_study_soak shared_study_soak.cpp)
target_link_libraries(shared_study_soak PRIVATE pairlab::dataset pairlab::capture)
pairlab_warnings(shared_study_soak)
