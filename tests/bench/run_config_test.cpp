// bench run's config: defaults, file, command-line overrides; bad keys and values name the key.

#include "bench/pipeline/run_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace mb::bench;

namespace {
std::string writeYaml(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("mb_cfg_" + std::to_string(::getpid()) + "_" + name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}
std::string errorOf(const std::string& path, const std::vector<std::pair<std::string, std::string>>& o = {}) {
  try {
    loadRunConfig(path, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(RunConfig, DefaultsAreTheProtocol) {
  const RunConfig c = loadRunConfig("", {});
  EXPECT_EQ(c.trainSteps("metaworld"), 55000);
  EXPECT_EQ(c.trainSteps("kitchen"), 110000);
  EXPECT_EQ(c.maxDemos("robosuite"), 50);
  EXPECT_DOUBLE_EQ(c.lr, 1e-4);
  EXPECT_EQ(c.batch, 128);
  EXPECT_EQ(c.eval_episodes, 100);
  EXPECT_EQ(c.seeds, 4);
  EXPECT_EQ(c.ablationLabel(), "full");
  EXPECT_THROW(c.trainSteps("nosuite"), std::invalid_argument);
}

TEST(RunConfig, FileThenCommandLine) {
  const std::string f = writeYaml("ok", "seeds: 2\ntrain_steps: {kitchen: 7}\ntemp: true\nencoders: [state, resnet18:random]\n");
  const RunConfig c = loadRunConfig(f, {{"seeds", "3"}, {"train_steps.metaworld", "11"}, {"encoders", "a,b"}});
  EXPECT_EQ(c.seeds, 3);
  EXPECT_EQ(c.trainSteps("kitchen"), 7);
  EXPECT_EQ(c.trainSteps("metaworld"), 11);
  EXPECT_EQ(c.encoders, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(c.ablationLabel(), "temp");
  // temp is temporal's former name (config.yaml and records keep it): the same settings either way,
  // and both keys in one file are refused.
  EXPECT_TRUE(c.temporal);
  EXPECT_EQ(loadRunConfig(writeYaml("new", "temporal: true\n"), {}).settingsHash(),
            loadRunConfig(writeYaml("old", "temp: true\n"), {}).settingsHash());
  EXPECT_EQ(loadRunConfig("", {{"temporal", "true"}}).settingsHash(), loadRunConfig("", {{"temp", "true"}}).settingsHash());
  EXPECT_NE(loadRunConfig("", {{"temporal", "true"}}).settingsHash(), loadRunConfig("", {}).settingsHash());
  try {
    loadRunConfig(writeYaml("both", "temporal: true\ntemp: false\n"), {});
    ADD_FAILURE() << "temp and temporal both read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("key 'temp' appears twice (temp is temporal's former name)"), std::string::npos)
        << e.what();
  }
  // The resolved YAML reads back to the same settings.
  const std::string back = writeYaml("back", c.toYaml());
  EXPECT_EQ(loadRunConfig(back, {}).settingsHash(), c.settingsHash());
  // Axes do not change the settings hash; training settings do.
  RunConfig d = c;
  d.seeds = 9;
  d.tasks = "kitchen";
  d.threads = 2;  // threads over heads trained together: the numbers of each alone
  EXPECT_EQ(d.settingsHash(), c.settingsHash());
  d.lr = 0.5;
  EXPECT_NE(d.settingsHash(), c.settingsHash());
}

TEST(RunConfig, BadKeysAndValuesNameTheKey) {
  const std::string typo = writeYaml("typo", "seeds: 2\ntrain_step: 5\n");
  std::string e = errorOf(typo);
  EXPECT_NE(e.find("unknown key 'train_step'"), std::string::npos) << e;
  EXPECT_NE(e.find(typo), std::string::npos) << e;

  const std::string value = writeYaml("value", "lr: fast\n");
  e = errorOf(value);
  EXPECT_NE(e.find("key 'lr'"), std::string::npos) << e;
  EXPECT_NE(e.find("fast"), std::string::npos) << e;

  e = errorOf(writeYaml("view", "view: sideways\n"));
  EXPECT_NE(e.find("key 'view'"), std::string::npos) << e;
  e = errorOf(writeYaml("suite", "train_steps: {atari: 5}\n"));
  EXPECT_NE(e.find("key 'train_steps'"), std::string::npos) << e;
  e = errorOf(writeYaml("neg", "eval_episodes: -3\n"));
  EXPECT_NE(e.find("key 'eval_episodes'"), std::string::npos) << e;
  e = errorOf(writeYaml("list", "- a\n- b\n"));
  EXPECT_NE(e.find("expected a map"), std::string::npos) << e;

  e = errorOf("", {{"seeds", "many"}});
  EXPECT_NE(e.find("command line: key 'seeds'"), std::string::npos) << e;
  e = errorOf("", {{"nosuch", "1"}});
  EXPECT_NE(e.find("unknown key 'nosuch'"), std::string::npos) << e;
  EXPECT_THROW(resolveConfigPath("/no/such/config.yaml"), std::invalid_argument);
}

// A key that is a list or map gave yaml-cpp's bare "bad conversion"; a folder as the config named
// nothing useful. Both name the file (and the line).
TEST(RunConfig, KeysThatAreNoNamesAndFoldersNameTheFile) {
  for (const char* text : {"? [a, b]\n: 1\n", "demos:\n  ? [a]\n  : 1\n", "train_steps:\n  ? {x: 1}\n  : 5\n"}) {
    const std::string path = writeYaml("complex", text);
    const std::string e = errorOf(path);
    EXPECT_NE(e.find("config " + path + ": line "), std::string::npos) << e;
    EXPECT_NE(e.find("is a list or map, not a name"), std::string::npos) << e;
  }
  const fs::path dir = fs::temp_directory_path() / ("mb_cfg_dir_" + std::to_string(::getpid()) + ".yaml");
  fs::create_directories(dir);
  EXPECT_NE(errorOf(dir.string()).find("config " + dir.string() + ": is a folder"), std::string::npos) << errorOf(dir.string());
  try {
    resolveConfigPath(dir.string());
    ADD_FAILURE() << "a folder resolved as a config";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, not a file"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(RunConfig, ShippedConfigsLoad) {
  for (const char* name : {"paper", "quick", "ci", "temporal", "mark", "no-robot", "act", "r3m"}) {
    EXPECT_NO_THROW(loadRunConfig(resolveConfigPath(std::string(MB_SOURCE_DIR) + "/bench/configs/" + name + ".yaml"), {}))
        << name;
  }
  const RunConfig paper = loadRunConfig(std::string(MB_SOURCE_DIR) + "/bench/configs/paper.yaml", {});
  EXPECT_EQ(paper.settingsHash(), loadRunConfig("", {{"encoders", "resnet50:random"}}).settingsHash())
      << "paper.yaml holds the protocol's defaults";
}
