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

}  // namespace

TriangleMesh load_mesh(const std::string& path) {
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw MeshFileError("cannot read '" + path + "' (missing or not readable)");
  }
  Assimp::Importer importer;
  // Pre-transforming flattens the node hierarchy (glTF, OBJ groups) into one frame.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw MeshFileError("'" + path + "' is not a readable mesh file: " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned i = 0; i < am->mNumVertices; ++i) {
      const aiVector3D& v = am->mVertices[i];
      mesh.vertices.emplace_back(v.x, v.y, v.z);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      mesh.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw MeshFileError("'" + path + "' holds no triangles");
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) throw MeshFileError("'" + path + "' has a vertex that is not a finite number");
  }
  // STL repeats every corner per triangle (float32); a relative 1e-6 of the size joins them
  // without joining distinct corners of any sensible mesh.
  merge_duplicate_vertices(mesh, 1e-6 * bounding_size(mesh));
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
