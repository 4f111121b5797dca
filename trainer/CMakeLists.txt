pairlab_library(trainer)
# annotate builds the training set (annotate/training_set.h); it never links the trainer.
# OpenSSL for the SHA-256 that names a fine-tuned run's base model file (base_model.h).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(trainer PUBLIC pairlab::dataset pairlab::annotate pairlab::sim Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto)
# AVX2/FMA for the trainer alone is not safe with Eigen: objects allocated with one alignment
# convention and freed with another crash (measured: see
# docs/decisions/2026-12-13-trainer-threading-and-build.md). So the trainer builds with the
# defaults, and its hot loops have AVX2 and AVX-512 variants in functions with a target
# attribute and no Eigen, chosen at run time (trainer/kernels.h,
# docs/decisions/2026-12-13-trainer-kernels.md).
