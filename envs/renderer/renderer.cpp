#include "envs/renderer/renderer.h"

#include <GL/osmesa.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace mb {

namespace {

// OSMesa keeps process-wide state (the llvmpipe screen, drawables); context creation, destruction
// and binding are serialized. Drawing itself runs outside the lock.
std::mutex& osmesaMutex() {
  static std::mutex m;
  return m;
}

// Tessellation of the analytic shapes (triangles per shape: sphere 2 * kSphereSlices *
// (kSphereStacks - 1), cylinder 4 * kCylinderSlices). 24 segments keep a silhouette within 0.9 %
// of the radius of the true circle.
constexpr int kSphereSlices = 24;
constexpr int kSphereStacks = 16;
constexpr int kCylinderSlices = 24;

// Specular terms of the light rig (its directions, diffuse and ambient terms and the background
// are RenderOptions::lighting).
constexpr float kKeySpecular[4] = {0.35f, 0.35f, 0.35f, 1.0f};
constexpr float kFillSpecular[4] = {0.0f, 0.0f, 0.0f, 1.0f};
constexpr float kMaterialSpecular[4] = {0.25f, 0.25f, 0.25f, 1.0f};
constexpr float kMaterialShininess = 24.0f;

// Emits one vertex with its normal (inside glBegin(GL_TRIANGLES)).
void vertex(const Eigen::Vector3d& n, const Eigen::Vector3d& p) {
  glNormal3d(n.x(), n.y(), n.z());
  glVertex3d(p.x(), p.y(), p.z());
}

// Box centered at the origin with full extents `size` (m); counter-clockwise seen from outside.
void emitBox(const Eigen::Vector3d& size) {
  const Eigen::Vector3d h = 0.5 * size;
  for (int a = 0; a < 3; ++a) {
    const int ua = (a + 1) % 3, va = (a + 2) % 3;  // e_ua x e_va = e_a
    for (double s : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[a] = s;
      auto corner = [&](double du, double dv) {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        p[a] = s * h[a];
        p[ua] = du * h[ua];
        p[va] = dv * h[va];
        return p;
      };
      std::array<Eigen::Vector3d, 4> q = {corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)};
      if (s < 0) std::swap(q[1], q[3]);
      for (int k : {0, 1, 2, 0, 2, 3}) vertex(n, q[k]);
    }
  }
}

// Sphere of radius r centered at the origin, smooth normals.
void emitSphere(double r) {
  auto dir = [](int stack, int slice) {
    const double theta = M_PI * stack / kSphereStacks;       // from +z
    const double phi = 2.0 * M_PI * slice / kSphereSlices;   // around z
    return Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  for (int i = 0; i < kSphereStacks; ++i) {
    for (int j = 0; j < kSphereSlices; ++j) {
      // theta-hat x phi-hat = r-hat: this order is counter-clockwise seen from outside.
      const Eigen::Vector3d a = dir(i, j), b = dir(i + 1, j), c = dir(i + 1, j + 1), d = dir(i, j + 1);
      if (i + 1 < kSphereStacks) {
        vertex(a, r * a); vertex(b, r * b); vertex(c, r * c);
      }
      if (i > 0) {
        vertex(a, r * a); vertex(c, r * c); vertex(d, r * d);
      }
    }
  }
}

// Cylinder of radius r and length `length` along z, centered at the origin, with caps.
void emitCylinder(double r, double length) {
  const double z1 = 0.5 * length, z0 = -z1;
  for (int j = 0; j < kCylinderSlices; ++j) {
    const double p0 = 2.0 * M_PI * j / kCylinderSlices, p1 = 2.0 * M_PI * (j + 1) / kCylinderSlices;
    const Eigen::Vector3d n0(std::cos(p0), std::sin(p0), 0), n1(std::cos(p1), std::sin(p1), 0);
    const Eigen::Vector3d b0 = r * n0 + Eigen::Vector3d(0, 0, z0), b1 = r * n1 + Eigen::Vector3d(0, 0, z0);
    const Eigen::Vector3d t0 = r * n0 + Eigen::Vector3d(0, 0, z1), t1 = r * n1 + Eigen::Vector3d(0, 0, z1);
    vertex(n0, b0); vertex(n1, b1); vertex(n1, t1);
    vertex(n0, b0); vertex(n1, t1); vertex(n0, t0);
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    vertex(up, Eigen::Vector3d(0, 0, z1)); vertex(up, t0); vertex(up, t1);
    vertex(-up, Eigen::Vector3d(0, 0, z0)); vertex(-up, b1); vertex(-up, b0);
  }
}

// Triangle mesh: per-vertex normals when the mesh has one per vertex, face normals otherwise.
void emitMesh(const Geometry& g) {
  const bool smooth = g.normals.size() == g.vertices.size();
  const int nv = static_cast<int>(g.vertices.size());
  for (const Eigen::Vector3i& t : g.triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= nv)
      throw std::runtime_error("renderer: mesh '" + g.mesh_file + "' has a triangle index out of range");
    const Eigen::Vector3d p[3] = {g.vertices[t[0]].cast<double>(), g.vertices[t[1]].cast<double>(),
                                  g.vertices[t[2]].cast<double>()};
    Eigen::Vector3d face = (p[1] - p[0]).cross(p[2] - p[0]);
    face = face.norm() > 0 ? Eigen::Vector3d(face.normalized()) : Eigen::Vector3d::UnitZ();
    for (int k = 0; k < 3; ++k) vertex(smooth ? Eigen::Vector3d(g.normals[t[k]].cast<double>()) : face, p[k]);
  }
}

