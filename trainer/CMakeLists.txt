pairlab_library(trainer)
target_link_libraries(trainer PUBLIC pairlab::dataset Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json)
# The trainer's GEMMs are most of PairLab's compute; AVX2 FMA roughly doubles their speed over
# the SSE2 default (AVX-512 is no faster on this Zen 4 and trips GCC 12 warnings in its headers).
# The flag is PUBLIC so every program linking the trainer instantiates Eigen's kernels the same
# way (the linker keeps one copy of each template), and the alignment is pinned to the default
# SSE value so Eigen objects allocated by the other libraries can be freed here and vice versa.
# Turn off for a binary that must run on another processor (docs/decisions/2026-12-13-trainer-native-build.md).
option(PAIRLAB_TRAINER_NATIVE "Build the trainer and its users with AVX2 and FMA" ON)
if(PAIRLAB_TRAINER_NATIVE)
  target_compile_options(trainer PUBLIC -mavx2 -mfma)
  target_compile_definitions(trainer PUBLIC EIGEN_MAX_ALIGN_BYTES=16)
endif()
