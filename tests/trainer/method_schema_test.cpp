// The hyper-parameters' one table (trainer/method_schema.h): what a run stores, what a model
// file carries and what training refuses are all read from it, and today's stored runs read the
// same as before it existed.
#include "trainer/method_schema.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "dataset/errors.h"
#include "trainer/method_type.h"
#include "trainer/run_configuration.h"
#include "trainer/sweep.h"

namespace pairlab::trainer {
namespace {

// A value inside the field's range and different from `current`.
double another_value(const HyperField& f, double current) {
  if (f.kind == FieldKind::Flag) return current != 0.0 ? 0.0 : 1.0;
  double v = f.low + (f.high - f.low) * 0.25;
  if (f.kind != FieldKind::Real) v = std::floor(v) + 1.0;
  if (f.kind == FieldKind::Real) v = static_cast<float>(v);  // exact in a float field too
  return v == current ? v + (f.kind == FieldKind::Real ? 0.125 : 1.0) : v;
}

TEST(HyperSchema, ARunStoredByTheCodeBeforeTheSchemaReadsAndWritesTheSameBytes) {
  // The configuration `pairlab train --labels simulator --epochs 3 --hidden 16 --threads 1`
  // stored for a proposed run with the code before the schema (main at fd069d7).
  const std::string stored =
      R"({"aug_bone_scale":0.03,"aug_mirror":0.5,"aug_rotate_deg":20.0,"aug_time_warp":0.15,)"
      R"("aug_translate_m":0.2,"augment":true,"batch":8,"both_directions":false,"clip_norm":1.0,)"
      R"("epoch_clips":96,"epochs":3,"hidden":16,"input_dropout":0.0,"labels":"simulator",)"
      R"("layers":1,"learning_rate":0.003000000026077032,"multi_answer":true,"patience":10,)"
      R"("seed":1,"small_data_takes":120,"threads":1,"validate_by_participant":true,)"
      R"("validation_fraction":0.15,"vogt_hidden":128,"vogt_pca_input":30,"vogt_pca_output":15,)"
      R"("vogt_window":10,"w_abs":1.0,"w_rel":1.0,"weight_decay":0.0})";
  const RunConfiguration c = RunConfiguration::from_json(stored);
  EXPECT_EQ(c.hyper.epochs, 3);
  EXPECT_EQ(c.hyper.hidden, 16);
  EXPECT_EQ(c.hyper.learning_rate, 3e-3f);
  EXPECT_EQ(c.to_json(), stored);
  // The same run configured today: the defaults have not moved but for kept bones and their
  // symmetric lengths (on since 2026-12-24, docs/decisions/2026-12-24-pilot-studies.md) and the
  // small study's contact-timing term at 5 mm (seventh session), stored only where they are set.
  HyperParameters today = default_hyperparameters(method_from_code("proposed"));
  today.epochs = 3;
  today.hidden = 16;
  today.threads = 1;
  EXPECT_TRUE(today.keep_bones);
  EXPECT_TRUE(today.symmetric_bones);
  today.keep_bones = false;
  today.symmetric_bones = false;
  EXPECT_EQ(today.w_contact, 0.3);
  EXPECT_EQ(today.contact_temperature_m, 0.005);
  today.w_contact = 0.0;
  today.contact_temperature_m = HyperParameters{}.contact_temperature_m;
  EXPECT_EQ((RunConfiguration{today, c.labels, c.clips, std::nullopt}.to_json()), stored);
}

TEST(HyperSchema, EveryFieldIsStoredAndReadBack) {
  std::set<std::string> names;
  for (const HyperField& f : hyper_schema()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name << " is in the schema twice";
    EXPECT_FALSE(f.label.empty()) << f.name;
    EXPECT_FALSE(f.help.empty()) << f.name;
    HyperParameters h;
    const double v = another_value(f, f.value(h));
    f.set(h, v);
    const HyperParameters back = HyperParameters::from_json(h.to_json());
    EXPECT_EQ(f.value(back), v) << f.name;
    EXPECT_EQ(back.to_json(), h.to_json()) << f.name;
  }
  // A field stored only when set (w_bone) is written once it is set: one key per field.
  HyperParameters all;
  for (const HyperField& f : hyper_schema()) f.set(all, another_value(f, f.value(all)));
  const auto changed = nlohmann::json::parse(all.to_json());
  EXPECT_EQ(changed.size(), hyper_schema().size());
}

TEST(HyperSchema, AValueOutOfItsRangeIsRefusedNamingTheFieldTheValueAndTheRange) {
  for (const HyperField& f : hyper_schema()) {
    if (f.kind == FieldKind::Flag) continue;
    HyperParameters h;
    check_hyperparameters(h);  // the defaults are in range
    for (const double bad :
         {f.low_open ? f.low : f.low - 1.0, f.high_open ? f.high : f.high + 1.0}) {
      if (f.kind == FieldKind::Seed) continue;  // an unsigned holds no value outside 0..2^32-1
      f.set(h, bad);
      try {
        check_hyperparameters(h);
        ADD_FAILURE() << f.name << " = " << bad << " was accepted";
      } catch (const RefusedInput& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(f.name + " must be " + f.range_text()), std::string::npos) << what;
        EXPECT_NE(what.find("(is "), std::string::npos) << what;
      }
    }
    if (f.kind == FieldKind::Real) {
      HyperParameters n;
      f.set(n, std::nan(""));
      EXPECT_THROW(check_hyperparameters(n), RefusedInput) << f.name;
    }
  }
}

// The fields a user gave travel with the run (a queued run trained later by a worker keeps
// them), as a sorted list written only when there is one: a run without keeps its bytes.
TEST(HyperSchema, TheFieldsAUserGaveAreStoredAndReadBackAndAnUnknownOneIsRefused) {
  HyperParameters h;
  EXPECT_EQ(h.to_json().find("given"), std::string::npos);
  h.given = {"w_contact", "augment"};
  EXPECT_NE(h.to_json().find(R"("given":["augment","w_contact"])"), std::string::npos)
      << h.to_json();
  EXPECT_EQ(HyperParameters::from_json(h.to_json()).given, h.given);
  try {
    (void)HyperParameters::from_json(R"({"given":["augmnet"]})");
    ADD_FAILURE() << "a given name that is no hyper-parameter was read";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("\"augmnet\""), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)HyperParameters::from_json(R"({"given":"augment"})"), std::exception);
}

