#include "envs/synth/synth_clip.h"

#include "envs/physics/asset_path.h"
#include "envs/physics/urdf_loader.h"
#include "envs/physics/world.h"
#include "envs/renderer/renderer.h"
#include "envs/synth/hand_model.h"
#include "envs/tasks/samplers.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

namespace mb {

namespace {

enum Verb { kOpen, kClose, kPush, kPick, kPlace, kPour, kTurn, kSlide };

Eigen::Vector4f randomColor(std::mt19937_64& rng) {
  // HSV with full saturation range, converted to RGB.
  const double h = sampleUniform(rng, 0.0, 6.0), s = sampleUniform(rng, 0.35, 0.95), v = sampleUniform(rng, 0.4, 1.0);
  const double c = v * s, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  return {float(r + m), float(g + m), float(b + m), 1.0f};
}

std::shared_ptr<BodyModel> primitiveBody(const std::string& name, Geometry::Kind kind, const Eigen::Vector3d& size,
                                         const Eigen::Vector4f& rgba, bool fixed, const Eigen::Vector3d& offset) {
  auto m = std::make_shared<BodyModel>();
  m->name = name;
  m->source = "envs/synth/synth_clip.cpp";
  m->fixed_base = fixed;
  LinkModel l;
  l.name = name;
  l.joint = fixed ? JointType::Fixed : JointType::Floating;
  l.mass = 0.2;
  l.inertia = Eigen::Vector3d::Constant(1e-4);
  Geometry g;
  g.kind = kind;
  g.size = size;
  g.origin = Eigen::Isometry3d(Eigen::Translation3d(offset));
  g.rgba = rgba;
  l.visuals.push_back(g);
  m->links.push_back(l);
  return m;
}

/// Hand orientations (palm frame in the world frame).
Eigen::Matrix3d frame(const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
  Eigen::Matrix3d r;
  r.col(1) = y.normalized();
  r.col(2) = z.normalized();
  r.col(0) = r.col(1).cross(r.col(2));
  return r;
}

double smooth(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3 - 2 * s);
}

Eigen::Isometry3d lerpPose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = (1 - s) * a.translation() + s * b.translation();
  t.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  return t;
}

/// The wrist pose that puts the palm center (0, 0.045, 0 in the palm frame) at `palm_center`.
Eigen::Isometry3d wristFor(const Eigen::Matrix3d& r, const Eigen::Vector3d& palm_center) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = palm_center - r * Eigen::Vector3d(0, 0.045, 0);
  return t;
}

}  // namespace

const std::vector<std::string>& synthVerbs() {
  static const std::vector<std::string> verbs = {"open", "close", "push", "pick", "place", "pour", "turn", "slide"};
  return verbs;
}

int synthKeypoints() { return 27; }