// Whether back faces of `g` can be culled: the analytic shapes always; a mesh when its surface is
// closed and wound counter-clockwise seen from outside. Closed: vertices are matched by position
// and every directed edge a->b occurs as often as b->a (this admits meshes made of several closed
// parts that touch, e.g. capsules sharing an end point). Outward: the signed volume of every
// connected part is positive.
bool closedOutward(const Geometry& g) {
  if (g.kind != Geometry::Kind::Mesh) return true;
  const int nv = static_cast<int>(g.vertices.size());
  std::map<std::array<float, 3>, int> by_position;
  std::vector<int> canonical(nv);
  for (int i = 0; i < nv; ++i) {
    const Eigen::Vector3f& v = g.vertices[i];
    canonical[i] = by_position.emplace(std::array<float, 3>{v.x(), v.y(), v.z()}, i).first->second;
  }
  std::vector<int> parent(nv);  // union-find over canonical vertices: connected parts
  for (int i = 0; i < nv; ++i) parent[i] = i;
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::map<std::pair<int, int>, int> edges;  // directed edge -> count
  for (const Eigen::Vector3i& t : g.triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= nv) return false;  // emitMesh reports it
    const int a = canonical[t[0]], b = canonical[t[1]], c = canonical[t[2]];
    if (a == b || b == c || c == a) continue;  // degenerate: covers no area
    ++edges[{a, b}];
    ++edges[{b, c}];
    ++edges[{c, a}];
    parent[root(b)] = root(a);
    parent[root(c)] = root(a);
  }
  if (edges.empty()) return false;
  for (const auto& [edge, count] : edges) {
    const auto twin = edges.find({edge.second, edge.first});
    if (twin == edges.end() || twin->second != count) return false;
  }
  std::map<int, double> volume;  // six times the signed volume of each part
  for (const Eigen::Vector3i& t : g.triangles) {
    const int a = canonical[t[0]], b = canonical[t[1]], c = canonical[t[2]];
    if (a == b || b == c || c == a) continue;
    volume[root(a)] += g.vertices[a].cast<double>().dot(g.vertices[b].cast<double>().cross(g.vertices[c].cast<double>()));
  }
  for (const auto& [part, v] : volume)
    if (!(v > 0)) return false;
  return true;
}

void emitGeometry(const Geometry& g) {
  glBegin(GL_TRIANGLES);
  switch (g.kind) {
    case Geometry::Kind::Box: emitBox(g.size); break;
    case Geometry::Kind::Sphere: emitSphere(g.size.x()); break;
    case Geometry::Kind::Cylinder: emitCylinder(g.size.x(), g.size.y()); break;
    case Geometry::Kind::Mesh: emitMesh(g); break;
  }
  glEnd();
}

void checkSize(const RenderOptions& options) {
  if (options.width < 1 || options.height < 1)
    throw std::invalid_argument("renderer: image size " + std::to_string(options.width) + "x" +
                                std::to_string(options.height) + " is not positive");
}

}  // namespace

