// Wavefront OBJ text → Mesh. tinyobjloader reads the numbers; its polygon
// triangulation is quadratic in a face's corners (a 64,000-corner face took
// 6 s), so it is off and each face is cut here as a fan from its first
// corner: linear, and what scenes/FORMAT.md documents. Off, tinyobjloader
// keeps a face's corner count in a byte, so the corners are counted here
// too, by a scan of the lines that also gives every vertex, normal and face
// its line for the messages.
#include "host/render/meshes.hpp"

#include <glm/glm.hpp>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

namespace hwsim::render {

namespace {

/// Where each vertex, normal and face of the text is, by tinyobjloader's
/// reading of lines: a line ends at \n, \r or \r\n, and its text at a NUL.
struct ObjLines {
  std::vector<int> v, vn; ///< line of each `v`, `vn`
  struct Face {
    int line;
    std::size_t corners;
  };
  std::vector<Face> f; ///< each face of 3 corners or more (fewer are dropped)
};

bool space(char c) { return c == ' ' || c == '\t'; }

ObjLines scan_lines(std::string_view t) {
  ObjLines out;
  int line = 0;
  for (std::size_t i = 0; i < t.size();) {
    std::size_t end = i;
    while (end < t.size() && t[end] != '\n' && t[end] != '\r') ++end;
    const std::size_t next =
        end + (end < t.size() && t[end] == '\r' && end + 1 < t.size() && t[end + 1] == '\n' ? 2 : 1);
    ++line;
    std::string_view l = t.substr(i, end - i);
    if (const auto nul = l.find('\0'); nul != std::string_view::npos) l = l.substr(0, nul);
    i = next;
    std::size_t k = 0;
    while (k < l.size() && space(l[k])) ++k;
    l.remove_prefix(k);
    if (l.size() >= 2 && l[0] == 'v' && space(l[1])) out.v.push_back(line);
    else if (l.size() >= 3 && l[0] == 'v' && l[1] == 'n' && space(l[2])) out.vn.push_back(line);
    else if (l.size() >= 2 && l[0] == 'f' && space(l[1])) {
      std::size_t words = 0;
      for (std::size_t j = 1; j < l.size();) {
        while (j < l.size() && space(l[j])) ++j;
        if (j == l.size()) break;
        ++words;
        while (j < l.size() && !space(l[j])) ++j;
      }
      if (words >= 3) out.f.push_back({line, words});
    }
  }
  return out;
}

/// `v` scaled to unit length, or nothing for a zero or non-finite vector;
/// scaled by its largest component first, so that a large one does not
/// overflow on the way.
bool unit(dvec3 v, dvec3& out) {
  const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  if (!(m > 0) || !std::isfinite(m)) return false;
  v /= m;
  out = v / glm::length(v);
  return true;
}

} // namespace

ObjError::ObjError(int line_, std::string problem_)
    : std::runtime_error(line_ > 0 ? "line " + std::to_string(line_) + ": " + problem_ : problem_), line(line_),
      problem(std::move(problem_)) {}

ObjMesh read_obj(std::string_view text, std::size_t max_triangles) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader obj;
  if (!obj.ParseFromString(std::string(text), "", config)) {
    std::string why = obj.Error();
    std::replace(why.begin(), why.end(), '\n', ' ');
    while (!why.empty() && why.back() == ' ') why.pop_back();
    throw ObjError(0, "cannot be read: " + why);
  }
  const ObjLines lines = scan_lines(text);
  const tinyobj::attrib_t& at = obj.GetAttrib();
  const std::size_t npos = at.vertices.size() / 3, nnorm = at.normals.size() / 3;
  const auto line_of = [](const std::vector<int>& v, std::size_t i) { return i < v.size() ? v[i] : 0; };

  // The faces as the scan counted them, checked against what tinyobjloader
  // kept (its counts are bytes): each face's line, corners and first index.
  struct Face {
    int line;
    std::size_t corners;
    const tinyobj::index_t* first;
  };
  std::vector<Face> faces;
  {
    std::size_t next = 0;
    for (const auto& shape : obj.GetShapes()) {
      std::size_t total = 0;
      const std::size_t begin = next;
      for (const unsigned char stored : shape.mesh.num_face_vertices) {
        if (next >= lines.f.size() || lines.f[next].corners % 256 != stored)
          throw ObjError(0, "has faces this reader cannot match to its lines");
        total += lines.f[next++].corners;
      }
      if (total != shape.mesh.indices.size()) throw ObjError(0, "has faces this reader cannot match to its lines");
      std::size_t offset = 0;
      for (std::size_t k = begin; k < next; offset += lines.f[k++].corners)
        faces.push_back({lines.f[k].line, lines.f[k].corners, shape.mesh.indices.data() + offset});
    }
  }