namespace {

// Lighting of one clip: a key light anywhere around the scene 30-80 degrees up, warmer or cooler,
// a weaker fill light from the other side, ambient and background levels; all in world frame.
Lighting sampleLighting(std::mt19937_64& rng) {
  Lighting l;
  auto direction = [](double azimuth, double elevation) {
    return std::array<float, 3>{float(std::cos(elevation) * std::cos(azimuth)), float(std::cos(elevation) * std::sin(azimuth)),
                                float(std::sin(elevation))};
  };
  const double azimuth = sampleUniform(rng, 0.0, 2 * M_PI);
  l.key_direction = direction(azimuth, sampleUniform(rng, 30.0, 80.0) * M_PI / 180);
  l.fill_direction = direction(azimuth + M_PI + sampleUniform(rng, -0.6, 0.6), sampleUniform(rng, 10.0, 50.0) * M_PI / 180);
  const double key = sampleUniform(rng, 0.35, 0.8), fill = sampleUniform(rng, 0.1, 0.35);
  const double warmth = sampleUniform(rng, -1.0, 1.0);  // > 0: warmer (redder) light
  const std::array<double, 3> tint{1 + 0.15 * warmth, 1.0, 1 - 0.15 * warmth};
  const double ambient = sampleUniform(rng, 0.15, 0.4), background = sampleUniform(rng, 0.35, 0.8);
  for (int c = 0; c < 3; ++c) {
    l.key[c] = float(std::min(1.0, key * tint[c]));
    l.fill[c] = float(std::min(1.0, fill * tint[c]));
    l.ambient[c] = float(ambient);
    l.background[c] = float(std::min(1.0, background * (1 + 0.5 * (tint[c] - 1))));
  }
  return l;
}

// One clip's scene, drawn from `rng` in makeSynthScene: the table, two distractors, the manipulated
// object or the drawer cabinet, and the hand, each visual with a random surface texture.
struct SynthScene {
  std::shared_ptr<Scene> scene;
  HandModel hand_model;
  int hand = -1, object = -1, drawer_link = -1;  ///< body indices; the drawer's link (-1 without one)
  bool drawer = false;                           ///< the object is the drawer cabinet (open, close)
  Eigen::Vector3d object_at;                     ///< m, world frame: where the object stands on the table
  double half_height = 0, half_depth = 0;        ///< m: the object's half extents up and along world y
};

SynthScene makeSynthScene(std::mt19937_64& rng, Verb verb) {
  // The scene: table, two distractors, the manipulated object (or a drawer cabinet), the hand.
  auto scene = std::make_shared<Scene>();
  const Eigen::Vector4f wood(float(sampleUniform(rng, 0.35, 0.75)), float(sampleUniform(rng, 0.25, 0.55)),
                             float(sampleUniform(rng, 0.15, 0.4)), 1.0f);
  scene->bodies.push_back({"table", primitiveBody("table", Geometry::Kind::Box, {1.4, 1.0, 0.04}, wood, true, {0, 0.1, -0.02})});
  for (int i = 0; i < 2; ++i) {
    const bool box = rng() & 1;
    const Eigen::Vector3d size = box ? Eigen::Vector3d(sampleUniform(rng, 0.04, 0.1), sampleUniform(rng, 0.04, 0.1), sampleUniform(rng, 0.03, 0.12))
                                     : Eigen::Vector3d(sampleUniform(rng, 0.02, 0.05), sampleUniform(rng, 0.04, 0.15), 0);
    const double height = box ? size.z() : size.y();
    BodySpec d{"distractor" + std::to_string(i),
               primitiveBody("distractor", box ? Geometry::Kind::Box : Geometry::Kind::Cylinder, size, randomColor(rng), true,
                             {0, 0, height / 2})};
    d.pose.translation() = Eigen::Vector3d((i ? 1 : -1) * sampleUniform(rng, 0.22, 0.35), sampleUniform(rng, 0.05, 0.3), 0);
    scene->bodies.push_back(d);
  }
  const bool drawer = verb == kOpen || verb == kClose;
  const bool cylinder = verb == kPour || (!drawer && (rng() & 1));
  const Eigen::Vector3d object_at(sampleUniform(rng, -0.08, 0.08), sampleUniform(rng, 0.05, 0.15), 0);
  double half_height = 0, half_depth = 0;
  int object = -1, drawer_link = -1;
  if (drawer) {
    BodySpec cab{"drawer", std::make_shared<BodyModel>(loadUrdf(assetPath("objects/drawer.urdf"), true))};
    cab.pose.translation() = object_at + Eigen::Vector3d(0, 0.25, 0);  // its front (and the pulled drawer) near object_at
    object = static_cast<int>(scene->bodies.size());
    drawer_link = cab.model->linkIndex("drawer");
    scene->bodies.push_back(cab);
  } else {
    Eigen::Vector3d size;
    if (cylinder) {
      const double r = sampleUniform(rng, 0.025, 0.04), h = sampleUniform(rng, 0.07, 0.12);
      size = {r, h, 0};
      half_height = h / 2;
      half_depth = r;
    } else {
      size = {sampleUniform(rng, 0.04, 0.07), sampleUniform(rng, 0.04, 0.07), sampleUniform(rng, 0.04, 0.08)};
      half_height = size.z() / 2;
      half_depth = size.y() / 2;
    }
    BodySpec obj{"object", primitiveBody("object", cylinder ? Geometry::Kind::Cylinder : Geometry::Kind::Box, size,
                                         randomColor(rng), false, Eigen::Vector3d::Zero())};
    object = static_cast<int>(scene->bodies.size());
    scene->bodies.push_back(obj);
  }
  static const Eigen::Vector4f kSkins[4] = {{0.95f, 0.8f, 0.68f, 1}, {0.85f, 0.65f, 0.5f, 1}, {0.6f, 0.42f, 0.3f, 1}, {0.4f, 0.27f, 0.2f, 1}};
  const HandModel hand_model = makeHand(kSkins[rng() % 4]);
  BodySpec hand_spec{"hand", hand_model.body};
  hand_spec.roles.assign(hand_model.body->links.size(), LinkRole::Robot);  // hidden by the no-robot view
  const int hand = static_cast<int>(scene->bodies.size());
  scene->bodies.push_back(hand_spec);
  // Surface textures: each visual of the table, the distractors and the object gets a plain,
  // checker, striped or speckled surface, 2-12 cm per repeat.
  for (int b = 0; b < hand; ++b) {
    auto model = std::make_shared<BodyModel>(*scene->bodies[b].model);
    for (LinkModel& l : model->links)
      for (Geometry& g : l.visuals) {
        g.pattern = static_cast<Geometry::Pattern>(rng() % 4);
        g.pattern_period = sampleUniform(rng, 0.02, 0.12);
      }
    scene->bodies[b].model = model;
  }
  return {scene, hand_model, hand, object, drawer_link, drawer, object_at, half_height, half_depth};
}

// How the hand moves in one clip, drawn from `rng` in planManipulation: the grasp pose, the
// object's start pose, the rigid motion applied while in contact, and the approach's start pose.
struct Manipulation {
  Eigen::Isometry3d object_start, grasp, start;  ///< world frame
  double curl = 0.5;                             ///< grip closure in contact, in [0, 1]
  double drawer_from = 0, drawer_to = 0;         ///< drawer joint positions (m) at contact's start and end
  double contact_from = 0.35, contact_to = 1.01; ///< fractions of the clip in contact
  std::function<Eigen::Isometry3d(double)> motion;  ///< s in [0, 1] -> rigid motion in the world frame
};

Manipulation planManipulation(std::mt19937_64& rng, Verb verb, const SynthScene& sc) {
  const std::shared_ptr<Scene>& scene = sc.scene;
  const int object = sc.object;
  const bool drawer = sc.drawer;
  const Eigen::Vector3d& object_at = sc.object_at;
  const double half_height = sc.half_height, half_depth = sc.half_depth;
  // The manipulation: grasp pose G, the object's start pose, and the motion applied while in
  // contact (a rigid motion of hand and object together), per verb.
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), fwd = Eigen::Vector3d::UnitY(), side = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d object_start = Eigen::Isometry3d::Identity();
  object_start.translation() = object_at + Eigen::Vector3d(0, 0, half_height);
  object_start.linear() = Eigen::AngleAxisd(sampleUniform(rng, -0.5, 0.5), up).toRotationMatrix();
  Eigen::Isometry3d grasp;
  double curl = 0.5;
  const double sign = (rng() & 1) ? 1.0 : -1.0;
  std::function<Eigen::Isometry3d(double)> motion;  // s in [0, 1] -> rigid motion in the world frame
  const Eigen::Vector3d top = object_start.translation() + Eigen::Vector3d(0, 0, half_height + 0.02);
  auto translate = [](const Eigen::Vector3d& d) {
    return [d](double s) { return Eigen::Isometry3d(Eigen::Translation3d(s * d)); };
  };
  auto rotateAbout = [](const Eigen::Vector3d& pivot, const Eigen::Vector3d& axis, double angle) {
    return [=](double s) {
      return Eigen::Isometry3d(Eigen::Translation3d(pivot) * Eigen::AngleAxisd(s * angle, axis) * Eigen::Translation3d(-pivot));
    };
  };
  double drawer_from = 0, drawer_to = 0;
  switch (verb) {
    case kPick:
    case kPlace:
      grasp = wristFor(frame(fwd, up), top);
      motion = translate({0, 0, sampleUniform(rng, 0.1, 0.16)});
      break;
    case kPush:
      grasp = wristFor(frame(up, -fwd), object_start.translation() - Eigen::Vector3d(0, half_depth + 0.015, -0.02));
      motion = translate({0, sampleUniform(rng, 0.08, 0.14), 0});
      curl = 0.2;
      break;
    case kSlide:
      grasp = wristFor(frame(fwd, up), top);
      motion = translate({sign * sampleUniform(rng, 0.08, 0.14), 0, 0});
      curl = 0.2;
      break;
    case kTurn:
      grasp = wristFor(frame(fwd, up), top);
      motion = rotateAbout(object_start.translation(), up, sign * sampleUniform(rng, 0.8, 1.5));
      break;
    case kPour: {
      const Eigen::Vector3d at = object_start.translation() - Eigen::Vector3d(half_depth + 0.02, 0, 0);
      grasp = wristFor(frame(fwd, -side), at);
      motion = [=](double s) {
        const Eigen::Isometry3d lift(Eigen::Translation3d(0, 0, 0.08 * std::min(1.0, 2 * s)));
        const double tilt = std::max(0.0, 2 * s - 1) * -1.7;
        const Eigen::Vector3d pivot = object_start.translation() + Eigen::Vector3d(0, 0, 0.08);
        return Eigen::Isometry3d(Eigen::Translation3d(pivot) * Eigen::AngleAxisd(tilt, fwd) * Eigen::Translation3d(-pivot)) * lift;
      };
      curl = 0.6;
      break;
    }
    case kOpen:
    case kClose: {
      const double open = sampleUniform(rng, 0.09, 0.14);
      drawer_from = verb == kOpen ? 0.0 : open;
      drawer_to = verb == kOpen ? open : 0.0;
      const Eigen::Vector3d handle = scene->bodies[object].pose * Eigen::Vector3d(0, -0.14 - drawer_from, 0.09);
      grasp = wristFor(frame(up, fwd), handle + Eigen::Vector3d(0, verb == kOpen ? 0.0 : -0.02, 0));
      motion = translate({0, drawer_from - drawer_to, 0});
      curl = verb == kOpen ? 0.7 : 0.15;
      break;
    }
  }
  // Approach from a start pose a few cm behind and 6-12 cm above, with the fingers open.
  Eigen::Isometry3d start = grasp;
  start.translation() += Eigen::Vector3d(sampleUniform(rng, -0.08, 0.08), -sampleUniform(rng, drawer ? 0.02 : 0.06, drawer ? 0.06 : 0.12),
                                         sampleUniform(rng, 0.06, 0.12));
  const double contact_from = 0.35, contact_to = verb == kPlace ? 0.65 : 1.01;
  return {object_start, grasp, start, curl, drawer_from, drawer_to, contact_from, contact_to, motion};
}

