# The test configurations: `make test-asan` builds everything with ASan + UBSan, `make test-tsan`
# the libraries and their suites with ThreadSanitizer (the two cannot be combined).
if(PAIRLAB_SANITIZE AND PAIRLAB_TSAN)
  message(FATAL_ERROR "PAIRLAB_SANITIZE and PAIRLAB_TSAN cannot be combined")
endif()
if(PAIRLAB_SANITIZE)
  # -O1: ASan's own advice; at -O0 the suite runs several times slower and the CI budget is 60 min.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PAIRLAB_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
