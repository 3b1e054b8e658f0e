#include "bench/support/sweep.h"

#include "bench/support/demo_file.h"
#include "bench/support/episode.h"
#include "bench/support/evaluate.h"
#include "bench/support/options.h"
#include "bench/support/progress.h"
#include "encoder/feature_cache.h"
#include "envs/tasks/registry.h"
#include "policy/bc_policy.h"
#include "policy/observation.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mb::bench {
namespace fs = std::filesystem;

void writeFileAtomic(const std::string& path, const std::string& content) {
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp);
    f << content;
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

std::string specStem(const std::string& spec) {
  std::string s;
  for (char c : spec) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_') ? c : '_';
  return s;
}

std::string recordPath(const std::string& out_dir, const std::string& encoder, const std::string& task,
                       const std::string& view, const std::string& ablation, int demos, int seed) {
  return (fs::path(out_dir) / "records" / specStem(encoder) / fileStem(task) /
          (runFileStem(view, ablation, demos, seed) + ".json"))
      .string();
}

RunRecord readRecord(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("record " + path + ": cannot read");
  std::ostringstream text;
  text << f.rdbuf();
  return parseRecord(text.str(), path);
}

std::vector<RunRecord> readRecords(const std::string& run_dir) {
  const fs::path dir = fs::path(run_dir) / "records";
  if (!fs::is_directory(dir)) throw std::runtime_error("run folder " + run_dir + ": no records/ folder");
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error("run folder " + run_dir + ": no records");
  std::vector<RunRecord> out;
  for (const auto& f : files) out.push_back(readRecord(f));
  return out;
}

namespace {

// Non-image parts of a demonstration, kept in memory per task.
struct DemoLite {
  int64_t steps = 0;
  std::vector<float> state, proprio, actions;
  int64_t state_dim = 0, proprio_dim = 0, action_dim = 0;
};

std::vector<float> toVec(const RowMatrixf& m) { return std::vector<float>(m.data(), m.data() + m.size()); }

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// Makes (or finds) the cached file with `count` successful expert demos of the task.
std::string ensureDemos(const RunConfig& c, const std::string& cache, const TaskInfo& info, const RenderOptions& render,
                        int count) {
  const std::string name = fileStem(info.id) + "_" + c.view + (c.mark ? "_mark" : "") + "_" +
                           std::to_string(c.image_size) + "_s" + std::to_string(c.demo_seed) +
                           (c.demo_noise > 0 ? "_noise" + format("%g", c.demo_noise) : std::string()) + "_n" +
                           std::to_string(count) + "_r" + std::to_string(info.revision) + ".hdf5";
  const std::string path = (fs::path(cache) / "demos" / name).string();
  if (fs::exists(path)) {
    DemoReader check(path);  // throws naming the file when damaged
    if (check.numEpisodes() != count)
      throw std::runtime_error("demo cache " + path + " has " + std::to_string(check.numEpisodes()) + " demos, expected " +
                               std::to_string(count) + "; delete it");
    // The name says what the file should hold; a file copied or renamed into it would be used as
    // if it did, so the task, view, marker and image size are checked against the file's own.
    const DemoFileInfo& held = check.info();
    std::string mismatch;
    if (held.env != info.id) mismatch = "task " + held.env;
    else if (held.view != c.view || held.marker != c.mark) mismatch = "view " + held.view + (held.marker ? " with marker" : "");
    else if (!info.cameras.empty()) {
      const std::vector<cv::Mat> first = check.images(0, info.cameras[0]);
      if (first.empty() || first[0].rows != c.image_size || first[0].cols != c.image_size)
        mismatch = "images of " + (first.empty() ? std::string("no") : std::to_string(first[0].cols) + " x " +
                                                                          std::to_string(first[0].rows)) +
                   " pixels";
    }
    if (!mismatch.empty())
      throw std::runtime_error("demo cache " + path + " holds " + mismatch + ", not what its name says (" + info.id +
                               ", " + c.view + (c.mark ? " with marker" : "") + ", " + std::to_string(c.image_size) +
                               " px); delete it");
    return path;
  }
  DemoWriter writer(path, demoFileInfo(info, render));
  ParallelOptions parallel;
  parallel.threads = c.sim_threads;
  parallel.render = render;
  parallel.record.action_noise = c.demo_noise;
  uint64_t next = c.demo_seed;
  const uint64_t limit = c.demo_seed + 3 * static_cast<uint64_t>(count) + 10;
  while (writer.episodes() < count) {
    if (next >= limit)
      throw std::runtime_error("expert of '" + info.id + "' succeeded on only " + std::to_string(writer.episodes()) +
                               " of seeds " + std::to_string(c.demo_seed) + ".." + std::to_string(limit - 1) +
                               ", fewer than the " + std::to_string(count) + " demonstrations needed");
    std::vector<uint64_t> seeds;
    const int need = count - writer.episodes();
    for (int i = 0; i < need && next < limit; ++i) seeds.push_back(next++);
    runExpertEpisodes(info.id, seeds, parallel, [&](size_t, EpisodeResult&& r) {
      if (r.success && writer.episodes() < count) writer.add(r.record);
    });
  }
  writer.commit();
  return path;
}

}  // namespace