  std::vector<dvec3> position(npos);
  std::vector<bool> position_ok(npos, false);
  const auto check_position = [&](int i, int face_line) {
    if (i < 0 || static_cast<std::size_t>(i) >= npos)
      throw ObjError(face_line,
                     "a corner's vertex index is out of range (the file has " + std::to_string(npos) + " vertices)");
    const auto k = static_cast<std::size_t>(i);
    if (!position_ok[k]) {
      position[k] = dvec3(at.vertices[3 * k], at.vertices[3 * k + 1], at.vertices[3 * k + 2]);
      if (!std::isfinite(position[k].x) || !std::isfinite(position[k].y) || !std::isfinite(position[k].z))
        throw ObjError(line_of(lines.v, k), "the vertex's coordinates are not finite numbers");
      position_ok[k] = true;
    }
  };
  for (std::size_t k = 0; k < faces.size(); ++k)
    for (std::size_t c = 0; c < faces[k].corners; ++c) {
      const tinyobj::index_t& ix = faces[k].first[c];
      check_position(ix.vertex_index, faces[k].line);
      if (ix.normal_index >= 0 && static_cast<std::size_t>(ix.normal_index) >= nnorm)
        throw ObjError(faces[k].line,
                       "a corner's normal index is out of range (the file has " + std::to_string(nnorm) + " normals)");
      if (ix.normal_index < -1) throw ObjError(faces[k].line, "a corner's normal index is out of range");
    }

  // Each face as a fan from its first corner: (0, c, c + 1).
  struct Tri {
    const tinyobj::index_t* corner[3];
    int line;
  };
  std::vector<Tri> tris;
  for (std::size_t k = 0; k < faces.size(); ++k)
    for (std::size_t c = 1; c + 1 < faces[k].corners; ++c) {
      if (tris.size() == max_triangles)
        throw ObjError(faces[k].line, "the mesh has more than " + std::to_string(max_triangles) +
                                          " triangles, the limit of the scene");
      tris.push_back({{faces[k].first, faces[k].first + c, faces[k].first + c + 1}, faces[k].line});
    }

  // Area-weighted normals per position: Σ (b − a) × (c − a) over its faces.
  std::vector<dvec3> computed(npos, dvec3(0));
  for (const Tri& t : tris) {
    const dvec3 a = position[t.corner[0]->vertex_index], b = position[t.corner[1]->vertex_index],
                c = position[t.corner[2]->vertex_index];
    const dvec3 w = glm::cross(b - a, c - a);
    for (const auto* ix : t.corner) computed[static_cast<std::size_t>(ix->vertex_index)] += w;
  }

  // A face of no area covers no pixel (its projection has none either) and is
  // left out, so a vertex only such faces use needs no normal: a UV sphere's
  // pole, repeated once per segment, is such a vertex.
  ObjMesh out;
  Mesh& m = out.mesh;
  std::unordered_map<std::uint64_t, unsigned> index; // (position, normal + 1) → vertex
  for (const Tri& t : tris) {
    const dvec3 a = position[t.corner[0]->vertex_index], b = position[t.corner[1]->vertex_index],
                c = position[t.corner[2]->vertex_index];
    if (glm::cross(b - a, c - a) == dvec3(0)) continue;
    glm::uvec3 tri;
    for (int k = 0; k < 3; ++k) {
      const tinyobj::index_t ix = *t.corner[k];
      const std::uint64_t key = (std::uint64_t(ix.vertex_index) << 32) | std::uint64_t(ix.normal_index + 1);
      auto [it, fresh] = index.try_emplace(key, unsigned(m.positions.size()));
      if (fresh) {
        const auto v = static_cast<std::size_t>(ix.vertex_index);
        dvec3 n;
        if (ix.normal_index >= 0) {
          const auto j = static_cast<std::size_t>(ix.normal_index);
          if (!unit(dvec3(at.normals[3 * j], at.normals[3 * j + 1], at.normals[3 * j + 2]), n))
            throw ObjError(line_of(lines.vn, j), "the normal is zero or not finite");
        } else if (!unit(computed[v], n)) {
          throw ObjError(line_of(lines.v, v), "the vertex has no normal, and its faces' normals sum to zero "
                                              "(or overflow)");
        }
        m.positions.push_back(position[v]);
        m.normals.push_back(n);
      }
      tri[k] = it->second;
    }
    m.triangles.push_back(tri);
    out.lines.push_back(t.line);
  }
  if (m.triangles.empty()) throw ObjError(0, "has no faces with an area");
  return out;
}

} // namespace hwsim::render
