// The machine a benchmark ran on, printed beside its figures (these machines are shared and
// differ: a number means little without the CPU it came from). A virtual machine's model name
// can be as bare as "AMD EPYC", so the family, model and the instruction sets the kernels
// choose by are given too.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace pairlab::bench {

inline std::string cpu_field(const std::string& name) {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(name, 0) == 0 && line.find(':') != std::string::npos) {
      const auto at = line.find(':') + 1;
      return line.substr(at + (at < line.size() && line[at] == ' ' ? 1 : 0));
    }
  }
  return {};
}

inline std::string cpu_name() {
  const std::string name = cpu_field("model name");
  std::string text = name.empty() ? std::string("unknown CPU") : name;
  const std::string family = cpu_field("cpu family"), model = cpu_field("model\t");
  if (!family.empty()) text += " (family " + family + " model " + model + ")";
  std::istringstream flags(" " + cpu_field("flags") + " ");
  std::string flag, isa;
  while (flags >> flag) {
    if (flag == "avx2" || flag == "avx512f" || flag == "f16c")
      isa += (isa.empty() ? "" : " ") + flag;
  }
  return text + ", " + (isa.empty() ? std::string("no avx2") : isa);
}

}  // namespace pairlab::bench