struct Renderer::Impl {
  /// One visual element: a display list drawn at pose(slot) * origin.
  struct Item {
    GLuint list = 0;
    int slot = 0;                          ///< index into poses (one per link with visuals)
    Eigen::Matrix4d origin;                ///< element pose in its link frame
    std::array<float, 4> rgba{};           ///< material color
    std::array<GLubyte, 4> id{};           ///< segmentation color: (body + 1, link + 1), 16 bits each
    bool robot = false;                    ///< LinkRole::Robot: hidden by View::NoRobot
    bool cull = false;                     ///< closed, outward-wound surface: back faces culled
    Geometry::Pattern pattern = Geometry::Pattern::Plain;
    float period = 0.05f;                  ///< pattern period (m)
  };
  enum class Pass { Color, Depth, Segmentation };

  std::shared_ptr<const Scene> scene;
  OSMesaContext ctx = nullptr;
  std::vector<uint32_t> color;             ///< OSMesa's RGBA buffer, width * height
  int width = 0, height = 0;               ///< size the context is bound with
  GLuint list_base = 0;
  GLsizei list_count = 0;
  std::vector<Item> items;
  std::vector<std::pair<int, int>> slots;  ///< (body, link) of each pose slot
  std::vector<Eigen::Matrix4d> poses;      ///< per frame: link frame in the world frame
  std::vector<uint32_t> rgba_scratch;      ///< segmentation readback
  std::array<GLuint, 4> textures{};        ///< per Geometry::Pattern (Plain: unused)
  bool textured = false;                   ///< texturing enabled now (setStaticState leaves it off; each draw ends with it off)
  bool light_colors_set = false;           ///< the light colors below are the context's
  std::array<float, 3> light_ambient{}, light_key{}, light_fill{};

  /// Makes the context current in the calling thread with a width x height buffer.
  void bind(int w, int h) {
    std::lock_guard<std::mutex> lock(osmesaMutex());
    if (w != width || h != height) {
      color.assign(static_cast<size_t>(w) * h, 0u);
      width = w;
      height = h;
    }
    if (!OSMesaMakeCurrent(ctx, color.data(), GL_UNSIGNED_BYTE, w, h))
      throw std::runtime_error("renderer: OSMesaMakeCurrent failed for " + std::to_string(w) + "x" +
                               std::to_string(h));
    glViewport(0, 0, w, h);
  }

  /// Releases the context from the calling thread, so that another thread may use it next.
  static void unbind() {
    std::lock_guard<std::mutex> lock(osmesaMutex());
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }

  /// RAII binding for one render call.
  struct Binding {
    explicit Binding(Impl& impl, int w, int h) { impl.bind(w, h); }
    ~Binding() { unbind(); }
    Binding(const Binding&) = delete;
    Binding& operator=(const Binding&) = delete;
  };

  void checkWorld(const World& world) const {
    const Scene& ws = world.scene();
    bool ok = ws.bodies.size() == scene->bodies.size();
    for (size_t b = 0; ok && b < ws.bodies.size(); ++b)
      ok = ws.bodies[b].model->links.size() == scene->bodies[b].model->links.size();
    if (!ok) throw std::invalid_argument("renderer: the world was not built from the renderer's scene");
  }

