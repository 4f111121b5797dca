// NTU RGB+D .skeleton text, imported as one sample file (reader, pair assignment, store).
#include <fstream>
#include <string>

#include "formats/ntu.h"
#include "fuzz/scratch_study.h"
#include "fuzz/targets.h"

namespace pairlab::fuzz {

void ntu_import(const std::uint8_t* data, std::size_t size) {
  const auto folder = scratch_folder("ntu") / "in";
  std::filesystem::create_directories(folder);
  const auto file = folder / "S001C001P001R001A058.skeleton";
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  Study& study = scratch_study("ntu");
  import_and_roll_back(study, [&] { (void)formats::import_ntu(study, file); });
}

}  // namespace pairlab::fuzz
