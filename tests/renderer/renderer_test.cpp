// Tests of the offscreen renderer on a scene built in code: a floor, a fixed three-link "robot"
// (two Robot links and an EndEffector link) and a small mesh block.

#include "envs/renderer/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>

namespace mb {
namespace {

constexpr int kFloor = 0, kRobot = 1, kBlock = 2;           // body indices
constexpr int kRobotBase = 0, kRobotArm = 1, kRobotEE = 2;  // link indices of the robot

Geometry box(const Eigen::Vector3d& size, const Eigen::Vector3d& at, const Eigen::Vector4f& rgba) {
  Geometry g;
  g.kind = Geometry::Kind::Box;
  g.size = size;
  g.origin.translation() = at;
  g.rgba = rgba;
  return g;
}

LinkModel link(const std::string& name, int parent) {
  LinkModel l;
  l.name = name;
  l.parent = parent;
  l.mass = 0.5;
  l.inertia = Eigen::Vector3d::Constant(1e-3);
  return l;
}

std::shared_ptr<Scene> makeScene() {
  auto scene = std::make_shared<Scene>();

  // Floor: 2 m x 2 m slab whose top face is the plane z = 0.
  auto floor = std::make_shared<BodyModel>();
  floor->name = "floor";
  floor->links.push_back(link("floor", -1));
  floor->links[0].visuals.push_back(box({2, 2, 0.1}, {0, 0, -0.05}, {0.45f, 0.45f, 0.5f, 1}));
  floor->links[0].collisions = floor->links[0].visuals;
  BodySpec floor_spec;
  floor_spec.name = "floor";
  floor_spec.model = floor;
  scene->bodies.push_back(floor_spec);

  // Robot: a blue cylinder column, a green arm on a revolute joint about z, a yellow sphere tip.
  auto robot = std::make_shared<BodyModel>();
  robot->name = "robot";
  robot->links.push_back(link("base", -1));
  Geometry column;
  column.kind = Geometry::Kind::Cylinder;
  column.size = {0.05, 0.3, 0};
  column.origin.translation() = Eigen::Vector3d(0, 0, 0.15);
  column.rgba = {0.1f, 0.2f, 0.9f, 1};
  robot->links[0].visuals.push_back(column);
  LinkModel arm = link("arm", 0);
  arm.joint = JointType::Revolute;
  arm.parent_to_joint.translation() = Eigen::Vector3d(0, 0, 0.3);
  arm.axis = Eigen::Vector3d::UnitZ();
  arm.lower = -3;
  arm.upper = 3;
  arm.visuals.push_back(box({0.3, 0.05, 0.05}, {0.15, 0, 0}, {0.1f, 0.8f, 0.2f, 1}));
  robot->links.push_back(arm);
  LinkModel tip = link("tip", 1);
  tip.parent_to_joint.translation() = Eigen::Vector3d(0.3, 0, 0);
  Geometry sphere;
  sphere.kind = Geometry::Kind::Sphere;
  sphere.size = {0.05, 0, 0};
  sphere.rgba = {0.95f, 0.85f, 0.1f, 1};
  tip.visuals.push_back(sphere);
  robot->links.push_back(tip);
  BodySpec robot_spec;
  robot_spec.name = "robot";
  robot_spec.model = robot;
  robot_spec.roles = {LinkRole::Robot, LinkRole::Robot, LinkRole::EndEffector};
  robot_spec.collides = {false, false, false};
  scene->bodies.push_back(robot_spec);

  // Block: a square pyramid mesh (vertices, per-vertex normals, triangles) resting on the floor.
  auto block = std::make_shared<BodyModel>();
  block->name = "block";
  block->links.push_back(link("block", -1));
  Geometry pyramid;
  pyramid.kind = Geometry::Kind::Mesh;
  pyramid.mesh_file = "pyramid (test)";
  pyramid.vertices = {{-0.05f, -0.05f, 0}, {0.05f, -0.05f, 0}, {0.05f, 0.05f, 0}, {-0.05f, 0.05f, 0}, {0, 0, 0.1f}};
  for (const auto& v : pyramid.vertices) pyramid.normals.push_back((v - Eigen::Vector3f(0, 0, 0.03f)).normalized());
  pyramid.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 2, 1}, {0, 3, 2}};
  pyramid.rgba = {0.8f, 0.3f, 0.6f, 1};
  block->links[0].visuals.push_back(pyramid);
  BodySpec block_spec;
  block_spec.name = "block";
  block_spec.model = block;
  block_spec.pose.translation() = Eigen::Vector3d(0.25, -0.25, 0);
  block_spec.collides = {false};
  scene->bodies.push_back(block_spec);
  return scene;
}

