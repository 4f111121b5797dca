pairlab_library(trainer)
target_link_libraries(trainer PUBLIC pairlab::dataset Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json)
# AVX2/FMA for the trainer alone is not safe with Eigen: objects allocated with one alignment
# convention and freed with another crash (measured: see
# docs/decisions/2026-12-13-trainer-threading-and-build.md). Only a whole-project flag is; that
# belongs in the top-level CMakeLists (the integrator's), so the trainer builds with the defaults.
