#include "render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pulleys/sheave_mesh.hpp"
#include "render/draw_geometry.hpp"
#include "render/gl_context.hpp"
#include "render/overlay.hpp"

namespace pushbelt {
namespace {

constexpr const char* mesh_vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
layout(location = 3) in vec4 i_m0;
layout(location = 4) in vec4 i_m1;
layout(location = 5) in vec4 i_m2;
layout(location = 6) in vec4 i_m3;
layout(location = 7) in vec4 i_colour;
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_local;
out vec3 v_local_normal;
out vec4 v_colour;
void main() {
  mat4 m = mat4(i_m0, i_m1, i_m2, i_m3);
  vec4 w = m * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = mat3(m) * a_normal;
  v_local = a_position;
  v_local_normal = a_normal;
  v_colour = a_colour * i_colour;
  gl_Position = u_view_projection * w;
}
)";

// Lighting in linear light: hemisphere ambient, a warm key and a cool fill light fixed to the
// camera, a soft highlight; output gamma-encoded. Blocks get darkened bands near their front and
// back faces so neighbours stay apart where their sides are flush.
constexpr const char* mesh_fragment_shader = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in vec3 v_local;
in vec3 v_local_normal;
in vec4 v_colour;
uniform vec3 u_eye;
uniform vec3 u_key;
uniform vec3 u_fill;
uniform vec3 u_up;
uniform int u_flat;
uniform vec3 u_edge;
uniform float u_specular;
uniform float u_shininess;
out vec4 frag;
vec3 to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
void main() {
  vec3 base = v_colour.rgb;
  if (u_flat == 1) { frag = vec4(to_srgb(base), v_colour.a); return; }
  vec3 n = normalize(v_normal);
  vec3 v = normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;
  float key = max(dot(n, u_key), 0.0);
  float fill = max(dot(n, u_fill), 0.0);
  vec3 ambient = mix(vec3(0.16, 0.155, 0.15), vec3(0.30, 0.32, 0.36), 0.5 + 0.5 * dot(n, u_up));
  vec3 colour = base * (ambient + 0.80 * key * vec3(1.0, 0.97, 0.93) + 0.32 * fill * vec3(0.86, 0.92, 1.0));
  vec3 h = normalize(u_key + v);
  colour += u_specular * pow(max(dot(n, h), 0.0), u_shininess) * vec3(1.0);
  if (u_edge.z > 0.0 && abs(v_local_normal.x) < 0.5) {
    float e = min(v_local.x - u_edge.x, u_edge.y - v_local.x);
    colour *= mix(0.42, 1.0, smoothstep(0.0, u_edge.z, e));
  }
  // Translucent surfaces grow opaque towards their silhouettes, so their shape stays readable.
  float alpha = v_colour.a;
  if (alpha < 1.0) alpha += (1.0 - alpha) * 0.55 * pow(1.0 - abs(dot(n, v)), 3.0);
  frag = vec4(to_srgb(colour), alpha);
}
)";

constexpr const char* overlay_vertex_shader = R"(#version 330 core
layout(location = 0) in vec2 a_pixel;
layout(location = 1) in vec4 a_colour;
uniform vec2 u_size;
out vec4 v_colour;
void main() {
  v_colour = a_colour;
  gl_Position = vec4(a_pixel.x / u_size.x * 2.0 - 1.0, 1.0 - a_pixel.y / u_size.y * 2.0, 0.0, 1.0);
}
)";

constexpr const char* overlay_fragment_shader = R"(#version 330 core
in vec4 v_colour;
out vec4 frag;
void main() { frag = v_colour; }
)";

struct Instance {
  float model[16];  // column-major
  float colour[4];
};

Instance instance(const Eigen::Matrix4d& m, const std::array<float, 4>& c) {
  Instance i;
  for (int k = 0; k < 16; ++k) i.model[k] = float(m.data()[k]);
  for (int k = 0; k < 4; ++k) i.colour[k] = c[k];
  return i;
}

Eigen::Matrix4d pose(const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = t;
  return m;
}

struct Programs {
  GLuint mesh = 0, overlay = 0;
};

const Programs& programs() {
  static const Programs p = [] {
    Programs q;
    q.mesh = compile_program(mesh_vertex_shader, mesh_fragment_shader);
    q.overlay = compile_program(overlay_vertex_shader, overlay_fragment_shader);
    return q;
  }();
  return p;
}

