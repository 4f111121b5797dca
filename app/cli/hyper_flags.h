// The hyper-parameter flags of train, crossval and pretrain, one per field of the schema
// (trainer/method_schema.h): name, range and help come from there, so the command line
// accepts exactly what training does and a new field gets its flag without a change here.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "trainer/method_schema.h"

namespace pairlab::cli {

class HyperFlags {
 public:
  // Adds a flag for every field but those in `left_out` (a command's own flag of that name,
  // e.g. crossval's --augment on|off|both, or one its callback sets itself).
  explicit HyperFlags(CLI::App* cmd, const std::set<std::string>& left_out = {});

  // Writes the flags given into `h`: the shared ones, and those of `method`'s own fields (a
  // crossval over several methods gives --vogt-window to vogt alone), their names into h.given.
  void apply(trainer::HyperParameters& h, const std::string& method) const;
  // refuse_unread for every flag given: one none of `methods` reads is the command line's error.
  void refuse_unused(const std::vector<std::string>& methods) const;
  bool given(const std::string& name) const;

 private:
  struct Flag {
    const trainer::HyperField* field = nullptr;
    CLI::Option* option = nullptr;
    std::int64_t whole = 0;
    double real = 0.0;
    std::string on_off;
  };
  std::vector<std::unique_ptr<Flag>> flags_;
};

// The method `code` of the flag `flag` names; an unknown code is the command line's error (exit
// 2, naming the flag and the codes there are).
trainer::Method method_of_flag(const std::string& code, const std::string& flag = "--method");

// CLI::ValidationError (exit 2, `where` first: "--w-bone", "--grid hidden") when none of the
// method codes `methods` reads `field` (trainer::MethodType::reads, the one rule the form also
// follows), naming the methods that do: its value would change nothing and a user would believe
// it was used.
void refuse_unread(const std::string& where, const trainer::HyperField& field,
                   const std::vector<std::string>& methods);

}  // namespace pairlab::cli
