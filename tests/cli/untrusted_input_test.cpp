// The real `pairlab` program fed what a skeptical tester feeds it: crafted model files, FIFOs
// and devices, out-of-range flags, unknown commands, unsafe names. Each is refused on one line
// starting `pairlab: `, with exit code 1 (input refused) or 2 (command line wrong), and the
// study file is byte for byte what it was.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>

#include "dataset/study.h"
#include "tests/cli/run_pairlab.h"
#include "tests/support/crafted_model.h"
#include "tests/support/simulated_study.h"

namespace pairlab {
namespace {

using test_support::ModelParts;
using testing::file_bytes;
using testing::ScratchDir;

// Through `timeout`, so a command that would wait forever (on a FIFO) fails instead of hanging
// the suite; 124 is timeout's exit code.
testing::Run run(const std::string& arguments) {
  const std::string command =
      "timeout 60 " + test_support::pairlab_program().string() + " " + arguments + " 2>&1";
  testing::Run r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// One line, `pairlab: ` first, naming `words`, with `code`.
void expect_refused(const testing::Run& r, int code, const std::string& words) {
  EXPECT_EQ(r.exit_code, code) << r.output;
  EXPECT_EQ(r.output.rfind("pairlab: ", 0), 0u) << r.output;
  ASSERT_FALSE(r.output.empty());
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
  EXPECT_NE(r.output.find(words), std::string::npos) << "missing '" << words << "' in " << r.output;
}

// A study with a split and one trained run per method asked for; models exported to files.
struct TrainedStudy {
  explicit TrainedStudy(const std::string& name) : dir(name) {
    Study s = Study::create(study, StudyInfo{});
    test_support::add_simulated_takes(s, 8, 3);
  }
  std::string train(const std::string& method) {
    // A small LSTM; vogt's network is its own (its type does not read --hidden, refused).
    const auto r = run("train " + study + " --labels simulator --split main --epochs 1 --batch 4 " +
                       (method == "vogt" ? "" : "--hidden 8") + " --method " + method);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const Study s = Study::open(study);
    const Id run_id = s.runs().back().id;
    const Id model = *s.model_of_run(run_id);
    const std::string file = dir / (method + ".plm");
    const auto e =
        run("model-export " + study + " --model " + std::to_string(model) + " --out " + file);
    EXPECT_EQ(e.exit_code, 0) << e.output;
    return file;
  }
  ScratchDir dir;
  std::string study = dir / "s.pairlab";
};

std::vector<unsigned char> read_bytes(const std::string& path) {
  const std::string text = file_bytes(path);
  return {text.begin(), text.end()};
}

void write_bytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

TEST(UntrustedModelFile, CraftedModelsAreRefusedByImportAndChangeNothing) {
  TrainedStudy t("pairlab-untrusted-models");
  const std::string vogt = t.train("vogt");
  const std::string proposed = t.train("proposed");
  const Study s = Study::open(t.study);
  const std::string vogt_run = std::to_string(s.runs().front().id);
  const std::string proposed_run = std::to_string(s.runs().back().id);

  struct Case {
    const std::string* from;
    const std::string* run;
    std::function<void(ModelParts&)> edit;
    std::string words;
  };
  const std::vector<Case> cases = {
      {&vogt, &vogt_run,
       [](ModelParts& p) { p.description["vogt_input_basis"] = nlohmann::json::array(); },
       "vogt_input_basis must be [rows, columns]"},
      {&vogt, &vogt_run,
       [](ModelParts& p) {
         p.description["vogt_input_basis"] = {-1, -1};
       },
       "vogt_input_basis [-1, -1]"},
      {&vogt, &vogt_run, [](ModelParts& p) { p.description["hyperparameters"]["vogt_window"] = 0; },
       "vogt_window must be 1..1000"},
      {&proposed, &vogt_run, [](ModelParts& p) { p.description["method"] = "vogt"; },
       "a vogt model cannot use the relative representation"},
  };
  const std::string before = file_bytes(t.study);
  for (const auto& c : cases) {
    const std::string crafted = t.dir / "crafted.plm";
    write_bytes(crafted, test_support::edit_model(read_bytes(*c.from), c.edit));
    const auto r = run("model-import " + t.study + " --run " + *c.run + " " + crafted);
    expect_refused(r, 1, c.words);
    EXPECT_NE(r.output.find("crafted.plm"), std::string::npos) << r.output;
  }
  // A well-formed Vogt model does not belong to a proposed run.
  expect_refused(run("model-import " + t.study + " --run " + proposed_run + " " + vogt), 1,
                 "a vogt model cannot belong to run " + proposed_run + " (method proposed)");
  EXPECT_EQ(file_bytes(t.study), before);
  // The untouched file imports into its own method's run.
  EXPECT_EQ(run("model-import " + t.study + " --run " + vogt_run + " " + vogt).exit_code, 0);
}

TEST(UntrustedModelFile, DevicesAndFifosAsTheModelAreRefusedWithoutWaiting) {
  TrainedStudy t("pairlab-untrusted-fifo");
  t.train("vogt");
  const std::string before = file_bytes(t.study);
  expect_refused(run("model-import " + t.study + " --run 1 /dev/zero"), 1,
                 "/dev/zero: not a regular file");
  const std::string fifo = t.dir / "model.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(run("model-import " + t.study + " --run 1 " + fifo), 1,
                 "model.fifo: not a regular file");
  // The FIFO as the study: refused before SQLite would wait for a writer.
  expect_refused(run("generate " + fifo + " --model 1 --take T0"), 1,
                 "model.fifo' is not a regular file");
  EXPECT_EQ(file_bytes(t.study), before);
}

TEST(UntrustedModelFile, GeneratingTwiceAtOnceGivesTwoTakes) {
  TrainedStudy t("pairlab-untrusted-generate");
  t.train("vogt");
  const std::string model = std::to_string(*Study::open(t.study).model_of_run(1));
  // Well within one second of each other: keys must not come from the clock alone.
  for (int k = 0; k < 3; ++k) {
    const auto r = run("generate " + t.study + " --model " + model + " --take T1");
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
  TakeFilter generated;
  generated.source = TakeSource::Generated;
  generated.include_generated = true;
  const auto takes = Study::open(t.study).takes(generated);
  ASSERT_EQ(takes.size(), 3u);
  EXPECT_NE(takes[0].key, takes[1].key);
  EXPECT_NE(takes[1].key, takes[2].key);
}

TEST(UntrustedFlags, EveryOutOfRangeTrainingFlagIsRefusedBeforeAnyRunIsWritten) {
  ScratchDir dir("pairlab-untrusted-train-flags");
  const std::string study = dir / "s.pairlab";
  {
    Study s = Study::create(study, StudyInfo{});
    test_support::add_simulated_takes(s, 8, 3);
  }
  const std::string before = file_bytes(study);
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"--epochs 0", "--epochs"},
      {"--epochs -1", "--epochs"},
      {"--hidden 0", "--hidden"},
      {"--layers 0", "--layers"},
      {"--batch 0", "--batch"},
      {"--lr nan", "'nan' is not a finite number"},
      {"--lr -1", "--lr"},
      {"--lr 1e30", "--lr"},
      {"--w-rel nan", "--w-rel"},
      {"--threads 0", "--threads"},
      {"--patience -1", "--patience"},
      {"--seed -1", "'-1' is not a whole number in 0..4294967295"},
      {"--seed 18446744073709551616", "--seed"},
      {"--seed 010x", "--seed"},
  };
  for (const auto& [flags, words] : refused) {
    expect_refused(run("train " + study + " --split main " + flags), 2, words);
  }
  // Each value is fine alone; together they leave no loss to train on: refused before the study
  // gets a run, not even a failed one.
  expect_refused(run("train " + study + " --split main --w-rel 0 --w-abs 0"), 1,
                 "loss weights must be finite, non-negative and not both 0");
  expect_refused(run("train " + study + " --split main --hyper '{\"seed\": -1}'"), 1,
                 "hyper-parameter 'seed' must be a whole number");
  EXPECT_EQ(file_bytes(study), before);
  EXPECT_TRUE(Study::open(study).runs().empty());
}

TEST(UntrustedFlags, GivenTrainingFlagsAreStoredAsGiven) {
  ScratchDir dir("pairlab-untrusted-train-stored");
  const std::string study = dir / "s.pairlab";
  {
    Study s = Study::create(study, StudyInfo{});
    test_support::add_simulated_takes(s, 8, 3);
  }
  const auto r = run("train " + study +
                     " --labels simulator --split main --method vogt --epochs 1 --seed 0 "
                     "--clip-norm 0 --patience 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto stored = nlohmann::json::parse(Study::open(study).runs().at(0).hyperparameters);
  EXPECT_EQ(stored.at("epochs"), 1);
  EXPECT_EQ(stored.at("seed"), 0);         // 0 is a seed, not "use the default"
  EXPECT_EQ(stored.at("clip_norm"), 0.0);  // 0: no clipping, not the default 1
  EXPECT_EQ(stored.at("patience"), 3);
}

TEST(UntrustedFlags, OtherCommandsRefuseOutOfRangeNumbersAndWriteNothing) {
  ScratchDir dir("pairlab-untrusted-flags");
  const std::string fresh = dir / "never.pairlab";
  expect_refused(run("simulate " + fresh + " --takes 0"), 2, "--takes");
  expect_refused(run("simulate " + fresh + " --takes -1"), 2,
                 "'-1' is not a whole number in 1..1000000");
  expect_refused(run("simulate " + fresh + " --seed 18446744073709551616"), 2, "--seed");
  expect_refused(run("simulate " + fresh + " --seed -1"), 2, "--seed");
  EXPECT_FALSE(std::filesystem::exists(fresh));

  const std::string study = dir / "s.pairlab";
  {
    Study s = Study::create(study, StudyInfo{});
    test_support::add_simulated_takes(s, 2, 3);
  }
  const std::string before = file_bytes(study);
  expect_refused(run("record " + study + " --cell 1 --duration nan"), 2,
                 "'nan' is not a finite number");
  expect_refused(run("clean " + study + " T0 mirror --annotator ana --plane-x 1e308"), 2,
                 "--plane-x");
  expect_refused(run("participants add " + study + " --code P09 --height 1.7 --consent 2026-13-45"),
                 2, "'2026-13-45' is not a calendar date");
  expect_refused(run("participants add " + study + " --code P09 --height 1.7 --consent 2026-02-30"),
                 2, "'2026-02-30' is not a calendar date");
  expect_refused(run("participants add " + study + " --code P09 --height nan"), 2, "--height");
  expect_refused(run("split " + study + " --test-fraction nan"), 2, "--test-fraction");
  EXPECT_EQ(file_bytes(study), before);
  EXPECT_EQ(
      run("participants add " + study + " --code P09 --height 1.7 --consent 2028-02-29").exit_code,
      0);
}

TEST(UntrustedNames, UnsafeParticipantCodesAndAnnotatorNamesAreRefused) {
  ScratchDir dir("pairlab-untrusted-names");
  const std::string study = dir / "s.pairlab";
  {
    Study s = Study::create(study, StudyInfo{});
    test_support::add_simulated_takes(s, 1, 3);
  }
  const std::string before = file_bytes(study);
  for (const char* code :
       {"\"$(printf 'P\\n07')\"", "\"$(printf 'P\\001')\"", "../P07", "'=HYPERLINK(\"x\")'", "-P07",
        ".P07", "'P 07'", "P0123456789012345678901234567890123"}) {
    expect_refused(run("participants add " + study + " --height 1.7 --code=" + std::string(code)),
                   1, "participant code");
  }
  for (const char* name : {"\"$(printf 'ana\\nbob')\"", "'=cmd|x'", "'a/b'"}) {
    expect_refused(
        run("annotate set " + study + " T0 --contact 10 --annotator=" + std::string(name)), 1,
        "annotator name");
  }
  EXPECT_EQ(file_bytes(study), before);
  EXPECT_EQ(run("participants add " + study + " --height 1.7 --code P_07-b.2").exit_code, 0);
}

TEST(ErrorConvention, UnknownCommandsAreNamedAndHelpExplainsTheExitCodes) {
  expect_refused(run("frobnicate"), 2, "unknown command 'frobnicate'");
  expect_refused(run("participants frob x.pairlab"), 2, "unknown command 'frob' of 'participants'");
  expect_refused(run(""), 2, "a command is needed");
  expect_refused(run("generate --model 1"), 2, "generate: ");
  expect_refused(run("info --no-such-flag x"), 2, "--no-such-flag");
  const auto help = run("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("Errors are one line"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("2: the command line is wrong"), std::string::npos) << help.output;
}

}  // namespace
}  // namespace pairlab
