# libFuzzer targets (PAIRLAB_FUZZ=ON, clang): one program, the reader chosen by
# PAIRLAB_FUZZ_TARGET; seed corpora in corpus/<target>/; scripts/fuzz.sh runs them.
add_executable(pairlab_fuzz fuzz_main.cpp model_file_target.cpp frame_blob_target.cpp
                            csv_import_target.cpp ntu_import_target.cpp eaf_import_target.cpp
                            scratch_study.cpp)
target_link_libraries(pairlab_fuzz PRIVATE pairlab::trainer pairlab::formats pairlab::dataset)
target_link_options(pairlab_fuzz PRIVATE -fsanitize=fuzzer)
pairlab_warnings(pairlab_fuzz)