TEST(HyperSchema, AnUnknownOrMistypedKeyIsRefusedWithItsName) {
  try {
    (void)HyperParameters::from_json(R"({"hiden": 64})");
    ADD_FAILURE();
  } catch (const RefusedInput& e) {
    EXPECT_NE(std::string(e.what()).find("'hiden'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)HyperParameters::from_json(R"({"hidden": 6.5})"), RefusedInput);
  EXPECT_THROW((void)HyperParameters::from_json(R"({"augment": 1})"), RefusedInput);
  EXPECT_THROW((void)HyperParameters::from_json(R"({"seed": -1})"), RefusedInput);
  EXPECT_THROW((void)HyperParameters::from_json(R"({"learning_rate": "fast"})"), RefusedInput);
}

TEST(HyperSchema, EachMethodsOwnFieldsBelongToARegisteredMethod) {
  std::set<std::string> codes;
  for (const MethodType* type : method_table()) codes.insert(type->code());
  for (const HyperField& f : hyper_schema()) {
    if (!f.shared()) {
      EXPECT_TRUE(codes.count(f.owner)) << f.name << " owned by " << f.owner;
    }
  }
  EXPECT_EQ(hyper_field("vogt_window")->owner, "vogt");
  EXPECT_TRUE(hyper_field("hidden")->shared());
}

TEST(HyperSchema, ASweepGridTakesEveryFieldByItsNameAliasOrFlag) {
  // w_bone is stored only when set: the grid once refused it as "not a hyper-parameter".
  const auto grid = parse_grid("w_bone=0,0.5;lr=1e-3;vogt-window=5,10");
  ASSERT_EQ(grid.size(), 3u);
  EXPECT_EQ(grid[0].key, "w_bone");
  EXPECT_EQ(grid[1].key, "learning_rate");
  EXPECT_EQ(grid[2].key, "vogt_window");
  EXPECT_THROW(parse_grid("hiden=5"), UsageError);
}

TEST(HyperSchema, TheConventionalMethodKeepsItsMeasuredDefaults) {
  const HyperParameters vogt = default_hyperparameters(method_from_code("vogt"));
  EXPECT_FALSE(vogt.augment);
  EXPECT_FALSE(vogt.validate_by_participant);
  for (const MethodType* type : method_table()) {
    if (type->code() == "vogt") continue;
    const HyperParameters h = default_hyperparameters(Method(*type));
    EXPECT_TRUE(h.augment) << type->code();
    EXPECT_TRUE(h.validate_by_participant) << type->code();
  }
}

}  // namespace
}  // namespace pairlab::trainer
