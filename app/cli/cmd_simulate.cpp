// pairlab simulate STUDY: the demo study from simulated performers. On a missing file it
// creates the paper's study (22 simulated participants, the default plan, 636 cells); on a
// study with a plan it fills the pending cells. Takes are simulated on worker threads and
// written by this thread, one transaction per take.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "capture/sim/body.h"
#include "capture/sim/performer.h"
#include "dataset/plan.h"
#include "dataset/study.h"

namespace pairlab::cli {
namespace {

struct SimulateArgs {
  std::string study;
  int takes = 0;  // 0: every pending cell
  std::uint64_t seed = 1;
  int threads = 0;
};

constexpr int kPaperParticipants = 22;

void create_paper_study(const std::string& path, std::uint64_t seed) {
  StudyInfo info;
  info.name = "fist bump (simulated performers)";
  // Built under a temporary name so a failure leaves no half-made study behind.
  const std::filesystem::path partial = path + ".partial";
  std::filesystem::remove(partial);
  try {
    Study study = Study::create(partial, info);
    study.transaction([&] {
      std::vector<Participant> people = sim::simulated_participants(kPaperParticipants, seed);
      std::vector<Id> ids;
      for (const auto& p : people) ids.push_back(study.add_participant(p));
      write_plan(study, ids, PlanRule{});
      study.set_setting("simulator.seed", std::to_string(seed));
    });
  } catch (...) {
    std::filesystem::remove(partial);
    throw;
  }
  std::filesystem::rename(partial, path);
}

void simulate(const SimulateArgs& args) {
  const bool fresh = !std::filesystem::exists(args.study);
  if (fresh) create_paper_study(args.study, args.seed);
  Study study = open_study(args.study);
  // The seed that made a study's bodies stays with the study, so later fills match them.
  std::uint64_t seed = args.seed;
  if (auto stored = study.setting("simulator.seed")) {
    seed = std::stoull(*stored);
  } else {
    study.set_setting("simulator.seed", std::to_string(seed));
  }

  std::map<Id, Participant> people;
  for (const auto& p : study.participants()) people[p.id] = p;
  std::map<Id, Pairing> pairings;
  for (const auto& p : study.pairings()) pairings[p.id] = p;
  std::vector<PlanCell> pending;
  for (const auto& cell : study.plan_cells()) {
    if (cell.status == CellStatus::Pending) pending.push_back(cell);
  }
  if (pending.empty()) {
    throw UsageError(args.study + " has no pending plan cells (see: pairlab plan " + args.study +
                     ")");
  }
  if (args.takes > 0 && static_cast<std::size_t>(args.takes) < pending.size()) {
    pending.resize(args.takes);
  }

  const int threads = args.threads > 0 ? args.threads
                                       : std::max(1u, std::thread::hardware_concurrency());
  const auto started = std::chrono::steady_clock::now();
  std::vector<std::future<sim::SimulatedTake>> inflight;
  std::size_t next = 0, written = 0;
  long long frames = 0;
  auto launch = [&] {
    const PlanCell& cell = pending[next++];
    const Pairing& pairing = pairings.at(cell.pairing_id);
    const Condition condition = study.condition(cell.condition_id);
    const Participant a = people.at(pairing.participant_a);
    const Participant b = people.at(pairing.participant_b);
    inflight.push_back(std::async(std::launch::async, [=] {
      return sim::simulate_cell(a, b, condition.hands, condition.height, cell.repetition, seed);
    }));
  };
  while (next < pending.size() && inflight.size() < static_cast<std::size_t>(threads)) launch();
  while (!inflight.empty()) {
    sim::SimulatedTake simulated = inflight.front().get();
    inflight.erase(inflight.begin());
    const PlanCell& cell = pending[written];
    if (next < pending.size()) launch();

    const Pairing& pairing = pairings.at(cell.pairing_id);
    const Condition condition = study.condition(cell.condition_id);
    Take take;
    take.key = people.at(pairing.participant_a).code + "-" + people.at(pairing.participant_b).code +
               "-" + condition.code() + "-" + std::to_string(cell.repetition);
    take.plan_cell_id = cell.id;
    take.participant_a = pairing.participant_a;
    take.participant_b = pairing.participant_b;
    take.hands = condition.hands;
    take.height = condition.height;
    take.fps = 30.0;
    take.layout = "kinect_v2";
    take.source = TakeSource::Virtual;
    take.source_detail = "performer simulator, take seed " + std::to_string(simulated.seed);
    study.transaction([&] {
      take.id = study.add_take(take, simulated.frames);
      Annotation truth = sim::truth_annotation(simulated);
      truth.take_id = take.id;
      study.add_annotation(truth, /*allow_reserved=*/true);
      study.set_cell_status(cell.id, CellStatus::Recorded);
    });
    frames += static_cast<long long>(simulated.frames.size());
    ++written;
    if (written % 50 == 0 || written == pending.size()) {
      std::cerr << "\rsimulated " << written << "/" << pending.size() << " takes" << std::flush;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cerr << "\n";
  std::cout << "simulated " << written << " takes (" << frames << " frames) into " << args.study
            << " in " << format_fixed(seconds, 1) << " s (seed " << seed << ")\n";
}

void register_simulate(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "simulate",
      "Record simulated performers: creates the paper's study if the file is missing, "
      "else fills the plan's pending cells");
  auto args = std::make_shared<SimulateArgs>();
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_option("--takes", args->takes, "Record at most N takes (default: every pending cell)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", args->seed, "Simulator seed for a new study")->capture_default_str();
  cmd->add_option("--threads", args->threads, "Simulation threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([args] { simulate(*args); });
}

}  // namespace
PAIRLAB_COMMAND(register_simulate);
}  // namespace pairlab::cli