// One draw of triangles for every instance; buffers live for this call only.
void draw_instanced(const std::vector<DrawVertex>& vertices, const std::vector<Instance>& instances) {
  if (vertices.empty() || instances.empty()) return;
  GLuint vao, buffers[2];
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(DrawVertex), vertices.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(DrawVertex), reinterpret_cast<void*>(offsetof(DrawVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(DrawVertex), reinterpret_cast<void*>(offsetof(DrawVertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(DrawVertex), reinterpret_cast<void*>(offsetof(DrawVertex, colour)));
  glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ARRAY_BUFFER, instances.size() * sizeof(Instance), instances.data(), GL_STREAM_DRAW);
  for (int k = 0; k < 5; ++k) {
    glEnableVertexAttribArray(3 + k);
    glVertexAttribPointer(3 + k, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), reinterpret_cast<void*>(sizeof(float) * 4 * k));
    glVertexAttribDivisor(3 + k, 1);
  }
  glDrawArraysInstanced(GL_TRIANGLES, 0, GLsizei(vertices.size()), GLsizei(instances.size()));
  glBindVertexArray(0);
  glDeleteBuffers(2, buffers);
  glDeleteVertexArrays(1, &vao);
}

void draw_overlay(const std::vector<OverlayVertex>& vertices, int width, int height) {
  if (vertices.empty()) return;
  glUseProgram(programs().overlay);
  glUniform2f(glGetUniformLocation(programs().overlay, "u_size"), float(width), float(height));
  GLuint vao, buffer;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(OverlayVertex), vertices.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), reinterpret_cast<void*>(offsetof(OverlayVertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), reinterpret_cast<void*>(offsetof(OverlayVertex, colour)));
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));
  glBindVertexArray(0);
  glDeleteBuffers(1, &buffer);
  glDeleteVertexArrays(1, &vao);
}

// Material of the next draws: highlight strength and the block-edge bands (x range, band width).
void set_material(double specular, double shininess, const Eigen::Vector3d& edge = Eigen::Vector3d::Zero()) {
  const GLuint p = programs().mesh;
  glUniform1f(glGetUniformLocation(p, "u_specular"), float(specular));
  glUniform1f(glGetUniformLocation(p, "u_shininess"), float(shininess));
  glUniform3f(glGetUniformLocation(p, "u_edge"), float(edge.x()), float(edge.y()), float(edge.z()));
}

std::array<float, 4> value_colour(double value, const std::optional<FieldRange>& range, const Rgb& fallback) {
  if (!std::isfinite(value) || !range) return linear_rgba(fallback);
  return linear_rgba(viridis(normalised(value, range->lo, range->hi)));
}

SheaveShape shape_of(const SheaveDrawing& s) { return {s.inner_radius, s.outer_radius, s.wedge_angle, s.back_thickness}; }

void draw_scene_geometry(const Scene& scene, const View& view, const RenderOptions& options) {
  const GLuint p = programs().mesh;
  glUseProgram(p);
  const Eigen::Matrix4f vp = (view.projection * view.view).cast<float>();
  glUniformMatrix4fv(glGetUniformLocation(p, "u_view_projection"), 1, GL_FALSE, vp.data());
  glUniform3f(glGetUniformLocation(p, "u_eye"), float(view.eye.x()), float(view.eye.y()), float(view.eye.z()));
  const Eigen::Vector3d back = -view.forward;
  const Eigen::Vector3d key = (-0.35 * view.right + 0.55 * view.up + 0.75 * back).normalized();
  const Eigen::Vector3d fill = (0.65 * view.right - 0.25 * view.up + 0.55 * back).normalized();
  glUniform3f(glGetUniformLocation(p, "u_key"), float(key.x()), float(key.y()), float(key.z()));
  glUniform3f(glGetUniformLocation(p, "u_fill"), float(fill.x()), float(fill.y()), float(fill.z()));
  glUniform3f(glGetUniformLocation(p, "u_up"), float(view.up.x()), float(view.up.y()), float(view.up.z()));
  glUniform1i(glGetUniformLocation(p, "u_flat"), options.flat_shading ? 1 : 0);
  const std::optional<FieldRange> range = field_range(scene);

  // Blocks: one instanced draw per mesh.
  for (int m = 0; m < int(scene.block_meshes.size()); ++m) {
    std::vector<Instance> instances;
    for (const BlockInstance& b : scene.blocks) {
      if (b.mesh == m) instances.push_back(instance(pose(b.rotation, b.position), value_colour(b.value, range, steel_colour)));
    }
    if (instances.empty()) continue;
    const TriangleMesh& mesh = scene.block_meshes[m];
    double x0 = 1e30, x1 = -1e30;
    for (const auto& v : mesh.vertices) x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x());
    set_material(0.22, 40, Eigen::Vector3d(x0, x1, 0.10 * (x1 - x0)));
    draw_instanced(shaded_triangles(mesh, 0.5), instances);
  }

  // Ring layers, coloured per node.
  set_material(0.45, 60);
  const std::vector<Instance> identity = {instance(Eigen::Matrix4d::Identity(), {1, 1, 1, 1})};
  for (const RingLayer& ring : scene.rings) {
    draw_instanced(ring_band_triangles(ring, [&](std::size_t i) {
                     return value_colour(i < ring.values.size() ? ring.values[i] : no_value, range, steel_colour);
                   }),
                   identity);
  }

  // Shafts through each pulley's sheaves, then the opaque sheaves; translucent ones last, far to
  // near, without writing depth so what lies behind them stays visible.
  struct Translucent {
    double distance;
    const PulleyDrawing* pulley;
    const SheaveDrawing* sheave;
  };
  std::vector<Translucent> translucent;
  for (const PulleyDrawing& pulley : scene.pulleys) {
    if (pulley.sheaves.empty()) continue;
    double z0 = 1e30, z1 = -1e30, r = 1e30;
    for (const SheaveDrawing& s : pulley.sheaves) {
      const double back = s.face_at_inner + s.facing * shape_of(s).back_z();
      z0 = std::min({z0, back, s.face_at_inner});
      z1 = std::max({z1, back, s.face_at_inner});
      r = std::min(r, s.inner_radius);
    }
    const Eigen::Vector3d a = pulley.axis.normalized();
    set_material(0.35, 30);
    draw_instanced(shaded_triangles(cylinder_mesh(pulley.axis_point + (z0 - 0.035) * a, pulley.axis_point + (z1 + 0.003) * a, 0.985 * r, 64), 0.6),
                   {instance(Eigen::Matrix4d::Identity(), linear_rgba(shaft_colour))});
    set_material(0.5, 50);
    for (const SheaveDrawing& s : pulley.sheaves) {
      if (sheave_is_translucent(view, pulley, s)) {
        const Eigen::Vector3d c = pulley.axis_point + s.face_at_inner * a;
        translucent.push_back({(c - view.eye).norm(), &pulley, &s});
        continue;
      }
      draw_instanced(shaded_triangles(sheave_mesh(shape_of(s), 160), 0.6),
                     {instance(sheave_transform(pulley, s), linear_rgba(sheave_colour))});
    }
  }
  std::sort(translucent.begin(), translucent.end(), [](const Translucent& a, const Translucent& b) { return a.distance > b.distance; });
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  set_material(0.5, 50);
  for (const Translucent& t : translucent) {
    draw_instanced(shaded_triangles(sheave_mesh(shape_of(*t.sheave), 160), 0.6),
                   {instance(sheave_transform(*t.pulley, *t.sheave), linear_rgba(sheave_colour, 0.26))});
  }
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace

