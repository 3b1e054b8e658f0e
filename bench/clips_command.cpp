// `bench clips`: egocentric clip datasets for pretraining: import from the EPIC-KITCHENS layout,
// and a summary of a dataset folder.

#include "bench/command.h"
#include "bench/cli/options.h"
#include "encoder/datasets/clip_dataset.h"
#include "encoder/datasets/epic_import.h"

#include <iostream>
#include <memory>
#include <sstream>

namespace mb::bench {
namespace {

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

void info(const std::string& dir) {
  const ClipDataset d = ClipDataset::open(dir);
  std::cout << dir << ": " << d.index().clips.size() << " clips, K = " << d.index().keypoints << ", "
            << d.index().verbs.size() << " verbs\n";
  long frames = 0, contact = 0;
  for (const auto& id : d.index().clips) {
    const Clip c = d.read(id);
    long in_contact = 0;
    for (auto f : c.contact) in_contact += f;
    frames += c.frames;
    contact += in_contact;
    std::cout << "  " << id << "  " << c.verb << "  " << c.frames << " frames " << c.width << "x" << c.height << ", "
              << in_contact << " in contact" << (c.rgb_no_hand.empty() ? "" : ", hand-removed frames") << "\n";
  }
  std::cout << frames << " frames, " << contact << " in contact\n";
}

CommandRegistration reg([](CLI::App& app) {
  CLI::App* clips = subcommandGroup(app, "clips", "Egocentric clip datasets for pretraining (format: docs/clips.md)");

  auto o = std::make_shared<EpicImportOptions>();
  auto verbs = std::make_shared<std::string>();
  CLI::App* imp = clips->add_subcommand("import-epic", "Import EPIC-KITCHENS frames, annotations and hand results as clips");
  imp->add_option("--rgb", o->rgb_root, "folder with PXX/PXX_YY/frame_%010d.jpg (EPIC's rgb_frames)")->required();
  imp->add_option("--annotations", o->annotations_csv, "EPIC-KITCHENS-100 train annotations CSV")->required();
  imp->add_option("--hands", o->hands_root, "folder with PXX/PXX_YY/frame_%010d.json hand results")->required();
  imp->add_option("--no-hand", o->no_hand_root, "folder with the same frames with hands removed (optional)");
  imp->add_option("--keypoints", o->keypoints, "hand points per frame (K)")->capture_default_str()->check(CLI::PositiveNumber);
  imp->add_option("--size", o->size, "square side to resize frames to, pixels (0 keeps)")->capture_default_str();
  imp->add_option("--stride", o->stride, "keep every N-th frame")->capture_default_str()->check(CLI::PositiveNumber);
  imp->add_option("--max-clips", o->max_clips, "import at most this many segments (0: all)")->capture_default_str();
  imp->add_option("--verbs", *verbs, "comma-separated verb vocabulary; other verbs are errors (default: the CSV's classes)");
  imp->add_option("--out", o->out_dir, "clip dataset folder to write")->required();
  imp->callback([o, verbs]() {
    o->verbs = splitList(*verbs);
    const int n = importEpicKitchens(*o);
    std::cout << "imported " << n << " clips into " << o->out_dir << "\n";
  });

  auto dir = std::make_shared<std::string>();
  CLI::App* inf = clips->add_subcommand("info", "Summarize a clip dataset: clips, verbs, frames in contact");
  inf->add_option("dir", *dir, "clip dataset folder")->required();
  inf->callback([dir]() { info(*dir); });
});

}  // namespace
}  // namespace mb::bench
