#include "convex_hull.hpp"

#include "centric/error.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <cstdlib>
#include <map>

namespace centric::collision_detail {

namespace {

// qhull's own state for one call; its messages go to a memory buffer for the error text.
class Qhull {
 public:
  Qhull() : err_(open_memstream(&text_, &size_)) { qh_zero(&qh_, err_); }
  ~Qhull() {
    qh_freeqhull(&qh_, !qh_ALL);
    int longs = 0, total = 0;
    qh_memfreeshort(&qh_, &longs, &total);
    if (err_) std::fclose(err_);
    std::free(text_);
  }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;

  // "Qt": triangulated output; "Pp": no precision warnings for nearly coplanar mesh faces.
  bool run(std::vector<double>& coordinates) {
    char options[] = "qhull Qt Pp";
    const int points = static_cast<int>(coordinates.size() / 3);
    return qh_new_qhull(&qh_, 3, points, coordinates.data(), False, options, nullptr, err_) == 0;
  }
  std::string message() {
    if (err_) std::fflush(err_);
    return text_ ? std::string(text_, size_) : std::string();
  }
  qhT* get() { return &qh_; }

 private:
  qhT qh_;
  char* text_ = nullptr;
  std::size_t size_ = 0;
  std::FILE* err_;
};

// The hull of the points, or nullopt with qhull's reason.
std::optional<ConvexHull> hull_of(const std::vector<Eigen::Vector3d>& points, std::string& why) {
  if (points.size() < 4) {
    why = "fewer than 4 points";
    return std::nullopt;
  }
  std::vector<double> coordinates;
  coordinates.reserve(3 * points.size());
  for (const Eigen::Vector3d& p : points) coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});
  Qhull q;
  if (!q.run(coordinates)) {
    why = q.message();
    return std::nullopt;
  }
  qhT* qh = q.get();
  ConvexHull hull;
  std::map<int, int> index;  // qhull's point id -> hull vertex
  facetT* facet = nullptr;
  FORALLfacets {
    if (facet->upperdelaunay || !facet->simplicial) continue;
    std::array<int, 3> tri{};
    int k = 0;
    vertexT* vertex = nullptr;
    vertexT** vertexp = nullptr;
    FOREACHvertex_(facet->vertices) {
      const int id = qh_pointid(qh, vertex->point);
      auto [it, added] = index.try_emplace(id, static_cast<int>(hull.vertices.size()));
      if (added) hull.vertices.push_back(points[static_cast<std::size_t>(id)]);
      if (k < 3) tri[static_cast<std::size_t>(k)] = it->second;
      ++k;
    }
    if (k != 3) continue;
    const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
    const Eigen::Vector3d& a = hull.vertices[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3d& b = hull.vertices[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3d& c = hull.vertices[static_cast<std::size_t>(tri[2])];
    if ((b - a).cross(c - a).dot(n) < 0.0) std::swap(tri[1], tri[2]);
    hull.triangles.push_back(tri);
    hull.normals.push_back(n);
    hull.offsets.push_back(-facet->offset);
  }
  if (hull.triangles.size() < 4) {
    why = "the points span no volume";
    return std::nullopt;
  }
  return hull;
}

// Why the points bound no volume, in the shape's terms: how many of them there are, and whether
// they lie at one point, on a line or in a plane (as the spread of the points about their
// mean tells); qhull's first line only when none of these is the reason.
std::string no_volume(const std::vector<Eigen::Vector3d>& points, const std::string& qhull_text) {
  const std::string n = std::to_string(points.size());
  const std::string intro = "has no volume (a collision shape needs one): its " + n + " vertices ";
  if (points.size() < 4) return intro + "are fewer than the 4 a solid has";
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) spread += (p - mean) * (p - mean).transpose();
  // The variances along the principal axes, smallest first. Only asked once qhull found no
  // hull, so a loose bound (a spread a millionth of the largest) tells rounding from a shape.
  const Eigen::Vector3d s = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvalues().cwiseMax(0.0);
  const double tiny = 1e-12 * s(2);
  if (s(2) == 0.0) return intro + "are all at one point";
  if (s(1) <= tiny) return intro + "lie on a line";
  if (s(0) <= tiny) return intro + "lie in a plane";
  const std::string first = qhull_text.substr(0, qhull_text.find('\n', qhull_text.find_first_not_of('\n')));
  return intro + "span too little volume for a hull (qhull: " + first + ")";
}

}  // namespace

std::optional<ConvexHull> try_convex_hull(const std::vector<Eigen::Vector3d>& points, std::string& why) {
  std::string qhull_text;
  auto hull = hull_of(points, qhull_text);
  if (!hull) why = no_volume(points, qhull_text);
  return hull;
}

ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points, const std::string& what) {
  std::string why;
  auto hull = try_convex_hull(points, why);
  if (!hull) throw InvalidArgument(what + ": " + why);
  return std::move(*hull);
}

std::optional<ConvexHull> offset_hull(const ConvexHull& hull, double by) {
  // By duality about a point c inside: the planes n.x <= o + by are the points n / (o + by -
  // n.c), and each face of those points' hull is a corner of the moved hull.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : hull.vertices) c += v;
  c /= static_cast<double>(hull.vertices.size());
  std::vector<Eigen::Vector3d> dual;
  dual.reserve(hull.normals.size());
  for (std::size_t i = 0; i < hull.normals.size(); ++i) {
    const double h = hull.offsets[i] + by - hull.normals[i].dot(c);
    if (!(h > 1e-12)) return std::nullopt;  // that face would pass the centre: too thin to inset
    dual.push_back(hull.normals[i] / h);
  }
  std::string why;
  const auto faces = hull_of(dual, why);
  if (!faces) return std::nullopt;
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(faces->triangles.size());
  for (std::size_t f = 0; f < faces->triangles.size(); ++f) {
    if (!(faces->offsets[f] > 0.0)) return std::nullopt;
    corners.push_back(c + faces->normals[f] / faces->offsets[f]);
  }
  return hull_of(corners, why);
}

}  // namespace centric::collision_detail
