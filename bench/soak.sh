#!/usr/bin/env bash
# The integrity soak: the torture test's recording day (1 recorder through the virtual Kinect,
# 3 annotators, 1 reader running info and check, the studio offscreen) for ROUNDS takes of
# TAKE_SECONDS each. Prints the test's summary line: writes acknowledged, lost, integrity, and
# the worst per-take p99 frame arrival-to-commit latency.
# Usage: bench/soak.sh [BUILD_DIR]   (ROUNDS=20 TAKE_SECONDS=30 by default: about 11 minutes)
set -euo pipefail
build=${1:-build}
export PAIRLAB_BUILD_DIR=$(cd "$build" && pwd)
export PAIRLAB_TORTURE_ROUNDS=${ROUNDS:-20}
export PAIRLAB_TORTURE_TAKE_SECONDS=${TAKE_SECONDS:-30}
export QT_QPA_PLATFORM=offscreen
exec "$build/tests/cli/cli_test" \
  --gtest_filter='IntegrityTorture.EveryAcknowledgedWriteSurvives*'
