#pragma once
// Import of EPIC-KITCHENS style data into the clip format: frames laid out as
// rgb_frames/PXX/PXX_YY/frame_%010d.jpg, the EPIC-KITCHENS-100 train annotations CSV (start and
// stop frames, verb and verb class per action segment), and per-frame hand results written as
// JSON by an external 3-D hand estimator and hand-object contact detector (schema in
// docs/clips.md). Optionally the same frames with hands removed by an inpainting model.

#include <string>
#include <vector>

namespace mb {

struct EpicImportOptions {
  std::string rgb_root;         ///< folder holding PXX/PXX_YY/frame_%010d.jpg
  std::string annotations_csv;  ///< EPIC_100_train.csv or a file with the same columns
  std::string hands_root;       ///< folder holding PXX/PXX_YY/frame_%010d.json
  std::string no_hand_root;     ///< optional: hand-removed frames in the rgb_root layout
  std::string out_dir;          ///< clip dataset to create (or add to)
  int keypoints = 27;           ///< K, hand points per frame
  int size = 0;                 ///< square side to resize frames to (pixels); 0 keeps the size
  int stride = 1;               ///< keep every stride-th frame of a segment
  int max_clips = 0;            ///< stop after this many segments; 0 imports all
  double fps = 50;              ///< frame rate of the extracted frames (EPIC-KITCHENS: 50)
  std::vector<std::string> verbs;  ///< verb vocabulary; empty takes the CSV's verb classes
};

/// Imports every annotated segment (in CSV order) as one clip and returns the number written.
/// Throws std::runtime_error naming the file (and CSV line) on a missing column or frame, a
/// hand result with the wrong number of points or a non-finite point, or an unknown verb.
int importEpicKitchens(const EpicImportOptions& options);

/// Splits one CSV line into fields (double quotes group commas; "" is a literal quote).
std::vector<std::string> splitCsvLine(const std::string& line);

}  // namespace mb
