// The run record's JSON round trip: every field written is read back, each one is required, and
// records from before the schema version still read for their core fields.

#include "bench/pipeline/run_record.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>
#include <string>

namespace {

using mb::bench::RunRecord;

// A record whose every field differs from its default.
RunRecord fullRecord() {
  RunRecord r;
  r.encoder = "motion=runs/m.pt";
  r.task = "metaworld/drawer-close";
  r.suite = "metaworld";
  r.view = "no-robot";
  r.ablation = "temp_mark";
  r.marker = true;
  r.temporal = true;
  r.demos = 25;
  r.seed = 3;
  r.episodes = 50;
  r.successes = 41;
  r.success_rate = 0.82;
  r.eval_seeds = {2000300000, 2000300049};
  r.eval_policy_steps = 1234;
  r.selection = "best-over-training";
  r.successes_over_training = {{1000, 30}, {2000, 41}};
  r.selected_step = 2000;
  r.demo_seeds = {0, 27};
  r.train_steps = 2000;
  r.train_loss_first = 0.25;
  r.train_loss_final = 0.0125;
  r.head = "r3m";
  r.settings = "0123456789abcdef";
  return r;
}

TEST(RunRecord, RoundTripKeepsEveryField) {
  const RunRecord r = fullRecord();
  const std::string text = mb::bench::recordJson(r);
  const RunRecord back = mb::bench::parseRecord(text, "r.json");
  EXPECT_TRUE(back == r) << text;
  EXPECT_EQ(back.path, "r.json");
  EXPECT_EQ(mb::bench::recordJson(back), text) << "writing what was read gives the same bytes";
}

TEST(RunRecord, EveryWrittenFieldIsRequired) {
  const nlohmann::json j = nlohmann::json::parse(mb::bench::recordJson(fullRecord()));
  EXPECT_EQ(j.at("schema_version").get<int>(), mb::bench::kRecordSchemaVersion);
  EXPECT_EQ(j.size(), 24u) << "23 fields and the schema version";
  for (const auto& [key, value] : j.items()) {
    if (key == "schema_version") continue;
    nlohmann::json less = j;
    less.erase(key);
    try {
      mb::bench::parseRecord(less.dump(), "less.json");
      ADD_FAILURE() << "a record without '" << key << "' was read";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("less.json"), std::string::npos) << e.what();
    }
  }
}

TEST(RunRecord, LegacyNewerAndBadRecords) {
  // Before the schema version: the core fields only.
  const std::string legacy =
      R"({"encoder": "state", "task": "kitchen/micro-open", "suite": "kitchen", "view": "full", "ablation": "full",
          "settings": "x", "demos": 5, "seed": 1, "episodes": 10, "successes": 7, "success_rate": 0.7})";
  const RunRecord r = mb::bench::parseRecord(legacy, "old.json");
  EXPECT_EQ(r.schema_version, 0);
  EXPECT_EQ(r.successes, 7);
  EXPECT_EQ(r.head, "");

  nlohmann::json newer = nlohmann::json::parse(mb::bench::recordJson(fullRecord()));
  newer["schema_version"] = mb::bench::kRecordSchemaVersion + 1;
  EXPECT_THROW(mb::bench::parseRecord(newer.dump(), "new.json"), std::runtime_error);

  nlohmann::json impossible = nlohmann::json::parse(mb::bench::recordJson(fullRecord()));
  impossible["successes"] = 51;
  EXPECT_THROW(mb::bench::parseRecord(impossible.dump(), "bad.json"), std::runtime_error);
  nlohmann::json mistyped = nlohmann::json::parse(mb::bench::recordJson(fullRecord()));
  mistyped["demos"] = "many";
  try {
    mb::bench::parseRecord(mistyped.dump(), "typed.json");
    ADD_FAILURE() << "a mistyped field was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'demos'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(mb::bench::parseRecord("{\"encoder\": ", "cut.json"), std::runtime_error);
  EXPECT_EQ(mb::bench::runFileStem("no-robot", "mark", 10, 2), "no-robot_mark_d10_s2");
}

// Records are written through an exclusively created, uniquely named temporary file: a file or
// symbolic link planted at the old fixed name PATH.tmp is neither followed nor removed, and
// nothing is left beside the record. A folder named as a record is an error naming it.
TEST(RunRecord, AtomicWriteIgnoresPlantedTemporaryNamesAndFoldersAreRefused) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("mb_record_tmp_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path victim = dir / "victim", record = dir / "r.json";
  std::ofstream(victim) << "keep";
  fs::create_symlink(victim, record.string() + ".tmp");
  mb::bench::writeFileAtomic(record.string(), "{}");
  mb::bench::writeFileAtomic(record.string(), "{\"a\": 1}");
  std::ifstream v(victim), r(record);
  std::string vtext, rtext;
  std::getline(v, vtext);
  std::getline(r, rtext);
  EXPECT_EQ(vtext, "keep");
  EXPECT_EQ(rtext, "{\"a\": 1}");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 3) << "victim, the planted link and the record only";
  fs::create_directories(dir / "d.json");
  try {
    mb::bench::readRecord((dir / "d.json").string());
    ADD_FAILURE() << "a folder read as a record";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("record " + (dir / "d.json").string() + ": is a folder"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(RunRecord, RecordAndPolicyFilesAreNamedAlike) {
  EXPECT_EQ(mb::bench::recordPath("out", "resnet18:random@64", "metaworld/drawer-close", "full", "temp", 5, 1),
            "out/records/resnet18_random_64/metaworld_drawer-close/full_temp_d5_s1.json");
  EXPECT_EQ(mb::bench::policyPath("out", "resnet18:random@64", "metaworld/drawer-close", "full", "temp", 5, 1),
            "out/policies/resnet18_random_64/metaworld_drawer-close/full_temp_d5_s1.pt");
}

}  // namespace