  void setStaticState() {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glCullFace(GL_BACK);
    glDisable(GL_FOG);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_TEXTURE_2D);
    // The projection flips y (so that GL row 0 is the image's top row): that mirrors the window
    // and makes outward faces clockwise there.
    glFrontFace(GL_CW);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, kMaterialSpecular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, kMaterialShininess);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    const float black[4] = {0, 0, 0, 1};
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_SPECULAR, kKeySpecular);
    glLightfv(GL_LIGHT1, GL_AMBIENT, black);
    glLightfv(GL_LIGHT1, GL_SPECULAR, kFillSpecular);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
  }

  /// One 64 x 64 luminance texture per pattern, values in [0.55, 1] (they darken the lit color):
  /// a 2 x 2 checker, two stripes, and a fixed pseudo-random speckle. Repeats over one period.
  void buildTextures() {
    constexpr int n = 64;
    glGenTextures(static_cast<GLsizei>(textures.size()), textures.data());
    std::vector<GLubyte> texels(n * n);
    for (int p = 1; p < static_cast<int>(textures.size()); ++p) {
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          double v = 1.0;
          if (p == static_cast<int>(Geometry::Pattern::Checker)) v = ((x / (n / 2)) + (y / (n / 2))) % 2 ? 0.62 : 1.0;
          if (p == static_cast<int>(Geometry::Pattern::Stripes)) v = (x / (n / 4)) % 2 ? 0.7 : 1.0;
          if (p == static_cast<int>(Geometry::Pattern::Speckle)) {
            uint32_t h = static_cast<uint32_t>(x * 73856093u) ^ static_cast<uint32_t>(y * 19349663u);
            h = (h ^ (h >> 13)) * 0x5bd1e995u;
            h ^= h >> 15;
            v = 0.55 + 0.45 * ((h & 0xff) / 255.0);
          }
          texels[static_cast<size_t>(y) * n + x] = static_cast<GLubyte>(std::lround(255.0 * v));
        }
      glBindTexture(GL_TEXTURE_2D, textures[p]);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, n, n, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, texels.data());
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  }

  /// Turns the pattern of `item` on (texture coordinates from its element-frame position, so
  /// every face shows it: s follows x and z, t follows y and z) or off.
  void setPattern(const Item& item) {
    const bool want = item.pattern != Geometry::Pattern::Plain;
    if (want) {
      const float k = 1.0f / item.period;
      const float s_plane[4] = {k, 0.0f, 0.5f * k, 0.0f}, t_plane[4] = {0.0f, k, 0.8f * k, 0.0f};
      glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
      glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
      glBindTexture(GL_TEXTURE_2D, textures[static_cast<size_t>(item.pattern)]);
    }
    if (want != textured) {
      textured = want;
      if (want) {
        glEnable(GL_TEXTURE_2D);
        glEnable(GL_TEXTURE_GEN_S);
        glEnable(GL_TEXTURE_GEN_T);
      } else {
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_GEN_S);
        glDisable(GL_TEXTURE_GEN_T);
      }
    }
  }

  void buildItems() {
    size_t count = 0;
    for (const BodySpec& spec : scene->bodies) {
      if (!spec.model) throw std::invalid_argument("renderer: body '" + spec.name + "' has no model");
      if (!spec.roles.empty() && spec.roles.size() != spec.model->links.size())
        throw std::invalid_argument("renderer: body '" + spec.name + "' has " + std::to_string(spec.roles.size()) +
                                    " link roles for " + std::to_string(spec.model->links.size()) + " links");
      for (const LinkModel& l : spec.model->links) count += l.visuals.size();
    }
    if (scene->bodies.size() >= 0xffff) throw std::invalid_argument("renderer: too many bodies to segment");
    if (count == 0) return;
    list_count = static_cast<GLsizei>(count);
    list_base = glGenLists(list_count);
    if (list_base == 0) throw std::runtime_error("renderer: glGenLists failed");

    GLuint next = list_base;
    for (size_t b = 0; b < scene->bodies.size(); ++b) {
      const BodySpec& spec = scene->bodies[b];
      const BodyModel& model = *spec.model;
      if (model.links.size() >= 0xffff) throw std::invalid_argument("renderer: body '" + spec.name + "' has too many links");
      for (size_t l = 0; l < model.links.size(); ++l) {
        const LinkModel& link = model.links[l];
        if (link.visuals.empty()) continue;
        const int slot = static_cast<int>(slots.size());
        slots.emplace_back(static_cast<int>(b), static_cast<int>(l));
        for (const Geometry& g : link.visuals) {
          Item item;
          item.list = next++;
          item.slot = slot;
          item.origin = g.origin.matrix();
          for (int k = 0; k < 4; ++k) item.rgba[k] = std::min(1.0f, std::max(0.0f, g.rgba[k]));
          const unsigned bid = static_cast<unsigned>(b) + 1, lid = static_cast<unsigned>(l) + 1;
          item.id = {GLubyte(bid & 0xff), GLubyte(bid >> 8), GLubyte(lid & 0xff), GLubyte(lid >> 8)};
          item.robot = spec.role(static_cast<int>(l)) == LinkRole::Robot;
          item.cull = closedOutward(g);
          item.pattern = g.pattern;
          item.period = static_cast<float>(std::max(1e-4, g.pattern_period));
          glNewList(item.list, GL_COMPILE);
          emitGeometry(g);
          glEndList();
          items.push_back(item);
        }
      }
    }
    poses.resize(slots.size());
  }

  /// Draws the scene for one pass into the bound buffer.
  void draw(const World& world, const Camera& camera, const RenderOptions& options, Pass pass) {
    checkWorld(world);
    const Eigen::Matrix4d view = camera.view().matrix();
    // Flipping y in clip space puts the image's top row at GL row 0, so readback needs no flip.
    Eigen::Matrix4d proj = camera.projection(options.width, options.height);
    proj.row(1) *= -1.0;

    switch (pass) {
      case Pass::Color:
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glEnable(GL_LIGHTING);
        glShadeModel(GL_SMOOTH);
        glClearColor(options.lighting.background[0], options.lighting.background[1], options.lighting.background[2], 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        break;
      case Pass::Depth:
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDisable(GL_LIGHTING);
        glShadeModel(GL_FLAT);
        glClear(GL_DEPTH_BUFFER_BIT);
        break;
      case Pass::Segmentation:
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDisable(GL_LIGHTING);
        glShadeModel(GL_FLAT);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        break;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(proj.data());
    glMatrixMode(GL_MODELVIEW);
    if (pass == Pass::Color) {
      glLoadMatrixd(view.data());  // light directions are given in the world frame
      const Lighting& l = options.lighting;
      auto rgba = [](const std::array<float, 3>& c) { return std::array<float, 4>{c[0], c[1], c[2], 1.0f}; };
      auto dir = [](const std::array<float, 3>& d) { return std::array<float, 4>{d[0], d[1], d[2], 0.0f}; };
      if (!light_colors_set || l.ambient != light_ambient || l.key != light_key || l.fill != light_fill) {
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, rgba(l.ambient).data());
        glLightfv(GL_LIGHT0, GL_DIFFUSE, rgba(l.key).data());
        glLightfv(GL_LIGHT1, GL_DIFFUSE, rgba(l.fill).data());
        light_colors_set = true;
        light_ambient = l.ambient;
        light_key = l.key;
        light_fill = l.fill;
      }
      glLightfv(GL_LIGHT0, GL_POSITION, dir(l.key_direction).data());
      glLightfv(GL_LIGHT1, GL_POSITION, dir(l.fill_direction).data());
    }

    for (size_t s = 0; s < slots.size(); ++s)
      poses[s] = view * world.linkPose(slots[s].first, slots[s].second).matrix();
    const bool hide_robot = options.view == View::NoRobot;
    bool culling = false;
    glDisable(GL_CULL_FACE);
    const Item plain;
    for (const Item& item : items) {
      if (hide_robot && item.robot) continue;
      if (item.cull != culling) {
        culling = item.cull;
        if (culling)
          glEnable(GL_CULL_FACE);
        else
          glDisable(GL_CULL_FACE);
      }
      const Eigen::Matrix4d model_view = poses[item.slot] * item.origin;
      glLoadMatrixd(model_view.data());
      if (pass == Pass::Color) {
        setPattern(item);
        glColor4f(item.rgba[0], item.rgba[1], item.rgba[2], item.rgba[3]);
      }
      else if (pass == Pass::Segmentation)
        glColor4ub(item.id[0], item.id[1], item.id[2], item.id[3]);
      glCallList(item.list);
    }
    setPattern(plain);
  }

  /// Binds a w x h buffer, draws `pass` and reads the whole buffer into `dst` (glReadPixels
  /// `format` / `type`); `what` names the call in an OpenGL error.
  void drawAndRead(const World& world, const Camera& camera, const RenderOptions& options, Pass pass, GLenum format,
                   GLenum type, void* dst, const char* what) {
    Binding binding(*this, options.width, options.height);
    draw(world, camera, options, pass);
    glReadPixels(0, 0, options.width, options.height, format, type, dst);
    checkError(what);
  }

  void checkError(const char* what) {
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR)
      throw std::runtime_error(std::string("renderer: OpenGL error 0x") + cv::format("%04x", e) + " in " + what);
  }
};