SweepSummary runSweep(const RunConfig& c, const std::string& out_dir) {
  using clock = std::chrono::steady_clock;
  if (out_dir.empty()) throw std::invalid_argument("--out RUN_DIR is required");
  if (c.encoders.empty())
    throw std::invalid_argument("no encoders: set `encoders` in the config or pass --encoder SPEC[,SPEC...]");
  const std::vector<std::string> tasks = selectTasks(c.tasks);
  if (tasks.empty()) throw std::invalid_argument("tasks '" + c.tasks + "' select no task");
  const RenderOptions render = [&] {
    ViewOptions v;
    v.view = c.view;
    v.mark = c.mark;
    v.size = c.image_size;
    return v.renderOptions();
  }();
  const std::string ablation = c.ablationLabel();
  const std::string settings = c.settingsHash();
  const std::string cache =
      !c.cache.empty() ? c.cache : (fs::absolute(out_dir).lexically_normal().parent_path() / "cache").string();
  fs::create_directories(out_dir);
  writeFileAtomic((fs::path(out_dir) / "config.yaml").string(), c.toYaml());
  setRendererThreads(1, true);

  // Task facts first: unknown suites fail before any work.
  std::map<std::string, TaskInfo> infos;
  for (const auto& t : tasks) {
    infos[t] = makeTask(t)->info();
    c.trainSteps(infos[t].suite);
    c.maxDemos(infos[t].suite);
  }
  // Counts above a suite's max_demos are skipped for that suite (the protocol's 50 demos are
  // RoboSuite's only); a task left with no count at all used to end as "0 runs", exit 0.
  for (const auto& t : tasks) {
    const int most = c.maxDemos(infos[t].suite);
    if (std::none_of(c.demos.begin(), c.demos.end(), [&](int d) { return d <= most; }))
      throw std::invalid_argument("task " + t + ": every number of demonstrations asked for is above max_demos " +
                                  std::to_string(most) + " of suite '" + infos[t].suite +
                                  "': lower --demos or raise max_demos");
  }
  auto demoCounts = [&](const TaskInfo& info) {
    std::vector<int> v;
    for (int d : c.demos)
      if (d <= c.maxDemos(info.suite) && std::find(v.begin(), v.end(), d) == v.end()) v.push_back(d);
    return v;
  };
  SweepSummary summary;
  for (const auto& t : tasks) summary.total += static_cast<int>(demoCounts(infos[t]).size() * c.encoders.size()) * c.seeds;

  Progress progress("run", summary.total);
  EncoderOptions eo;
  eo.precision = parsePrecision(c.precision);
  eo.threads = c.encoder_threads;
  eo.batch_size = std::max(c.encoder_batch, c.eval_envs);
  eo.input_size = c.encoder_input_size;
  std::map<std::string, std::unique_ptr<Encoder>> encoders;
  std::unique_ptr<FeatureCache> features;
  // Every encoder is built (its spec parsed, its checkpoint read) before the first run, so a bad
  // spec or file fails now rather than after the runs before it.
  for (const auto& enc : c.encoders)
    if (enc != kStateEncoder && !encoders[enc]) encoders[enc] = makeEncoder(enc, eo);

  for (const auto& task_id : tasks) {
    const TaskInfo& info = infos[task_id];
    const std::vector<int> counts = demoCounts(info);
    if (counts.empty()) continue;
    // Which runs are still to do.
    struct Todo {
      std::string encoder, path;
      int demos, seed;
    };
    std::vector<Todo> todo;
    for (const auto& enc : c.encoders)
      for (int d : counts)
        for (int r = 0; r < c.seeds; ++r) {
          const std::string path = recordPath(out_dir, enc, task_id, c.view, ablation, d, r);
          if (fs::exists(path)) {
            bool valid = true;
            RunRecord old;
            try {
              old = readRecord(path);
            } catch (const std::exception& e) {
              std::cerr << "bench run: " << e.what() << "; running it again\n";
              valid = false;
            }
            if (valid) {
              if (old.settings != settings)
                throw std::runtime_error("record " + path + " was made with other settings (" + old.settings + ", now " +
                                         settings + "): use another --out or the same config");
              ++summary.skipped;
              progress.advance();
              continue;
            }
          }
          todo.push_back({enc, path, d, r});
        }
    if (todo.empty()) continue;

    const int max_count = *std::max_element(counts.begin(), counts.end());
    const std::string demo_path = ensureDemos(c, cache, info, render, max_count);
    DemoReader reader(demo_path);
    std::vector<DemoLite> lite(static_cast<size_t>(max_count));
    for (int k = 0; k < max_count; ++k) {
      EpisodeRecord ep = reader.episode(k);
      auto& l = lite[k];
      l.steps = ep.size();
      l.state = toVec(ep.object_state);
      l.state_dim = ep.object_state.cols();
      l.proprio = toVec(ep.proprio);
      l.proprio_dim = ep.proprio.cols();
      l.actions = toVec(ep.actions);
      l.action_dim = ep.actions.cols();
    }
    std::vector<std::unique_ptr<Task>> envs;
    for (int e = 0; e < std::min(c.eval_envs, c.eval_episodes); ++e) envs.push_back(makeTask(task_id));

    std::string features_of;  // encoder whose demo features are in `embed`
    std::vector<std::vector<float>> embed(static_cast<size_t>(max_count));
    int64_t embed_dim = 0;
    // The runs of one encoder train their heads together (policy::trainTogether: the numbers of
    // each alone), then are evaluated one by one.
    for (size_t group = 0; group < todo.size();) {
      size_t group_end = group;
      while (group_end < todo.size() && todo[group_end].encoder == todo[group].encoder) ++group_end;
      const std::string& enc = todo[group].encoder;
      const auto t0 = clock::now();
      const bool state = enc == kStateEncoder;
      Encoder* encoder = nullptr;
      if (!state) {
        auto& slot = encoders[enc];
        if (!slot) slot = makeEncoder(enc, eo);
        encoder = slot.get();
        if (!features) features = std::make_unique<FeatureCache>((fs::path(cache) / "features").string());
        if (features_of != enc) {
          embed_dim = observationEmbedDim(*encoder, info);
          for (int k = 0; k < max_count; ++k) {
            auto& rows = embed[k];
            rows.assign(static_cast<size_t>(lite[k].steps * embed_dim), 0.f);
            for (size_t cam = 0; cam < info.cameras.size(); ++cam) {
              const Images im = toImages(reader.images(k, info.cameras[cam]));
              const Features f = features->getOrCompute(*encoder, im.view());
              for (int64_t t = 0; t < f.rows; ++t)
                std::copy(f.row(t), f.row(t) + f.dim, rows.data() + t * embed_dim + cam * f.dim);
            }
          }
          features_of = enc;
        }
      }
      policy::ObservationSpec spec;
      if (state) {
        spec.frames = 0;
        spec.object_state = true;
        spec.proprio = true;
      } else {
        spec.frames = c.temp ? 3 : 1;
        spec.proprio = c.proprio;
      }
      // Rows of the most demonstrations; a run with fewer takes the first ones.
      std::vector<policy::DemoData> data(static_cast<size_t>(max_count));
      for (int k = 0; k < max_count; ++k) {
        const auto& l = lite[k];
        data[k].steps = l.steps;
        data[k].inputs = policy::composeEpisode(spec, l.steps, state ? nullptr : embed[k].data(), embed_dim,
                                                l.state.data(), l.state_dim, l.proprio.data(), l.proprio_dim);
        data[k].actions = l.actions;
      }
      std::map<int, std::vector<policy::DemoData>> first_demos;  // demos -> the first `demos` rows
      std::vector<std::unique_ptr<policy::BcPolicy>> heads;
      std::vector<policy::TrainJob> jobs;
      std::vector<std::vector<uint64_t>> eval_seeds;
      for (size_t i = group; i < group_end; ++i) {
        const Todo& run = todo[i];
        auto& demos = first_demos[run.demos];
        if (demos.empty()) demos.assign(data.begin(), data.begin() + run.demos);
        policy::PolicyConfig pc;
        pc.head = policy::parseHead(c.head);
        pc.input_dim = spec.inputDim(embed_dim, lite[0].state_dim, lite[0].proprio_dim);
        pc.action_dim = lite[0].action_dim;
        pc.standardize = state;
        pc.lr = c.lr;
        pc.batch = c.batch;
        pc.steps = c.trainSteps(info.suite);
        pc.seed = static_cast<uint64_t>(run.seed);
        pc.threads = c.threads;
        heads.push_back(std::make_unique<policy::BcPolicy>(pc));
        jobs.push_back({heads.back().get(), &demos});
        std::vector<uint64_t> seeds;
        for (int e = 0; e < c.eval_episodes; ++e)
          seeds.push_back(c.eval_seed + static_cast<uint64_t>(run.seed) * 100000 + static_cast<uint64_t>(e));
        eval_seeds.push_back(std::move(seeds));
      }
      EvalSetup setup;
      setup.render = render;
      setup.encoder = encoder;
      setup.spec = spec;
      setup.sim_threads = c.sim_threads;
      // eval_every > 0: evaluated during training too; the best evaluation counts (R3M's protocol).
      std::vector<std::vector<std::pair<int64_t, EvalResult>>> evaluations(heads.size());
      std::vector<double> eval_s(heads.size(), 0);
      auto evaluate = [&](size_t h, int64_t step) {
        const auto e0 = clock::now();
        evaluations[h].emplace_back(step, evaluatePolicy(envs, setup, *heads[h], eval_seeds[h]));
        eval_s[h] += std::chrono::duration<double>(clock::now() - e0).count();
      };
      const auto t_train = clock::now();
      const std::vector<policy::TrainStats> train_stats =
          c.eval_every > 0 ? policy::trainTogether(
                                 jobs,
                                 [&](int64_t step) {
                                   for (size_t h = 0; h < heads.size(); ++h) evaluate(h, step);
                                 },
                                 c.eval_every)
                           : policy::trainTogether(jobs);
      double all_eval_s = 0;
      for (double e : eval_s) all_eval_s += e;
      const double train_s = std::chrono::duration<double>(clock::now() - t_train).count() - all_eval_s;
      const double features_s = std::chrono::duration<double>(t_train - t0).count();
      for (size_t h = 0; h < heads.size(); ++h) {
        const Todo& run = todo[group + h];
        const policy::TrainStats& ts = train_stats[h];
        const std::vector<uint64_t>& seeds = eval_seeds[h];
        if (c.eval_every == 0) evaluate(h, ts.steps);
        if (c.save_policies)
          heads[h]->save((fs::path(out_dir) / "policies" / specStem(run.encoder) / fileStem(task_id) /
                          (runFileStem(c.view, ablation, run.demos, run.seed) + ".pt"))
                             .string());
        size_t best = evaluations[h].size() - 1;  // the final evaluation, unless an earlier one did better
        for (size_t i = 0; i < evaluations[h].size(); ++i)
          if (evaluations[h][i].second.successes > evaluations[h][best].second.successes) best = i;
        const EvalResult& er = evaluations[h][best].second;
        RunRecord record;
        record.encoder = run.encoder;
        record.task = task_id;
        record.suite = info.suite;
        record.view = c.view;
        record.marker = c.mark;
        record.temp = c.temp;
        record.ablation = ablation;
        record.demos = run.demos;
        record.seed = run.seed;
        record.episodes = static_cast<int>(seeds.size());
        record.successes = er.successes;
        record.success_rate = er.rate();
        record.eval_seeds = {seeds.front(), seeds.back()};
        record.eval_policy_steps = er.policy_steps;
        record.selection = c.eval_every > 0 ? "best-over-training" : "final";
        for (const auto& [step, r] : evaluations[h]) record.successes_over_training.emplace_back(step, r.successes);
        record.selected_step = evaluations[h][best].first;
        record.demo_seeds = {reader.seed(0), reader.seed(run.demos - 1)};
        record.train_steps = ts.steps;
        record.train_loss_first = ts.first_loss;
        record.train_loss_final = ts.final_loss;
        record.head = c.head;
        record.settings = settings;
        writeFileAtomic(run.path, recordJson(record));
        ++summary.done;
        progress.advance();
        std::printf("%s %s %s %s demos=%d seed=%d: %d/%d (%s) loss %s, eval %s\n", run.encoder.c_str(),
                    task_id.c_str(), c.view.c_str(), ablation.c_str(), run.demos, run.seed, er.successes,
                    static_cast<int>(seeds.size()), format("%.1f %%", 100.0 * er.rate()).c_str(),
                    format("%.4f -> %.4f", ts.first_loss, ts.final_loss).c_str(), format("%.1f s", eval_s[h]).c_str());
        std::fflush(stdout);
      }
      std::printf("%s %s: %zu heads trained together in %s (features %s)\n", enc.c_str(), task_id.c_str(),
                  heads.size(), format("%.1f s", train_s).c_str(), format("%.1f s", features_s).c_str());
      std::fflush(stdout);
      group = group_end;
    }
  }
  progress.finish();
  return summary;
}

}  // namespace mb::bench