bool sheave_is_translucent(const View& view, const PulleyDrawing& pulley, const SheaveDrawing& sheave) {
  const Eigen::Vector3d a = pulley.axis.normalized();
  const Eigen::Vector3d to_eye = view.eye - pulley.axis_point;
  // The sheave's body lies on the side opposite to where its face looks.
  const double side = -double(sheave.facing);
  const double along = to_eye.normalized().dot(a);
  return along * side > 0.2;
}

Image render_scene(const Scene& scene, const RenderOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > max_image_size || options.height > max_image_size) {
    throw std::invalid_argument("image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                                " outside 1.." + std::to_string(max_image_size));
  }
  OffscreenContext& context = OffscreenContext::instance();
  // Anti-aliasing within the driver's size limit and a memory budget of samples (colour and
  // depth, 8 bytes each): large pictures give up multisampling first, then supersampling.
  constexpr double sample_budget = 64e6;
  int ss = std::max(1, options.supersample);
  int samples = std::clamp(options.msaa_samples, 0, context.max_samples());
  const double pixels = double(options.width) * options.height;
  auto cost = [&] { return pixels * ss * ss * std::max(1, samples); };
  while (samples > 0 && cost() > sample_budget) samples = samples > 2 ? samples / 2 : 0;
  while (ss > 1 && (std::max(options.width, options.height) * ss > context.max_size() || cost() > sample_budget)) --ss;
  const int w = options.width * ss, h = options.height * ss;
  RenderTarget target(w, h, samples);
  target.bind();

  // Background over the whole image.
  glViewport(0, 0, w, h);
  glDisable(GL_DEPTH_TEST);
  glClearColor(float(options.background_top.r), float(options.background_top.g), float(options.background_top.b), 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  std::vector<OverlayVertex> background;
  append_gradient_rect(background, 0, 0, options.width, options.height, options.background_top, options.background_bottom);
  draw_overlay(background, options.width, options.height);

  // The 3D view in its part of the layout (OpenGL's viewport origin is the bottom-left corner).
  const View view = make_view(scene, options.width, options.height);
  const PixelRect& r = view.layout.view;
  glViewport(r.x * ss, (options.height - r.y - r.height) * ss, r.width * ss, r.height * ss);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  draw_scene_geometry(scene, view, options);

  if (options.overlay) {
    glViewport(0, 0, w, h);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    draw_overlay(overlay_triangles(scene, view.layout), options.width, options.height);
    glDisable(GL_BLEND);
  }
  glFinish();
  return downsample_rgba(target.read_rgba(), w, h, ss);
}

}  // namespace pushbelt