Renderer::Renderer(std::shared_ptr<const Scene> scene) : impl_(std::make_unique<Impl>()) {
  if (!scene) throw std::invalid_argument("renderer: null scene");
  impl_->scene = std::move(scene);
  {
    std::lock_guard<std::mutex> lock(osmesaMutex());
    impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  }
  if (!impl_->ctx) throw std::runtime_error("renderer: OSMesaCreateContextExt failed");
  try {
    Impl::Binding binding(*impl_, 224, 224);
    impl_->setStaticState();
    impl_->buildTextures();
    impl_->buildItems();
    impl_->checkError("Renderer construction");
  } catch (...) {
    std::lock_guard<std::mutex> lock(osmesaMutex());
    OSMesaDestroyContext(impl_->ctx);
    throw;
  }
}

Renderer::~Renderer() {
  if (!impl_ || !impl_->ctx) return;
  try {
    Impl::Binding binding(*impl_, std::max(1, impl_->width), std::max(1, impl_->height));
    if (impl_->list_count > 0) glDeleteLists(impl_->list_base, impl_->list_count);
    glDeleteTextures(static_cast<GLsizei>(impl_->textures.size()), impl_->textures.data());
  } catch (...) {
  }
  std::lock_guard<std::mutex> lock(osmesaMutex());
  OSMesaDestroyContext(impl_->ctx);
}