Camera frontCamera() {
  Camera c;
  c.name = "front";
  c.eye = {1.1, -0.9, 0.8};
  c.target = {0.1, 0, 0.2};
  c.fovy_deg = 45;
  return c;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && a.isContinuous() && b.isContinuous() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

struct RendererTest : ::testing::Test {
  std::shared_ptr<Scene> scene = makeScene();
  World world{scene};
  Renderer renderer{scene};
  Camera camera = frontCamera();
  RenderOptions options;

  void SetUp() override { world.setJointPosition(kRobot, kRobotArm, 0.6); }
  Eigen::Vector3d tipCenter() const { return world.linkPose(kRobot, kRobotEE).translation(); }
};

TEST_F(RendererTest, ImageSizesAndTypes) {
  cv::Mat rgb = renderer.rgb(world, camera, options);
  EXPECT_EQ(rgb.rows, 224);
  EXPECT_EQ(rgb.cols, 224);
  EXPECT_EQ(rgb.type(), CV_8UC3);
  RenderOptions small = options;
  small.width = 160;
  small.height = 120;
  EXPECT_EQ(renderer.rgb(world, camera, small).size(), cv::Size(160, 120));
  cv::Mat depth = renderer.depth(world, camera, small);
  EXPECT_EQ(depth.size(), cv::Size(160, 120));
  EXPECT_EQ(depth.type(), CV_32FC1);
  cv::Mat seg = renderer.segmentation(world, camera, small);
  EXPECT_EQ(seg.size(), cv::Size(160, 120));
  EXPECT_EQ(seg.type(), CV_32SC2);
  // Back to the first size: same bytes as before the size changes.
  EXPECT_TRUE(sameBytes(renderer.rgb(world, camera, options), rgb));
  RenderOptions bad = options;
  bad.width = 0;
  EXPECT_THROW(renderer.rgb(world, camera, bad), std::invalid_argument);
}

TEST_F(RendererTest, SeesEveryBodyAndColors) {
  cv::Mat seg = renderer.segmentation(world, camera, options);
  std::set<std::pair<int, int>> seen;
  for (int r = 0; r < seg.rows; ++r)
    for (int c = 0; c < seg.cols; ++c) seen.insert({seg.at<cv::Vec2i>(r, c)[0], seg.at<cv::Vec2i>(r, c)[1]});
  const std::set<std::pair<int, int>> expected = {{-1, -1},          {kFloor, 0},      {kRobot, kRobotBase},
                                                  {kRobot, kRobotArm}, {kRobot, kRobotEE}, {kBlock, 0}};
  EXPECT_EQ(seen, expected);
  // The tip center pixel belongs to the end effector and is rendered yellowish (lit material).
  const Eigen::Vector3d px = camera.project(tipCenter(), options.width, options.height);
  const int u = int(std::floor(px.x())), v = int(std::floor(px.y()));
  EXPECT_EQ(seg.at<cv::Vec2i>(v, u), cv::Vec2i(kRobot, kRobotEE));
  const cv::Vec3b tip = renderer.rgb(world, camera, options).at<cv::Vec3b>(v, u);
  EXPECT_GT(tip[0], 2 * tip[2]);
  EXPECT_GT(tip[1], 2 * tip[2]);
  // Background pixels are the neutral grey.
  ASSERT_EQ(seg.at<cv::Vec2i>(0, 0), cv::Vec2i(-1, -1));
  EXPECT_EQ(renderer.rgb(world, camera, options).at<cv::Vec3b>(0, 0), cv::Vec3b(153, 153, 153));
}

TEST_F(RendererTest, SameStateGivesIdenticalBytes) {
  const cv::Mat rgb1 = renderer.rgb(world, camera, options, {tipCenter()});
  const cv::Mat depth1 = renderer.depth(world, camera, options);
  const cv::Mat seg1 = renderer.segmentation(world, camera, options);
  EXPECT_TRUE(sameBytes(renderer.rgb(world, camera, options, {tipCenter()}), rgb1));
  EXPECT_TRUE(sameBytes(renderer.depth(world, camera, options), depth1));
  EXPECT_TRUE(sameBytes(renderer.segmentation(world, camera, options), seg1));
  // A second renderer, and a world restored from the state, give the same bytes too.
  Renderer other(scene);
  World restored(scene);
  restored.setState(world.state());
  EXPECT_TRUE(sameBytes(other.rgb(restored, camera, options, {tipCenter()}), rgb1));
  EXPECT_TRUE(sameBytes(other.depth(restored, camera, options), depth1));
  EXPECT_TRUE(sameBytes(other.segmentation(restored, camera, options), seg1));
  // A different state gives a different image.
  world.setJointPosition(kRobot, kRobotArm, -0.4);
  EXPECT_FALSE(sameBytes(renderer.rgb(world, camera, options), rgb1));
}

TEST_F(RendererTest, LightingChangesColorsOnly) {
  const cv::Mat base = renderer.rgb(world, camera, options);
  const cv::Mat depth = renderer.depth(world, camera, options);
  const cv::Mat seg = renderer.segmentation(world, camera, options);
  RenderOptions dim = options;
  dim.lighting.key = {0.2f, 0.2f, 0.2f};
  dim.lighting.fill = {0.1f, 0.1f, 0.1f};
  dim.lighting.ambient = {0.1f, 0.1f, 0.1f};
  dim.lighting.background = {0.2f, 0.4f, 0.6f};
  const cv::Mat dark = renderer.rgb(world, camera, dim);
  // The floor in the image center gets darker; the background takes the new color.
  const cv::Vec3b a = base.at<cv::Vec3b>(base.rows * 3 / 4, base.cols / 2), b = dark.at<cv::Vec3b>(dark.rows * 3 / 4, dark.cols / 2);
  for (int c = 0; c < 3; ++c) EXPECT_LT(b[c] + 20, a[c]) << "channel " << c;
  EXPECT_EQ(dark.at<cv::Vec3b>(0, 0), cv::Vec3b(51, 102, 153));
  // A key light from the side changes the shading; depth and segmentation ignore lighting.
  RenderOptions side = options;
  side.lighting.key_direction = {-1.0f, 0.2f, 0.1f};
  EXPECT_FALSE(sameBytes(renderer.rgb(world, camera, side), base));
  EXPECT_TRUE(sameBytes(renderer.depth(world, camera, dim), depth));
  EXPECT_TRUE(sameBytes(renderer.segmentation(world, camera, dim), seg));
  // Back to the defaults: the same bytes as before.
  EXPECT_TRUE(sameBytes(renderer.rgb(world, camera, options), base));
}

TEST(Renderer, SurfacePatternsShowInColorOnly) {
  auto plain = makeScene();
  auto patterned = makeScene();
  auto floor = std::make_shared<BodyModel>(*patterned->bodies[kFloor].model);
  floor->links[0].visuals[0].pattern = Geometry::Pattern::Checker;
  floor->links[0].visuals[0].pattern_period = 0.2;
  patterned->bodies[kFloor].model = floor;
  World w1(plain), w2(patterned);
  Renderer r1(plain), r2(patterned);
  const Camera camera = frontCamera();
  RenderOptions o;
  const cv::Mat a = r1.rgb(w1, camera, o), b = r2.rgb(w2, camera, o);
  EXPECT_TRUE(sameBytes(r1.segmentation(w1, camera, o), r2.segmentation(w2, camera, o)));
  EXPECT_TRUE(sameBytes(r1.depth(w1, camera, o), r2.depth(w2, camera, o)));
  // Floor pixels: plain ones stay within a few levels of their neighbours, the checker gives two
  // levels 0.62 apart; pixels of the other bodies are unchanged.
  const cv::Mat seg = r1.segmentation(w1, camera, o);
  int floor_pixels = 0, darker = 0, other_changed = 0;
  for (int r = 0; r < a.rows; ++r)
    for (int c = 0; c < a.cols; ++c) {
      const cv::Vec2i id = seg.at<cv::Vec2i>(r, c);
      const cv::Vec3b pa = a.at<cv::Vec3b>(r, c), pb = b.at<cv::Vec3b>(r, c);
      if (id[0] == kFloor) {
        ++floor_pixels;
        if (pb[1] + 10 < pa[1]) ++darker;
      } else if (pa != pb) {
        ++other_changed;
      }
    }
  ASSERT_GT(floor_pixels, 1000);
  EXPECT_GT(darker, floor_pixels / 5);
  EXPECT_LT(darker, floor_pixels * 4 / 5);
  EXPECT_EQ(other_changed, 0);
  // Patterned images are deterministic too.
  EXPECT_TRUE(sameBytes(r2.rgb(w2, camera, o), b));
}

TEST_F(RendererTest, NoRobotHidesRobotLinksOnly) {
  RenderOptions hidden = options;
  hidden.view = View::NoRobot;
  const cv::Mat seg_full = renderer.segmentation(world, camera, options);
  const cv::Mat seg = renderer.segmentation(world, camera, hidden);
  const cv::Mat rgb_full = renderer.rgb(world, camera, options), rgb = renderer.rgb(world, camera, hidden);
  const cv::Mat depth_full = renderer.depth(world, camera, options), depth = renderer.depth(world, camera, hidden);
  int robot_full = 0, robot_hidden = 0, ee_full = 0, ee_hidden = 0, uncovered = 0;
  for (int r = 0; r < seg.rows; ++r) {
    for (int c = 0; c < seg.cols; ++c) {
      const cv::Vec2i f = seg_full.at<cv::Vec2i>(r, c), h = seg.at<cv::Vec2i>(r, c);
      const bool robot_f = f[0] == kRobot && f[1] != kRobotEE;
      robot_full += robot_f;
      robot_hidden += h[0] == kRobot && h[1] != kRobotEE;
      ee_full += f == cv::Vec2i(kRobot, kRobotEE);
      ee_hidden += h == cv::Vec2i(kRobot, kRobotEE);
      if (robot_f) {
        ++uncovered;
        continue;
      }
      // Away from the hidden links all three images are unchanged.
      ASSERT_EQ(f, h) << r << "," << c;
      ASSERT_EQ(rgb_full.at<cv::Vec3b>(r, c), rgb.at<cv::Vec3b>(r, c)) << r << "," << c;
      ASSERT_EQ(depth_full.at<float>(r, c), depth.at<float>(r, c)) << r << "," << c;
    }
  }
  EXPECT_GT(robot_full, 200);
  EXPECT_EQ(robot_hidden, 0);
  EXPECT_GT(ee_full, 50);
  EXPECT_GE(ee_hidden, ee_full);  // the tip stays, and may show more where the arm covered it
  EXPECT_GT(uncovered, 0);
  EXPECT_FALSE(sameBytes(rgb_full, rgb));
  EXPECT_FALSE(sameBytes(depth_full, depth));
}

TEST_F(RendererTest, MarkerIsARedDiskAtTheProjectedPoint) {
  options.marker = true;
  const Eigen::Vector3d p = tipCenter();
  const cv::Mat plain = renderer.rgb(world, camera, options);  // no marker points: nothing drawn
  const cv::Mat marked = renderer.rgb(world, camera, options, {p});
  const Eigen::Vector3d px = camera.project(p, options.width, options.height);
  ASSERT_GT(px.z(), 0);
  const int u = int(std::floor(px.x())), v = int(std::floor(px.y()));
  EXPECT_EQ(marked.at<cv::Vec3b>(v, u), cv::Vec3b(255, 0, 0));
  EXPECT_NE(plain.at<cv::Vec3b>(v, u), cv::Vec3b(255, 0, 0));
  auto countRed = [](const cv::Mat& m) {
    int n = 0;
    for (int r = 0; r < m.rows; ++r)
      for (int c = 0; c < m.cols; ++c) n += m.at<cv::Vec3b>(r, c) == cv::Vec3b(255, 0, 0);
    return n;
  };
  EXPECT_EQ(countRed(plain), 0);
  const int red = countRed(marked);  // radius 5 px disk: about pi 5^2
  EXPECT_GT(red, 60);
  EXPECT_LT(red, 130);
  // Every red pixel lies within the radius of the center.
  for (int r = 0; r < marked.rows; ++r)
    for (int c = 0; c < marked.cols; ++c)
      if (marked.at<cv::Vec3b>(r, c) == cv::Vec3b(255, 0, 0)) {
        EXPECT_LE(std::hypot(r - v, c - u), 5.5);
      }
  // Off: nothing drawn. Scaled: twice the height, twice the radius. Behind the camera: skipped.
  options.marker = false;
  EXPECT_TRUE(sameBytes(renderer.rgb(world, camera, options, {p}), plain));
  options.marker = true;
  RenderOptions big = options;
  big.width = big.height = 448;
  const int red_big = countRed(renderer.rgb(world, camera, big, {p}));
  EXPECT_GT(red_big, 3.2 * red);
  EXPECT_LT(red_big, 4.8 * red);
  const Eigen::Vector3d behind = camera.eye + (camera.eye - camera.target);
  EXPECT_TRUE(sameBytes(renderer.rgb(world, camera, options, {behind}), plain));
}

// Distance along the view axis from the camera to the plane z = 0 through pixel (u, v)'s center.
double planeDepth(const Camera& camera, int u, int v, int width, int height) {
  const double f = 1.0 / std::tan(0.5 * camera.fovy_deg * M_PI / 180.0);
  const double aspect = double(width) / height;
  const double ndc_x = (u + 0.5) / width * 2 - 1, ndc_y = 1 - (v + 0.5) / height * 2;
  const Eigen::Vector3d ray_cam(ndc_x * aspect / f, ndc_y / f, -1);  // unit depth along the axis
  const Eigen::Vector3d ray = camera.view().linear().transpose() * ray_cam;
  return -camera.eye.z() / ray.z();
}

TEST_F(RendererTest, DepthOfTheFloorPlane) {
  // Straight down onto an empty part of the floor: constant depth = camera height.
  Camera down;
  down.eye = {-0.55, -0.55, 1.5};  // sees x, y in [-0.95, -0.15]: floor only
  down.target = {-0.55, -0.55, 0};
  down.up = {0, 1, 0};
  down.fovy_deg = 30;
  cv::Mat depth = renderer.depth(world, down, options);
  double max_error = 0;
  for (int r = 0; r < depth.rows; ++r)
    for (int c = 0; c < depth.cols; ++c) max_error = std::max(max_error, std::abs(depth.at<float>(r, c) - 1.5));
  EXPECT_LT(max_error, 0.003);

  // Oblique view: floor pixels match the ray-plane intersection; background is exactly `far`.
  RenderOptions wide = options;
  wide.width = 200;
  wide.height = 150;
  Camera oblique;
  oblique.eye = {-1.5, -0.3, 0.6};
  oblique.target = {0.5, 0.2, 0};
  oblique.far = 8;
  depth = renderer.depth(world, oblique, wide);
  const cv::Mat seg = renderer.segmentation(world, oblique, wide);
  int floor_pixels = 0, background = 0;
  max_error = 0;
  for (int r = 1; r + 1 < depth.rows; ++r) {
    for (int c = 1; c + 1 < depth.cols; ++c) {
      const cv::Vec2i s = seg.at<cv::Vec2i>(r, c);
      if (s == cv::Vec2i(-1, -1)) {
        ++background;
        EXPECT_EQ(depth.at<float>(r, c), 8.0f);
        continue;
      }
      if (s != cv::Vec2i(kFloor, 0)) continue;
      bool interior = true;  // skip silhouette pixels, where the top face meets another surface
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) interior &= seg.at<cv::Vec2i>(r + dr, c + dc) == s;
      if (!interior) continue;
      ++floor_pixels;
      max_error = std::max(max_error, std::abs(depth.at<float>(r, c) - planeDepth(oblique, c, r, wide.width, wide.height)));
    }
  }
  EXPECT_GT(floor_pixels, 5000);
  EXPECT_GT(background, 1000);
  EXPECT_LT(max_error, 0.004);
}