// Renders the clip's frames (with and without the hand when `o.draw_hand`) and the hand's
// keypoints and contact flags into `clip`.
void renderClipFrames(Clip& clip, World& world, Renderer& renderer, const Camera& cam, const RenderOptions& hidden,
                      const RenderOptions& drawn, const SynthScene& sc, const Manipulation& m, Verb verb,
                      const SynthOptions& o) {
  const HandModel& hand_model = sc.hand_model;
  const int hand = sc.hand, object = sc.object, drawer_link = sc.drawer_link;
  const bool drawer = sc.drawer;
  const Eigen::Isometry3d& object_start = m.object_start;
  const Eigen::Isometry3d& grasp = m.grasp;
  const Eigen::Isometry3d& start = m.start;
  const double curl = m.curl, drawer_from = m.drawer_from, drawer_to = m.drawer_to;
  const double contact_from = m.contact_from, contact_to = m.contact_to;
  const auto& motion = m.motion;
  const Eigen::Isometry3d view = cam.view();
  for (int f = 0; f < o.frames; ++f) {
    const double t = static_cast<double>(f) / (o.frames - 1);
    Eigen::Isometry3d wrist;
    double c;
    bool contact;
    Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
    if (verb == kPlace) {
      // Held from the start: lowered onto the table, released, and the hand withdraws.
      const Eigen::Isometry3d lifted = motion(1.0);
      const double s = smooth(t / contact_to);
      moved = lerpPose(lifted, Eigen::Isometry3d::Identity(), s);
      contact = t < contact_to;
      c = contact ? curl : curl * (1 - smooth((t - contact_to) / 0.15));
      wrist = contact ? moved * grasp : lerpPose(grasp, start, smooth((t - contact_to) / (1 - contact_to)));
    } else if (t < contact_from) {
      const double s = smooth(t / contact_from);
      wrist = lerpPose(start, grasp, s);
      c = 0.05 + (curl * 0.5) * s;
      contact = false;
    } else {
      const double s = smooth((t - contact_from) / (1 - contact_from));
      moved = motion(s);
      wrist = moved * grasp;
      c = curl;
      contact = true;
    }
    world.setBasePose(hand, wrist);
    const std::vector<double> q = hand_model.curlAngles(c);
    for (size_t j = 0; j < q.size(); ++j) world.setJointPosition(hand, hand_model.joints[j], q[j]);
    if (drawer) {
      const double s = verb == kPlace ? 0 : (t < contact_from ? 0 : smooth((t - contact_from) / (1 - contact_from)));
      world.setJointPosition(object, drawer_link, drawer_from + s * (drawer_to - drawer_from));
    } else {
      world.setBasePose(object, moved * object_start);
    }
    const cv::Mat no_hand = renderer.rgb(world, cam, hidden);
    if (o.draw_hand) {
      const cv::Mat with_hand = renderer.rgb(world, cam, drawn);
      clip.rgb.insert(clip.rgb.end(), with_hand.datastart, with_hand.dataend);
      clip.rgb_no_hand.insert(clip.rgb_no_hand.end(), no_hand.datastart, no_hand.dataend);
    } else {
      clip.rgb.insert(clip.rgb.end(), no_hand.datastart, no_hand.dataend);
    }
    for (const HandKeypoint& k : hand_model.keypoints) {
      const Eigen::Vector3d gl = view * (world.linkPose(hand, k.link) * k.offset);
      // OpenGL camera (x right, y up, looking along -z) to OpenCV (x right, y down, along +z).
      clip.points.push_back(float(gl.x()));
      clip.points.push_back(float(-gl.y()));
      clip.points.push_back(float(-gl.z()));
    }
    clip.contact.push_back(contact ? 1 : 0);
  }
}

}  // namespace

