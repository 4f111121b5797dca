# PairLab: the two commands of the README, and a few more for developers.
#   make demo   install, build, create demo.pairlab end to end and print its summary
#   make test   install, build, run every test
BUILD ?= build
ASAN_BUILD ?= build-asan
TSAN_BUILD ?= build-tsan
FUZZ_BUILD ?= build-fuzz
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# Tests whose subject needs PairLab's tracker at the sensor's rate: not run instrumented.
KEEPS_UP_WITH_30_FPS = SessionDepth[.]EachTakeKeepsItsOwnDepthAndRetracks
CTEST_FLAGS ?=
STUDY ?= demo.pairlab

# make deb   the Debian packages in build-packages/ (scripts/build-debs.sh)
# make test-packages   install them into a fresh Debian 12 root and try them (slow, not in CI)
.PHONY: deb test-packages deps build demo test test-asan test-tsan test-sanitizers fuzz fuzz-ci bench format format-check clean

deps:
	./scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	./scripts/demo.sh $(BUILD) $(STUDY)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600 $(CTEST_FLAGS)

test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DPAIRLAB_SANITIZE=ON \
	  -DPAIRLAB_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j $(JOBS) --timeout 900

# ThreadSanitizer over the suites whose libraries run threads against the study file.
test-tsan: deps
	cmake -S . -B $(TSAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPAIRLAB_TSAN=ON \
	  -DPAIRLAB_BUILD_BENCH=OFF -DPAIRLAB_BUILD_STUDIO=OFF $(CMAKE_FLAGS)
	# The build lists each suite's tests by running it, so the suppressions apply there too.
	TSAN_OPTIONS="suppressions=$(CURDIR)/tests/tsan.supp" cmake --build $(TSAN_BUILD) -j $(JOBS) \
	  --target dataset_test capture_test pairlab
	cd $(TSAN_BUILD) && TSAN_OPTIONS="halt_on_error=1 suppressions=$(CURDIR)/tests/tsan.supp" ctest --output-on-failure -j $(JOBS) \
	  --timeout 900 -L '^(dataset_test|capture_test)$$' -E '$(KEEPS_UP_WITH_30_FPS)' $(CTEST_FLAGS)

# libFuzzer targets (clang, ASan+UBSan, build-fuzz/): every importer, 60 s each; fuzz-ci 30 s.
fuzz: deps
	PAIRLAB_FUZZ_BUILD=$(CURDIR)/$(FUZZ_BUILD) ./scripts/fuzz.sh --seconds 60

fuzz-ci: deps
	PAIRLAB_FUZZ_BUILD=$(CURDIR)/$(FUZZ_BUILD) ./scripts/fuzz.sh --seconds 30

# CI's ASan + UBSan run: the fuzzers' clang build (every library and program instrumented)
# also builds and runs every suite but the studio's, so one build serves both
# (docs/decisions/2026-12-21-sanitizers-in-ci.md). `make test-asan` is the gcc build of all.
test-sanitizers: deps
	PAIRLAB_FUZZ_BUILD=$(CURDIR)/$(FUZZ_BUILD) ./scripts/fuzz.sh --configure-only $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS)
	# The trainer suite's reruns per kernel variant repeat it three times; its KernelVariant
	# tests already run each variant against the generic kernels under the sanitizers. The
	# bad-value table starts `pairlab` about 310 times (minutes under ASan); the cli-flags fuzzer
	# runs the same parser under the sanitizers, and the release suite runs the table. A session's
	# take against its retracked depth assumes PairLab's tracker keeps up with 30 frames/s, as an
	# optimised build does (200 frames/s); instrumented it tracks about 6 a second, so pre-flight
	# (a frame within 0.5 s; 2.5 s instrumented) turns green late and the take has few frames: the release
	# suite runs it, and the other session-depth tests run here.
	cd $(FUZZ_BUILD) && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j $(JOBS) --timeout 900 \
	  -E '^trainer_test[.]kernels_|BadValueOnEveryFlag|$(KEEPS_UP_WITH_30_FPS)' $(CTEST_FLAGS)

bench: build
	./scripts/bench.sh $(BUILD)

SOURCES = find schema dataset sim capture tracker annotate formats trainer live app tests bench fuzz tools python \
  \( -name '*.cpp' -o -name '*.h' \) -not -path '*/corpus/*'

format:
	$(SOURCES) | xargs clang-format -i

# What CI checks: every file already formatted (clang-format names the file and line otherwise).
format-check:
	$(SOURCES) | xargs clang-format --dry-run -Werror


clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(TSAN_BUILD)

# Debian packages (docs/decisions/2026-12-24-debian-packages.md) and their test in a fresh
# Debian 12 root made by debootstrap (minutes; downloads Debian's packages, never in `make test`).
deb: deps
	JOBS=$(JOBS) ./scripts/build-debs.sh

test-packages: deb
	./scripts/test-packages.sh build-packages
