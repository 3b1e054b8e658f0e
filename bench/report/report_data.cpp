#include "bench/report/report_data.h"

#include "bench/analysis/parallel.h"
#include "bench/analysis/rliable.h"

#include <algorithm>
#include <functional>
#include <set>
#include <stdexcept>

namespace mb::bench {
namespace {

std::vector<std::vector<double>> values(const Strata& s) {
  std::vector<std::vector<double>> v;
  for (const auto& [k, x] : s) v.push_back(x);
  return v;
}

}  // namespace

ReportData readReportData(const std::vector<std::string>& runs) {
  ReportData d;
  d.runs = runs;
  for (const auto& r : runs) {
    auto v = readRecords(r);
    d.records.insert(d.records.end(), v.begin(), v.end());
  }
  std::set<std::tuple<std::string, std::string, std::string, std::string, int, int>> seen;
  for (const auto& r : d.records)
    if (!seen.insert({r.encoder, r.task, r.view, r.ablation, r.demos, r.seed}).second)
      throw std::runtime_error("record " + r.path + " repeats a run already read (" + r.encoder + ", " + r.task +
                               ", demos " + std::to_string(r.demos) + ", seed " + std::to_string(r.seed) + ")");

  std::set<std::string> suites, views;
  std::set<Method> methods;
  for (const auto& r : d.records) {
    suites.insert(r.suite);
    methods.insert({r.encoder, r.view, r.ablation});
    views.insert(r.view);
  }
  d.methods.assign(methods.begin(), methods.end());
  d.groups.assign(suites.begin(), suites.end());
  d.groups.push_back("All");
  d.views.assign(views.begin(), views.end());
  d.suites = suites.size();

  for (const auto& r : d.records) {
    const Method m{r.encoder, r.view, r.ablation};
    for (const std::string& g : {r.suite, std::string("All")}) {
      d.by_demos[{m, r.demos, g}][r.task].push_back(r.success_rate);
      d.by_method[{m, g}][r.task + "#" + std::to_string(r.demos)].push_back(r.success_rate);
    }
    d.per_task[{m, r.task, r.demos}].push_back(r.success_rate);
  }
  return d;
}

ReportStatistics bootstrapStatistics(const ReportData& data, int reps, uint64_t seed, unsigned threads) {
  ReportStatistics s;
  s.taus = profileThresholds(101);
  // Every cell fills its own slot (all slots exist before any job runs). "All" cells, the largest,
  // go first.
  std::vector<std::pair<bool, std::function<void()>>> jobs;
  for (const auto& [key, strata] : data.by_demos) {
    Interval* slot = &s.iqm_by_demos[key];
    const Strata* st = &strata;
    jobs.push_back({std::get<2>(key) == "All", [=] { *slot = stratifiedBootstrapIqm(values(*st), reps, seed); }});
  }
  for (const auto& [key, strata] : data.by_method) {
    const Strata* st = &strata;
    const bool all = key.second == "All";
    Interval* t = &s.iqm[key];
    Interval* g = &s.gap[key];
    std::vector<Interval>* p = &s.profiles[key];
    const std::vector<double>* taus = &s.taus;
    jobs.push_back({all, [=] { *t = stratifiedBootstrapIqm(values(*st), reps, seed); }});
    jobs.push_back({all, [=] { *g = stratifiedBootstrapOptimalityGap(values(*st), reps, seed); }});
    jobs.push_back({all, [=] { *p = stratifiedBootstrapProfile(values(*st), *taus, reps, seed); }});
  }
  std::stable_partition(jobs.begin(), jobs.end(), [](const auto& j) { return j.first; });
  parallelFor(jobs.size(), threads, [&](size_t i) { jobs[i].second(); });
  return s;
}

}  // namespace mb::bench