cv::Mat Renderer::rgb(const World& world, const Camera& camera, const RenderOptions& options,
                      const std::vector<Eigen::Vector3d>& markers) {
  checkSize(options);
  const int w = options.width, h = options.height;
  cv::Mat image(h, w, CV_8UC3);
  impl_->drawAndRead(world, camera, options, Impl::Pass::Color, GL_RGB, GL_UNSIGNED_BYTE, image.data, "rgb");
  if (options.marker && !markers.empty()) {
    const int radius = std::max(1, static_cast<int>(std::lround(options.marker_radius_224 * h / 224.0)));
    const double limit = 4.0 * (std::max(w, h) + radius);  // far outside: nothing to draw
    for (const Eigen::Vector3d& p : markers) {
      const Eigen::Vector3d px = camera.project(p, w, h);
      if (!(px.z() > 0) || !(std::abs(px.x()) < limit) || !(std::abs(px.y()) < limit)) continue;
      const cv::Point center(static_cast<int>(std::floor(px.x())), static_cast<int>(std::floor(px.y())));
      cv::circle(image, center, radius, cv::Scalar(255, 0, 0), cv::FILLED, cv::LINE_8);
    }
  }
  return image;
}

cv::Mat Renderer::depth(const World& world, const Camera& camera, const RenderOptions& options) {
  checkSize(options);
  const int w = options.width, h = options.height;
  cv::Mat image(h, w, CV_32FC1);
  impl_->drawAndRead(world, camera, options, Impl::Pass::Depth, GL_DEPTH_COMPONENT, GL_FLOAT, image.data, "depth");
  // Window depth d in [0, 1] -> NDC z = 2 d - 1 -> distance along the view axis.
  const double n = camera.near, f = camera.far;
  const double a = 2.0 * f * n, b = f + n, c = f - n;
  float* z = image.ptr<float>();
  for (size_t i = 0, count = image.total(); i < count; ++i) {
    const double d = z[i];
    z[i] = d >= 1.0 ? static_cast<float>(f) : static_cast<float>(a / (b - (2.0 * d - 1.0) * c));
  }
  return image;
}

cv::Mat Renderer::segmentation(const World& world, const Camera& camera, const RenderOptions& options) {
  checkSize(options);
  const int w = options.width, h = options.height;
  std::vector<uint32_t>& raw = impl_->rgba_scratch;
  raw.resize(static_cast<size_t>(w) * h);
  impl_->drawAndRead(world, camera, options, Impl::Pass::Segmentation, GL_RGBA, GL_UNSIGNED_BYTE, raw.data(), "segmentation");
  cv::Mat image(h, w, CV_32SC2);
  int32_t* out = image.ptr<int32_t>();
  const uint8_t* in = reinterpret_cast<const uint8_t*>(raw.data());
  for (size_t i = 0, count = raw.size(); i < count; ++i, in += 4, out += 2) {
    out[0] = static_cast<int32_t>(in[0] | (in[1] << 8)) - 1;
    out[1] = static_cast<int32_t>(in[2] | (in[3] << 8)) - 1;
  }
  return image;
}

}  // namespace mb
