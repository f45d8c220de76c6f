#include "contact/mesh_io.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <tuple>

namespace pushbelt {
namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// Largest extent of the mesh, to scale the merge tolerance to its size.
double bounding_size(const TriangleMesh& mesh) {
  if (mesh.vertices.empty()) return 0.0;
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).maxCoeff();
}

void write_obj(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw MeshFileError("cannot write '" + path + "'");
  out << "# pushbelt mesh: coordinates in metres, triangles counter-clockwise seen from outside\n";
  char line[128];
  for (const auto& v : mesh.vertices) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
    out << line;
  }
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!out) throw MeshFileError("writing '" + path + "' failed");
}

// Binary STL: 80-byte header, triangle count, then per triangle its normal and three corners as
// little-endian float32 and a zero attribute word.
void write_stl(const TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw MeshFileError("cannot write '" + path + "'");
  char header[80] = {};
  std::snprintf(header, sizeof header, "pushbelt mesh, metres");
  out.write(header, sizeof header);
  const std::uint32_t count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    float record[12];
    for (int k = 0; k < 3; ++k) {
      record[k] = float(n[k]);
      record[3 + k] = float(a[k]);
      record[6 + k] = float(b[k]);
      record[9 + k] = float(c[k]);
    }
    out.write(reinterpret_cast<const char*>(record), sizeof record);
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
  if (!out) throw MeshFileError("writing '" + path + "' failed");
}

const aiScene* read_scene(Assimp::Importer& importer, const std::string& path, unsigned flags) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw MeshFileError("cannot read '" + path + "' (missing or not readable)");
  }
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw MeshFileError("'" + path + "' is not a readable mesh file: " + importer.GetErrorString());
  }
  return scene;
}

// Appends an assimp mesh's triangles, its vertices through `to_file` (the node transforms).
void append_triangles(const aiMesh* am, const aiMatrix4x4& to_file, TriangleMesh& mesh) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (unsigned i = 0; i < am->mNumVertices; ++i) {
    const aiVector3D v = to_file * am->mVertices[i];
    mesh.vertices.emplace_back(v.x, v.y, v.z);
  }
  for (unsigned f = 0; f < am->mNumFaces; ++f) {
    const aiFace& face = am->mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines carry no surface
    mesh.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2])});
  }
}

// The checks every mesh read passes: triangles, finite vertices, STL's repeated corners joined
// (float32; a relative 1e-6 of the size joins them without joining distinct corners of any
// sensible mesh).
void finish_mesh(TriangleMesh& mesh, const std::string& what) {
  if (mesh.triangles.empty()) throw MeshFileError(what + " holds no triangles");
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) throw MeshFileError(what + " has a vertex that is not a finite number");
  }
  merge_duplicate_vertices(mesh, 1e-6 * bounding_size(mesh));
}

void collect_parts(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, std::vector<NamedMesh>& parts) {
  const aiMatrix4x4 to_file = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* am = scene->mMeshes[node->mMeshes[i]];
    std::string name = node->mName.C_Str();
    if (name.empty() || node == scene->mRootNode) name = am->mName.C_Str();
    NamedMesh part{name, {}};
    append_triangles(am, to_file, part.mesh);
    parts.push_back(std::move(part));
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect_parts(scene, node->mChildren[c], to_file, parts);
}

}  // namespace

std::vector<NamedMesh> load_named_meshes(const std::string& path) {
  Assimp::Importer importer;
  // No pre-transforming here: it would join the parts that share a material.
  const aiScene* scene = read_scene(importer, path, aiProcess_Triangulate);
  std::vector<NamedMesh> parts;
  collect_parts(scene, scene->mRootNode, aiMatrix4x4(), parts);
  if (parts.empty()) throw MeshFileError("'" + path + "' holds no triangles");
  for (NamedMesh& p : parts) finish_mesh(p.mesh, "'" + path + "' part '" + p.name + "'");
  return parts;
}

TriangleMesh joined(const std::vector<NamedMesh>& parts) {
  TriangleMesh whole;
  for (const NamedMesh& p : parts) whole.append(p.mesh);
  return whole;
}

void write_named_obj(const std::vector<NamedMesh>& parts, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw MeshFileError("cannot write '" + path + "'");
  out << "# pushbelt mesh: coordinates in metres, triangles counter-clockwise seen from outside, one object per part\n";
  char line[128];
  int base = 1;
  for (const NamedMesh& p : parts) {
    out << "o " << p.name << '\n';
    for (const auto& v : p.mesh.vertices) {
      std::snprintf(line, sizeof line, "v %.12g %.12g %.12g\n", v.x(), v.y(), v.z());
      out << line;
    }
    for (const auto& t : p.mesh.triangles) out << "f " << t[0] + base << ' ' << t[1] + base << ' ' << t[2] + base << '\n';
    base += int(p.mesh.vertices.size());
  }
  if (!out) throw MeshFileError("writing '" + path + "' failed");
}

TriangleMesh load_mesh(const std::string& path) {
  Assimp::Importer importer;
  // Pre-transforming flattens the node hierarchy (glTF, OBJ groups) into one frame.
  const aiScene* scene = read_scene(importer, path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) append_triangles(scene->mMeshes[m], aiMatrix4x4(), mesh);
  finish_mesh(mesh, "'" + path + "'");
  return mesh;
}

int merge_duplicate_vertices(TriangleMesh& mesh, double tolerance) {
  if (!(tolerance > 0)) tolerance = 1e-15;
  std::map<std::tuple<long long, long long, long long>, int> cell_to_vertex;
  std::vector<int> remap(mesh.vertices.size());
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const auto key = std::make_tuple(std::llround(v.x() / tolerance), std::llround(v.y() / tolerance), std::llround(v.z() / tolerance));
    const auto [it, inserted] = cell_to_vertex.emplace(key, int(kept.size()));
    if (inserted) kept.push_back(v);
    remap[i] = it->second;
  }
  const int merged = static_cast<int>(mesh.vertices.size() - kept.size());
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r = {remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) triangles.push_back(r);
  }
  mesh.vertices = std::move(kept);
  mesh.triangles = std::move(triangles);
  return merged;
}

void write_mesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "obj") {
    write_obj(mesh, path);
  } else if (ext == "stl") {
    write_stl(mesh, path);
  } else {
    throw MeshFileError("'" + path + "': unknown mesh extension (allowed: .obj, .stl)");
  }
}

}  // namespace pushbelt
