#pragma once
// Synthetic egocentric clips made in the simulator's scene: a floating articulated hand performs
// one of eight kitchen manipulations on a randomly sized and colored object before a randomly
// placed head camera. The hand is posed kinematically frame by frame (the object moves with it
// while in contact); frames are rendered with the hand hidden (the simulator's counterpart of
// inpainting) and, on request, drawn too. Contact and verb are ground truth.

#include "encoder/datasets/clip_dataset.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mb {

struct SynthOptions {
  int frames = 16;         ///< frames per clip
  int size = 128;          ///< square image side (pixels)
  bool draw_hand = false;  ///< also store the frames with the hand drawn
  double fps = 10;         ///< frame rate recorded in the clip
};

/// The verbs, in vocabulary order: open, close, push, pick, place, pour, turn, slide.
const std::vector<std::string>& synthVerbs();

/// Keypoints per frame of the synthetic hand (27).
int synthKeypoints();

/// The clip of `seed` performing verb `verb_class` (an index into synthVerbs()). Without
/// draw_hand, `rgb` holds the hand-removed frames; with it, `rgb` holds the frames with the hand
/// and `rgb_no_hand` the hand-removed ones. The same seed and options give identical clips.
Clip makeSynthClip(uint64_t seed, int verb_class, const SynthOptions& options);

}  // namespace mb
