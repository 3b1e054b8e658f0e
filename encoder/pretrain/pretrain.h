#pragma once
// Pretraining of ResNet backbones on egocentric clip datasets (docs/clips.md): the motion encoder
// (predict the 3-D motion of the hand points between two hand-removed frames) and the baselines'
// objectives (verb classification, MoCo v2, VICReg, VIP, R3M), with resumable checkpoints, a loss
// curve and the trained backbone exported as a project encoder checkpoint (`motion=PATH`).
// This header does not include libtorch. See docs/pretrain.md.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mb {

/// The pretraining objectives: `motion` (the seed method: MSE on P_m - P_n), `action` (verb
/// cross-entropy), `mocov2`, `vicreg`, `vip`, `r3m` (the baselines' published objectives).
enum class Objective { motion, action, mocov2, vicreg, vip, r3m };

/// Parses an objective name; throws std::invalid_argument listing the known names otherwise.
Objective parseObjective(const std::string& name);
/// The name of an objective ("motion", "action", ...).
std::string to_string(Objective objective);

/// The defaults of one objective: optimizer, learning rate and batch size (docs/pretrain.md lists
/// which are the published values and which are scaled down for a CPU).
struct ObjectiveDefaults {
  std::string optimizer;  ///< "adam", "sgd" (SGD with momentum 0.9) or "lars" (LARS over SGD with momentum 0.9)
  double lr = 1e-4;
  double weight_decay = 0;
  int batch = 32;
};
/// The defaults of `objective`.
ObjectiveDefaults objectiveDefaults(Objective objective);

/// Everything a pretraining run needs. Zero in `batch`, `lr` and `weight_decay` (< 0) means the
/// objective's default (objectiveDefaults).
struct PretrainOptions {
  Objective objective = Objective::motion;
  bool mark = false;                ///< draw red markers at the projected hand points (+Mark)
  std::string backbone = "resnet50";  ///< resnet18 | resnet34 | resnet50
  std::string data;                 ///< clip dataset folder
  std::string out;                  ///< encoder checkpoint to write; the run's files sit beside it
  int steps = 1000;                 ///< total optimizer steps (a resumed run continues up to it; 0 saves the initialization)
  int batch = 0;                    ///< samples per step (pairs, triplets, images); 0: default
  int size = 224;                   ///< square training image side (frames are resized on load)
  std::uint64_t seed = 0;           ///< seeds weights, sampling and augmentation
  int threads = 1;                  ///< CPU threads (fixed: results depend on it)
  double lr = 0;                    ///< 0: the objective's default
  double weight_decay = -1;         ///< < 0: the objective's default
  int checkpoint_every = 100;       ///< steps between resumable checkpoints (0: only at the end)
  bool resume = false;              ///< continue from OUT.state when it exists
  int head_hidden = 512;            ///< motion head: width of its two hidden layers
  int moco_queue = 4096;            ///< MoCo negatives (published 65,536)
  double moco_momentum = 0.999;     ///< MoCo key-encoder momentum
  double moco_temperature = 0.2;    ///< MoCo InfoNCE temperature
  int moco_dim = 128;               ///< MoCo projection output
  int vicreg_expander = 2048;       ///< VICReg expander width (published 8192)
  double vip_gamma = 0.98;          ///< VIP discount
  bool plot = true;                 ///< write OUT.loss.png with gnuplot
};

/// What a run produced. `losses[i]` is the loss of step i + 1 (the whole run, resumed parts included).
struct PretrainResult {
  std::vector<float> losses;
  int start_step = 0;        ///< step the run started from (0, or the resumed state's step)
  double seconds = 0;        ///< wall time of the steps run now
  double steps_per_second = 0;
  std::string checkpoint, state, loss_csv, loss_png;  ///< files written (loss_png empty if not)
  std::string plot_warning;  ///< why the plot was not written, if it was not
};

/// Called after every step with the step number (1-based), the total and the step's loss; it may
/// throw to stop the run (the last periodic checkpoint stays valid).
using StepCallback = std::function<void(int step, int total, float loss)>;

/// Trains a freshly initialized backbone (or resumes OUT.state) with `options.objective` on the
/// clip dataset, writing OUT (project encoder checkpoint, via saveEncoderCheckpoint), OUT.state
/// (resumable: weights, heads, optimizer, step, RNG, losses), OUT.loss.csv and OUT.loss.png.
/// Throws std::runtime_error naming the file or setting on bad data, options or state files.
PretrainResult pretrain(const PretrainOptions& options, const StepCallback& on_step = {});

/// Held-out error of a motion-objective run, in m^2 per coordinate.
struct MotionEvaluation {
  double mse = 0;           ///< the trained head's mean squared error on P_m - P_n
  double mean_mse = 0;      ///< predicting the mean training motion (stored in the state)
  double zero_mse = 0;      ///< predicting no motion
  std::int64_t pairs = 0;   ///< ordered contact-frame pairs evaluated
};

/// Evaluates the backbone and head of the motion run saved in `state_path` (OUT.state) on every
/// ordered pair of distinct contact frames of every clip of the dataset in `data_dir` (preprocessed
/// as in training, no augmentation). Throws std::runtime_error naming the file on bad input.
MotionEvaluation evaluateMotion(const std::string& state_path, const std::string& data_dir, int threads = 1);

/// The mean objective loss of the run saved in `state_path` over `batches` batches sampled from the
/// dataset in `data_dir` with `seed` (the same seed gives the same samples and augmentations for
/// every state of the same settings), without updating anything; BatchNorm normalizes with batch
/// statistics as in training. MoCo's negatives here are the other keys of the batch (not the queue,
/// which changes during training). Throws std::runtime_error naming the file on bad input.
double objectiveLoss(const std::string& state_path, const std::string& data_dir, int batches, std::uint64_t seed,
                     int threads = 1);

/// The motion predicted by the head of `state_path` between consecutive frames of `frames`
/// (N x H x W x 3 RGB uint8): N - 1 rows of K x 3 values (m, camera frame), flattened row-major.
std::vector<float> predictMotion(const std::string& state_path, const std::uint8_t* frames, int count, int height,
                                 int width, int threads = 1);

/// Writes the loss curve as CSV ("step,loss", one line per step, starting at 1); atomic.
void writeLossCsv(const std::vector<float>& losses, const std::string& path);

/// Plots the loss curve to a PNG with the gnuplot executable (log-scaled y when every loss is
/// positive); throws std::runtime_error when gnuplot is missing or fails.
void writeLossPlot(const std::vector<float>& losses, const std::string& title, const std::string& path);

}  // namespace mb
