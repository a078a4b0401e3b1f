#include "mesh_shape.h"

#include <gmpxx.h>

#include <cmath>
#include <map>
#include <tuple>

#include "mesh.h"

namespace ro {
namespace {

// Sign of (p - a) . ((b - a) x (c - a)): positive when p is in front of the face a, b, c
// (counter-clockwise seen from the front). The double evaluation's error is far below 1e-12 of
// its permanent (float inputs, products exact in double); only near-zero cases go to GMP.
int orient3d(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 p) {
  const double bx = double(b.x) - a.x, by = double(b.y) - a.y, bz = double(b.z) - a.z;
  const double cx = double(c.x) - a.x, cy = double(c.y) - a.y, cz = double(c.z) - a.z;
  const double px = double(p.x) - a.x, py = double(p.y) - a.y, pz = double(p.z) - a.z;
  const double det = px * (by * cz - bz * cy) + py * (bz * cx - bx * cz) + pz * (bx * cy - by * cx);
  const double perm = std::fabs(px) * (std::fabs(by * cz) + std::fabs(bz * cy)) +
                      std::fabs(py) * (std::fabs(bz * cx) + std::fabs(bx * cz)) +
                      std::fabs(pz) * (std::fabs(bx * cy) + std::fabs(by * cx));
  if (det > 1e-12 * perm) return 1;
  if (-det > 1e-12 * perm) return -1;
  const mpq_class ax(a.x), ay(a.y), az(a.z);
  const mpq_class qbx = mpq_class(b.x) - ax, qby = mpq_class(b.y) - ay, qbz = mpq_class(b.z) - az;
  const mpq_class qcx = mpq_class(c.x) - ax, qcy = mpq_class(c.y) - ay, qcz = mpq_class(c.z) - az;
  const mpq_class qpx = mpq_class(p.x) - ax, qpy = mpq_class(p.y) - ay, qpz = mpq_class(p.z) - az;
  const mpq_class e = qpx * (qby * qcz - qbz * qcy) + qpy * (qbz * qcx - qbx * qcz) + qpz * (qbx * qcy - qby * qcx);
  return sgn(e);
}

bool closed_surface(const Mesh& mesh, const std::vector<std::uint32_t>& welded) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const glm::uvec3& t : mesh.triangles) {
    const std::uint32_t v[3] = {welded[t.x], welded[t.y], welded[t.z]};
    for (int k = 0; k < 3; ++k) {
      if (v[k] == v[(k + 1) % 3]) return false;  // a collapsed edge: not a 2-manifold
      if (++directed[{v[k], v[(k + 1) % 3]}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed)
    if (!directed.count({edge.second, edge.first})) return false;  // a boundary edge
  return true;
}

}  // namespace

void analyse_shape(Mesh& mesh) {
  MeshShape& s = mesh.shape;
  s = MeshShape{};
  s.analysed = true;
  std::map<std::tuple<float, float, float>, std::uint32_t> ids;
  std::vector<glm::vec3> points;
  s.welded.resize(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    glm::vec3 p = mesh.positions[i] + glm::vec3(0.0f);  // -0 + 0 = +0: one key for both zeros
    auto [it, fresh] = ids.try_emplace({p.x, p.y, p.z}, std::uint32_t(points.size()));
    if (fresh) points.push_back(p);
    s.welded[i] = it->second;
  }
  s.welded_count = std::uint32_t(points.size());
  if (!points.empty()) s.lo = s.hi = points[0];
  for (const glm::vec3& p : points) s.lo = glm::min(s.lo, p), s.hi = glm::max(s.hi, p);
  s.closed = closed_surface(mesh, s.welded);
  if (!s.closed) {
    s.why_not_convex = "not a closed surface";
    return;
  }
  if (double(mesh.triangles.size()) * double(points.size()) > double(1 << 24)) {
    s.why_not_convex = "too large to check for convexity (faces x vertices above 2^24)";
    return;
  }
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a = points[s.welded[t.x]], b = points[s.welded[t.y]], c = points[s.welded[t.z]];
    for (const glm::vec3& p : points)
      if (orient3d(a, b, c, p) > 0) {
        s.why_not_convex = "not convex (a vertex lies in front of a face's plane)";
        return;
      }
  }
  s.convex = true;
}

}  // namespace ro
