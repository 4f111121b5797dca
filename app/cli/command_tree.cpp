#include "app/cli/command_tree.h"

#include <sstream>

#include "app/cli/cli_util.h"

namespace pairlab::cli {
namespace {

void collect(CLI::App& app, std::vector<std::string> command, std::vector<CommandOption>& out) {
  for (CLI::Option* option : app.get_options()) out.push_back({command, &app, option});
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    std::vector<std::string> deeper = command;
    // An option group is a nameless sub-command whose options belong to its parent.
    if (!sub->get_name().empty()) deeper.push_back(sub->get_name());
    collect(*sub, deeper, out);
  }
}

}  // namespace

std::vector<CommandOption> all_options(CLI::App& root) {
  std::vector<CommandOption> out;
  collect(root, {}, out);
  return out;
}

bool takes_a_number(const CLI::Option& option) {
  if (option.get_type_size_max() == 0) return false;  // a flag: present or not
  // "INT:INT in 0..10" is the type and then the validators' descriptions; a tuple or a complex
  // value is "[INT,TEXT]".
  std::string type = option.get_type_name();
  type = type.substr(0, type.find(':'));
  for (char& c : type) {
    if (c == '[' || c == ']' || c == ',') c = ' ';
  }
  std::istringstream words(type);
  for (std::string word; words >> word;) {
    if (word == "INT" || word == "UINT" || word == "FLOAT" || word == "NUMBER" || word == "ENUM" ||
        word == "COMPLEX" || word == "CHAR") {
      return true;
    }
  }
  return false;
}

CLI::Validator* number_rule(CLI::Option& option) {
  for (const char* name : {kWholeNumberRule, kRealNumberRule}) {
    try {
      return option.get_validator(name);
    } catch (const CLI::OptionNotFound&) {
    }
  }
  return nullptr;
}

std::string option_word(const CLI::Option& option) {
  if (option.get_positional()) return option.get_name(true);
  const auto& long_names = option.get_lnames();
  if (!long_names.empty()) return "--" + long_names.front();
  return "-" + option.get_snames().front();
}

}  // namespace pairlab::cli