Clip makeSynthClip(uint64_t seed, int verb_class, const SynthOptions& o) {
  if (verb_class < 0 || verb_class >= static_cast<int>(synthVerbs().size()))
    throw std::invalid_argument("synthetic verb class " + std::to_string(verb_class) + " out of range");
  if (o.frames < 2 || o.size < 8) throw std::invalid_argument("synthetic clips need at least 2 frames of 8 pixels");
  std::mt19937_64 rng(seed);
  const Verb verb = static_cast<Verb>(verb_class);
  // The draws from `rng` in this order: the scene, the camera, the manipulation, the lighting.
  const SynthScene sc = makeSynthScene(rng, verb);
  const Eigen::Vector3d& object_at = sc.object_at;
  World world(sc.scene);
  Renderer renderer(sc.scene);

  Camera cam;
  cam.name = "head";
  // A head camera 0.4-0.5 m from the work area, looking down at it (the egocentric view).
  cam.eye = Eigen::Vector3d(object_at.x() * 0.5 + sampleUniform(rng, -0.06, 0.06), object_at.y() - sampleUniform(rng, 0.3, 0.4),
                            sampleUniform(rng, 0.28, 0.38));
  cam.target = Eigen::Vector3d(object_at.x() + sampleUniform(rng, -0.03, 0.03), object_at.y() + 0.02, 0.05);
  cam.fovy_deg = sampleUniform(rng, 50, 62);
  const Manipulation m = planManipulation(rng, verb, sc);

  Clip clip;
  clip.id = "synth_" + std::to_string(seed);
  clip.verb = synthVerbs()[verb_class];
  clip.verb_class = verb_class;
  clip.source = "synthetic:seed " + std::to_string(seed);
  clip.fps = o.fps;
  clip.frames = o.frames;
  clip.height = clip.width = o.size;
  clip.keypoints = synthKeypoints();
  clip.fy = clip.fx = 0.5 * o.size / std::tan(cam.fovy_deg * M_PI / 360.0);
  clip.cx = clip.cy = 0.5 * o.size;
  RenderOptions hidden, drawn;
  hidden.lighting = drawn.lighting = sampleLighting(rng);
  hidden.view = View::NoRobot;
  hidden.width = hidden.height = drawn.width = drawn.height = o.size;
  renderClipFrames(clip, world, renderer, cam, hidden, drawn, sc, m, verb, o);
  clip.validate(clip.id);
  return clip;
}

}  // namespace mb
