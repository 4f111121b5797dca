// An ELAN .eaf document, imported against a study with take T1 (XML, tiers, times to frames,
// annotation rules, store).
#include <fstream>
#include <string>

#include "formats/eaf.h"
#include "fuzz/scratch_study.h"
#include "fuzz/targets.h"

namespace pairlab::fuzz {

void eaf_import(const std::uint8_t* data, std::size_t size) {
  const auto file = scratch_folder("eaf") / "T1.eaf";
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  Study& study = scratch_study("eaf");
  import_and_roll_back(study, [&] { (void)formats::import_eaf(study, file); });
}

}  // namespace pairlab::fuzz
