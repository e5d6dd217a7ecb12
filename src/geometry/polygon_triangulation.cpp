#include "geometry/polygon_triangulation.h"

#include <cmath>

namespace prisme {
namespace {

using Point = glm::dvec2;

double cross(const Point& a, const Point& b, const Point& c) {  // (b - a) x (c - a)
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The polygon in its plane: the Newell normal (exact for planar polygons, a best fit for
// slightly warped ones) picks the axis to drop, and the other two are ordered so that the
// polygon is counter-clockwise in 2D.
std::vector<Point> project(const std::vector<Vec3>& corners) {
  glm::dvec3 n(0.0);
  for (size_t i = 0, n_ = corners.size(); i < n_; ++i) {
    glm::dvec3 a(corners[i]), b(corners[(i + 1) % n_]);
    n +=
        glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  int drop = std::abs(n.x) > std::abs(n.y) ? (std::abs(n.x) > std::abs(n.z) ? 0 : 2)
                                           : (std::abs(n.y) > std::abs(n.z) ? 1 : 2);
  int u = (drop + 1) % 3, v = (drop + 2) % 3;
  if (n[drop] < 0.0) std::swap(u, v);
  std::vector<Point> p(corners.size());
  for (size_t i = 0; i < corners.size(); ++i) p[i] = Point(corners[i][u], corners[i][v]);
  return p;
}

}  // namespace

std::vector<std::array<uint32_t, 3>> triangulatePolygon(const std::vector<Vec3>& corners) {
  const uint32_t n = static_cast<uint32_t>(corners.size());
  std::vector<std::array<uint32_t, 3>> triangles;
  if (n < 3) return triangles;
  triangles.reserve(n - 2);
  std::vector<Point> p = project(corners);
  std::vector<uint32_t> prev(n), next(n);
  for (uint32_t i = 0; i < n; ++i) prev[i] = (i + n - 1) % n, next[i] = (i + 1) % n;
  std::vector<bool> removed(n, false), reflex(n, false);
  auto isReflex = [&](uint32_t i) { return cross(p[prev[i]], p[i], p[next[i]]) <= 0.0; };
  // Only reflex corners can lie inside an ear; a corner once convex stays convex as
  // neighbours are clipped, so this list only shrinks (entries are dropped lazily).
  std::vector<uint32_t> reflexList;
  for (uint32_t i = 0; i < n; ++i)
    if ((reflex[i] = isReflex(i))) reflexList.push_back(i);

  auto isEar = [&](uint32_t i) {
    if (reflex[i]) return false;
    uint32_t a = prev[i], c = next[i];
    const Point &pa = p[a], &pb = p[i], &pc = p[c];
    for (uint32_t r : reflexList) {
      if (removed[r] || !reflex[r] || r == a || r == c) continue;
      const Point& q = p[r];
      if (q == pa || q == pb || q == pc) continue;  // a duplicate corner touches, not inside
      if (cross(pa, pb, q) >= 0.0 && cross(pb, pc, q) >= 0.0 && cross(pc, pa, q) >= 0.0)
        return false;
    }
    return true;
  };

  uint32_t remaining = n, cursor = 0, sinceLastEar = 0;
  while (remaining > 3) {
    // A full turn without an ear: the polygon is self-intersecting or numerically degenerate;
    // clipping the current corner anyway keeps the count of triangles and terminates.
    bool stalled = sinceLastEar > remaining;
    if (!isEar(cursor) && !stalled) {
      cursor = next[cursor];
      ++sinceLastEar;
      continue;
    }
    uint32_t a = prev[cursor], c = next[cursor];
    triangles.push_back({a, cursor, c});
    removed[cursor] = true;
    next[a] = c;
    prev[c] = a;
    --remaining;
    sinceLastEar = 0;
    if (reflex[a]) reflex[a] = isReflex(a);
    if (reflex[c]) reflex[c] = isReflex(c);
    // Compact the reflex list now and then so that dead entries do not dominate the scans.
    if (reflexList.size() > 64 && reflexList.size() > 2 * remaining) {
      std::vector<uint32_t> live;
      for (uint32_t r : reflexList)
        if (!removed[r] && reflex[r]) live.push_back(r);
      reflexList.swap(live);
    }
    cursor = a;  // the neighbours are the likeliest new ears
  }
  uint32_t a = prev[cursor], c = next[cursor];
  triangles.push_back({a, cursor, c});
  return triangles;
}

}  // namespace prisme
