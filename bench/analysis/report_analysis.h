#pragma once
// What `bench report` concludes from run records beside Table 1: which encoder spec plays which part
// (the method, a baseline, the bounds), pairwise probability of improvement within comparable methods,
// the separation of each pair, the verdict on motion against the best baseline, and the per-task check
// of the upper and lower bounds.

#include "bench/analysis/rliable.h"
#include "bench/pipeline/run_record.h"

#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace mb::bench {

/// (encoder, view, ablation) identifies a method line; `label` is what tables and legends show.
struct Method {
  std::string encoder, view, ablation;
  bool operator<(const Method& o) const { return std::tie(encoder, view, ablation) < std::tie(o.encoder, o.view, o.ablation); }
  bool operator==(const Method& o) const { return std::tie(encoder, view, ablation) == std::tie(o.encoder, o.view, o.ablation); }
  std::string label() const { return withAblation(encoder); }
  /// Legend text: `label` with a checkpoint path cut to its file name (prefix=file.pt).
  std::string shortLabel() const {
    const auto eq = encoder.find('=');
    if (eq == std::string::npos) return label();
    return withAblation(encoder.substr(0, eq + 1) + std::filesystem::path(encoder.substr(eq + 1)).filename().string());
  }
  std::string withAblation(const std::string& name) const { return ablation == "full" ? name : name + " +" + ablation; }
};

/// The part an encoder spec plays in the study (docs/encoders.md specs):
/// upper_bound: "state"; lower_bound: a randomly initialized network (":random", optionally ":SEED",
/// before any "@N"); motion: starts with "motion"; baseline: starts with mocov2, vicreg, vip, r3m or
/// imagenet; other: anything else.
enum class EncoderRole { motion, baseline, upper_bound, lower_bound, other };
EncoderRole encoderRole(const std::string& spec);

/// Short name of a spec for formulas: the part before '=' ("vip=/x/vip.pt" -> "vip"), else the spec.
std::string specName(const std::string& spec);

/// Success rates over runs per stratum; `bench report` keys strata "task#demos".
using Strata = std::map<std::string, std::vector<double>>;
/// Per (method, suite or "All"): its strata.
using MethodStrata = std::map<std::pair<Method, std::string>, Strata>;

/// Whether an interval of P(X > Y) tells X and Y apart.
enum class Separation {
  x_better,       ///< the interval lies above 0.5
  y_better,       ///< the interval lies below 0.5
  not_separated,  ///< the interval contains 0.5
  not_judged,     ///< no bootstrap (reps < 1) or no shared strata
};
Separation separation(const Interval& p, int reps, size_t shared_strata);

/// P(X > Y) of one pair of methods of the same (view, ablation) on one suite (or "All").
struct PairComparison {
  Method x, y;
  std::string suite;
  size_t shared = 0, x_strata = 0, y_strata = 0;  ///< strata compared; strata each has in this suite
  Interval p;                                     ///< P(X > Y); P(Y > X) = 1 - P(X > Y)
  Separation sep = Separation::not_judged;
};

/// For every (view, ablation) group and every suite of `suites` (include "All"), P(X > Y) of every
/// unordered pair of the group's methods (X before Y in `methods` order), on the strata both have
/// runs on, with `reps` stratified-bootstrap replicates from `seed` (one shared bootstrap per group and
/// suite), on up to `threads` threads (0: all hardware threads; the results do not depend on it).
/// A pair with no shared strata has shared = 0 and is not judged.
std::vector<PairComparison> comparePairs(const std::vector<Method>& methods, const std::vector<std::string>& suites,
                                         const MethodStrata& by_method, int reps, uint64_t seed, unsigned threads = 1);

/// One line per (view, ablation) group on the study's claim: every motion method against the baseline
/// with the highest IQM over All (ties: the first in `methods` order), worded from P(motion > baseline)
/// over All; or a plain statement that the group has no motion method or no baseline.
std::vector<std::string> verdicts(const std::vector<Method>& methods, const MethodStrata& by_method,
                                  const std::vector<PairComparison>& comparisons, int reps);

/// The per-task check of the bounds, per (view, ablation) group and task with runs in it.
struct BoundCheck {
  std::string task, view, ablation;
  bool state_run = false;
  int state_demos = 0;      ///< the largest number of demonstrations the state policy ran on the task
  double state_mean = 0;    ///< its mean success rate over runs there
  bool state_low = false;   ///< state_mean below 0.9
  struct Random {
    std::string encoder;
    int demos = 0;             ///< the largest number of demonstrations both it and state ran (0: none)
    double mean = 0, state_mean = 0;
    bool close = false;        ///< state_mean - mean <= 0.10
  };
  std::vector<Random> randoms;
  std::string warning;      ///< empty when the task can rank encoders
};
std::vector<BoundCheck> checkBounds(const std::vector<RunRecord>& records);

}  // namespace mb::bench
