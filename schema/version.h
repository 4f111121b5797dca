// PairLab's version, written in one place: CMake's project(VERSION) and, at build time, the
// commit the programs were built from (so a stored run says exactly which code trained it).
#pragma once

#include <string>

namespace pairlab {

// "0.1.0", from CMakeLists.txt's project(VERSION).
std::string version();
// The source commit ("3f2a9c1d0b7e", with "-dirty" for uncommitted changes), or "unknown" when
// built outside a git checkout.
std::string source_commit();
// "pairlab 0.1.0 (3f2a9c1d0b7e)": what --version prints and what runs and models store.
std::string code_version();

}  // namespace pairlab
