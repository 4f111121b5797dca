// The default base's cache (trainer/base_cache.h): a base of another PairLab version or recipe
// is another file, and a file that is not the one its name says is not used.
#include "trainer/base_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>

#include "trainer/model_file.h"

namespace pairlab::trainer {
namespace {

TEST(BaseCache, ABaseOfAnotherVersionOrRecipeHasAnotherFileName) {
  const BaseRecipe recipe = default_recipe(method_from_code("proposed"), "kinect_v2",
                                           default_hyperparameters(method_from_code("proposed")));
  EXPECT_EQ(recipe.file_name(),
            default_recipe(method_from_code("proposed"), "kinect_v2",
                           default_hyperparameters(method_from_code("proposed")))
                .file_name());
  EXPECT_EQ(recipe.file_name().rfind("proposed-kinect_v2-", 0), 0u) << recipe.file_name();
  BaseRecipe other = recipe;
  other.pairlab_version = "0.0.9";
  EXPECT_NE(other.file_name(), recipe.file_name());
  other = recipe;
  other.takes += 1;
  EXPECT_NE(other.file_name(), recipe.file_name());
  other = recipe;
  other.hyper.learning_rate *= 2.0f;
  EXPECT_NE(other.file_name(), recipe.file_name());
}

// The default base keeps the run's symmetric kept bones and is pretrained without the contact
// terms, whatever the size rule gives its 160 takes (the base the pilots were measured with).
TEST(BaseCache, TheDefaultBaseKeepsSymmetricBonesAndHasNoContactTerm) {
  const BaseRecipe recipe = default_recipe(method_from_code("proposed"), "kinect_v2",
                                           default_hyperparameters(method_from_code("proposed")));
  ASSERT_GE(recipe.takes, recipe.hyper.small_data_takes);  // a large study for the rule
  EXPECT_TRUE(recipe.hyper.keep_bones);
  EXPECT_TRUE(recipe.hyper.symmetric_bones);
  EXPECT_EQ(recipe.hyper.w_contact, 0.0);
  EXPECT_EQ(recipe.hyper.w_contact_near, 0.0);
}

TEST(BaseCache, AFileThatIsNotTheBaseItsNameSaysIsNotUsed) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("pairlab-base-cache-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  ::setenv("XDG_CACHE_HOME", dir.c_str(), 1);
  ::unsetenv("PAIRLAB_PRETRAIN");
  auto hyper = default_hyperparameters(method_from_code("proposed"));
  hyper.hidden = 8;
  BaseRecipe recipe = default_recipe(method_from_code("proposed"), "kinect_v2", hyper);
  recipe.takes = 4;
  recipe.epochs = 1;
  recipe.hyper.epochs = 1;
  std::string problem;
  EXPECT_FALSE(find_cached_base(recipe, &problem));
  EXPECT_TRUE(problem.empty()) << problem;  // missing is not a problem: it is built

  const BuiltBase built = build_cached_base(recipe);
  ASSERT_TRUE(built.base);
  EXPECT_EQ(built.path, base_cache_dir() / recipe.file_name());
  EXPECT_EQ(built.path.parent_path(), dir / "pairlab" / "base-models");
  const auto found = find_cached_base(recipe, &problem);
  ASSERT_TRUE(found) << problem;
  EXPECT_EQ(found->provenance, built.base->provenance);

  // A whole model file of another network under this recipe's name (copied by hand, say).
  BaseRecipe wider = recipe;
  wider.hyper.hidden = 12;
  std::filesystem::copy_file(built.path, base_cache_dir() / wider.file_name());
  EXPECT_FALSE(find_cached_base(wider, &problem));
  EXPECT_NE(problem.find(wider.file_name() + ": not the base its name says"), std::string::npos)
      << problem;
  std::filesystem::remove_all(dir);
  ::unsetenv("XDG_CACHE_HOME");
}

}  // namespace
}  // namespace pairlab::trainer
