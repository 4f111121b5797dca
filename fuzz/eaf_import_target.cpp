// An ELAN .eaf document, imported against a study with take T1 (XML, tiers, times to frames,
// annotation rules, store).
#include <cstdlib>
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
  import_and_roll_back(study, [&] {
    (void)formats::import_eaf(study, file);
    // Accepted: every frame an annotation names is a frame of the take, whatever time the
    // document gave (dataset/plausibility.h, annotation times).
    const Take take = *study.find_take("T1");
    for (const Annotation& a : study.annotation_history(take.id)) {
      for (const auto& frame : {a.contact_frame, a.trim_start, a.trim_end}) {
        if (frame && (*frame < 0 || *frame >= take.frame_count)) std::abort();
      }
    }
  });
}

}  // namespace pairlab::fuzz