TEST_F(RendererTest, RenderingDoesNotChangeThePhysics) {
  World twin(scene);
  twin.setJointPosition(kRobot, kRobotArm, 0.6);
  const uint64_t before = world.state().hash();
  ASSERT_EQ(twin.state().hash(), before);
  options.marker = true;
  renderer.rgb(world, camera, options, {tipCenter()});
  renderer.depth(world, camera, options);
  renderer.segmentation(world, camera, options);
  options.view = View::NoRobot;
  renderer.rgb(world, camera, options, {tipCenter()});
  EXPECT_EQ(world.state().hash(), before);
  world.step(20);
  twin.step(20);
  EXPECT_EQ(world.state().hash(), twin.state().hash());
}

TEST(Renderer, OpenAndInsideOutMeshesShowFromEverySide) {
  // Back faces are culled only for closed, outward-wound surfaces: an open sheet must show from
  // both sides and an inside-out (inward-wound) pyramid from outside.
  auto scene = std::make_shared<Scene>();
  auto body = std::make_shared<BodyModel>();
  body->links.push_back(link("sheet", -1));
  Geometry sheet;
  sheet.kind = Geometry::Kind::Mesh;
  sheet.vertices = {{-0.2f, -0.2f, 0}, {0.2f, -0.2f, 0}, {0.2f, 0.2f, 0}, {-0.2f, 0.2f, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};  // no normals: face normals are used
  body->links[0].visuals.push_back(sheet);
  Geometry inside_out;
  inside_out.kind = Geometry::Kind::Mesh;
  inside_out.vertices = {{-0.1f, -0.1f, 0}, {0.1f, -0.1f, 0}, {0.1f, 0.1f, 0}, {-0.1f, 0.1f, 0}, {0, 0, 0.2f}};
  inside_out.triangles = {{0, 4, 1}, {1, 4, 2}, {2, 4, 3}, {3, 4, 0}, {0, 1, 2}, {0, 2, 3}};
  inside_out.origin.translation() = Eigen::Vector3d(1, 0, 0);
  body->links[0].visuals.push_back(inside_out);
  BodySpec spec;
  spec.name = "sheets";
  spec.model = body;
  spec.collides = {false};
  scene->bodies.push_back(spec);
  World world(scene);
  Renderer renderer(scene);
  RenderOptions options;
  auto coverage = [&](const Camera& camera) {
    const cv::Mat seg = renderer.segmentation(world, camera, options);
    int n = 0;
    for (int r = 0; r < seg.rows; ++r)
      for (int c = 0; c < seg.cols; ++c) n += seg.at<cv::Vec2i>(r, c)[0] == 0;
    return n;
  };
  Camera above, below, side;
  above.eye = {0, 0, 1};
  below.eye = {0, 0, -1};
  above.target = below.target = {0, 0, 0};
  above.up = below.up = {0, 1, 0};
  side.eye = {1, -1, 0.5};
  side.target = {1, 0, 0.05};
  EXPECT_GT(coverage(above), 5000);
  EXPECT_EQ(coverage(below), coverage(above));
  EXPECT_GT(coverage(side), 1000);
  // Lit from both sides: the underside is not black.
  const cv::Vec3b under = renderer.rgb(world, below, options).at<cv::Vec3b>(112, 112);
  EXPECT_GT(under[0] + under[1] + under[2], 100);
}

TEST(Camera, ViewAndProjectAgree) {
  const Camera c = frontCamera();
  const Eigen::Isometry3d view = c.view();
  EXPECT_LT((view * c.eye).norm(), 1e-12);
  const Eigen::Vector3d t = view * c.target;  // straight ahead along -z
  EXPECT_NEAR(t.x(), 0, 1e-12);
  EXPECT_NEAR(t.y(), 0, 1e-12);
  EXPECT_NEAR(t.z(), -(c.target - c.eye).norm(), 1e-12);
  const Eigen::Vector3d px = c.project(c.target, 200, 100);
  EXPECT_NEAR(px.x(), 100, 1e-9);
  EXPECT_NEAR(px.y(), 50, 1e-9);
  EXPECT_NEAR(px.z(), (c.target - c.eye).norm(), 1e-12);
  // World up projects upwards in the image (smaller y); behind the camera has negative depth.
  EXPECT_LT(c.project(c.target + Eigen::Vector3d(0, 0, 0.1), 200, 100).y(), 50);
  EXPECT_LT(c.project(c.eye + (c.eye - c.target), 200, 100).z(), 0);
  // Up parallel to the view direction still gives a rotation.
  Camera down;
  down.eye = {0, 0, 2};
  down.target = {0, 0, 0};
  EXPECT_NEAR(std::abs(down.view().linear().determinant()), 1, 1e-12);
  Camera degenerate;
  degenerate.target = degenerate.eye;
  EXPECT_THROW(degenerate.view(), std::invalid_argument);
}

TEST(View, ParseAndName) {
  EXPECT_EQ(parseView("full"), View::Full);
  EXPECT_EQ(parseView("no-robot"), View::NoRobot);
  EXPECT_EQ(viewName(View::Full), "full");
  EXPECT_EQ(viewName(View::NoRobot), "no-robot");
  EXPECT_EQ(parseView(viewName(View::NoRobot)), View::NoRobot);
  try {
    parseView("bogus");
    FAIL() << "parseView accepted 'bogus'";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bogus"), std::string::npos) << what;
    EXPECT_NE(what.find("full"), std::string::npos) << what;
    EXPECT_NE(what.find("no-robot"), std::string::npos) << what;
  }
}

TEST(Renderer, ConcurrentRenderersMatchSequentialOnes) {
  auto scene = makeScene();
  World world_a(scene), world_b(scene);
  world_a.setJointPosition(kRobot, kRobotArm, 0.3);
  world_b.setJointPosition(kRobot, kRobotArm, -0.8);
  const Camera camera = frontCamera();
  RenderOptions options;
  Renderer ra(scene), rb(scene);
  const cv::Mat ref_a = ra.rgb(world_a, camera, options), ref_b = rb.rgb(world_b, camera, options);
  ASSERT_FALSE(sameBytes(ref_a, ref_b));
  bool ok_a = true, ok_b = true;
  std::thread ta([&] {
    for (int i = 0; i < 30; ++i) ok_a &= sameBytes(ra.rgb(world_a, camera, options), ref_a);
  });
  std::thread tb([&] {
    for (int i = 0; i < 30; ++i) ok_b &= sameBytes(rb.rgb(world_b, camera, options), ref_b);
  });
  ta.join();
  tb.join();
  EXPECT_TRUE(ok_a);
  EXPECT_TRUE(ok_b);
  // A renderer used by one thread and then another keeps working.
  cv::Mat from_thread;
  std::thread([&] { from_thread = ra.rgb(world_a, camera, options); }).join();
  EXPECT_TRUE(sameBytes(from_thread, ref_a));
  EXPECT_TRUE(sameBytes(ra.rgb(world_a, camera, options), ref_a));
}

// Writes the bytes of one rgb, depth and segmentation image to $MB_RENDERER_DUMP; run as a child
// process by ImagesDoNotDependOnLlvmpipeThreads (skipped otherwise).
TEST(RendererDump, WriteImages) {
  const char* path = std::getenv("MB_RENDERER_DUMP");
  if (!path) GTEST_SKIP() << "only run as a child of ImagesDoNotDependOnLlvmpipeThreads";
  auto scene = makeScene();
  World world(scene);
  world.setJointPosition(kRobot, kRobotArm, 0.6);
  Renderer renderer(scene);
  RenderOptions options;
  options.marker = true;
  std::ofstream out(path, std::ios::binary);
  for (const cv::Mat& m : {renderer.rgb(world, frontCamera(), options, {world.linkPose(kRobot, kRobotEE).translation()}),
                           renderer.depth(world, frontCamera(), options),
                           renderer.segmentation(world, frontCamera(), options)})
    out.write(reinterpret_cast<const char*>(m.data), std::streamsize(m.total() * m.elemSize()));
  ASSERT_TRUE(out.good());
}

TEST(Renderer, ImagesDoNotDependOnLlvmpipeThreads) {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  ASSERT_GT(n, 0);
  exe[n] = 0;
  const std::string base = ::testing::TempDir() + "mb_renderer_dump_" + std::to_string(getpid()) + "_";
  std::string bytes[3];
  const int threads[3] = {1, 2, 4};
  for (int i = 0; i < 3; ++i) {
    const std::string file = base + std::to_string(threads[i]);
    const std::string cmd = "LP_NUM_THREADS=" + std::to_string(threads[i]) + " MB_RENDERER_DUMP='" + file + "' '" +
                            exe + "' --gtest_filter=RendererDump.WriteImages > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(file, std::ios::binary);
    bytes[i].assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    std::remove(file.c_str());
  }
  EXPECT_EQ(bytes[0].size(), size_t(224 * 224 * (3 + 4 + 8)));
  EXPECT_TRUE(bytes[0] == bytes[1]);
  EXPECT_TRUE(bytes[0] == bytes[2]);
}

}  // namespace
}  // namespace mb
