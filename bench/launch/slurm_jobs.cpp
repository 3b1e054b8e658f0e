#include "bench/launch/slurm_jobs.h"

#include "bench/launch/process.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mb::bench {
namespace fs = std::filesystem;

std::string submissionsPath(const std::string& out_dir) { return (fs::path(out_dir) / "slurm" / "jobs.tsv").string(); }

std::vector<Submission> readSubmissions(const std::string& out_dir) {
  const std::string path = submissionsPath(out_dir);
  std::vector<Submission> out;
  std::ifstream f(path);
  if (!f) return out;
  std::string line;
  int number = 0;
  while (std::getline(f, line)) {
    ++number;
    if (line.empty()) continue;
    const auto tab = line.find('\t');
    Submission s;
    try {
      if (tab == std::string::npos || tab == 0) throw std::invalid_argument("no tab");
      s.job_id = line.substr(0, tab);
      std::stringstream cells(line.substr(tab + 1));
      std::string c;
      while (std::getline(cells, c, ',')) {
        size_t used = 0;
        s.cells.push_back(std::stoi(c, &used));
        if (used != c.size()) throw std::invalid_argument(c);
      }
    } catch (const std::exception&) {
      throw std::runtime_error(path + " line " + std::to_string(number) + ": '" + line +
                               "' is not JOB_ID<TAB>CELL,CELL,...");
    }
    out.push_back(std::move(s));
  }
  return out;
}

void appendSubmission(const std::string& out_dir, const Submission& s) {
  const std::string path = submissionsPath(out_dir);
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream f(path, std::ios::app);
  std::string cells;
  for (int c : s.cells) cells += (cells.empty() ? "" : ",") + std::to_string(c);
  f << s.job_id << '\t' << cells << '\n';
  if (!f) throw std::runtime_error("cannot append to " + path);
}

namespace {

// Lines "JOBID_INDEX|STATE ..." into `states` (the first word of the state; sacct writes
// "CANCELLED by 0"); lines for a range of tasks not started ("12_[3-5]") are skipped.
void parseStates(const std::string& text, std::map<std::string, std::string>& states, bool overwrite) {
  std::stringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const auto bar = line.find('|');
    if (bar == std::string::npos) continue;
    const std::string id = line.substr(0, bar);
    if (id.find('_') == std::string::npos || id.find('[') != std::string::npos) continue;
    std::string state = line.substr(bar + 1);
    state = state.substr(0, state.find(' '));
    if (overwrite || !states.count(id)) states[id] = state;
  }
}

}  // namespace

std::map<std::string, std::string> arrayTaskStates(const std::vector<Submission>& submissions) {
  std::map<std::string, std::string> states;
  std::set<std::string> jobs;
  for (const Submission& s : submissions) jobs.insert(s.job_id);
  if (jobs.empty()) return states;
  const bool have_sacct = !findInPath("sacct").empty(), have_squeue = !findInPath("squeue").empty();
  for (const std::string& job : jobs) {
    // sacct first, squeue over it: squeue's is the controller's state now.
    if (have_sacct) {
      const CommandResult r = runCommand({"sacct", "-n", "-P", "-X", "-j", job, "-o", "JobID,State"}, true);
      if (r.status == 0) parseStates(r.output, states, true);
    }
    if (have_squeue) {
      const CommandResult r = runCommand({"squeue", "-h", "-r", "-t", "all", "-j", job, "-o", "%i|%T"}, true);
      if (r.status == 0) parseStates(r.output, states, true);
    }
  }
  return states;
}

bool activeState(const std::string& s) {
  static const std::set<std::string> active = {"PENDING",   "RUNNING",    "CONFIGURING", "COMPLETING",
                                                "SUSPENDED", "REQUEUED",   "REQUEUE_HOLD", "REQUEUE_FED",
                                                "RESIZING",  "SIGNALING",  "STAGE_OUT",  "RESV_DEL_HOLD"};
  return active.count(s) > 0;
}

bool queuedState(const std::string& s) {
  return s == "PENDING" || s == "REQUEUED" || s == "REQUEUE_HOLD" || s == "REQUEUE_FED" || s == "SUSPENDED" ||
         s == "RESV_DEL_HOLD";
}

}  // namespace mb::bench
