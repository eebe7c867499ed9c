#include "test_support.h"

#include "app.h"

#include <harness/csv.h>

#include <holdfast/errors.h>
#include <holdfast/model_io.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace holdfast::test {

std::string dataset(const std::string& name) { return std::string(HOLDFAST_DATASETS_DIR) + "/" + name; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

Caught input_error(const std::function<void()>& make) {
  Caught caught;
  try {
    make();
  } catch (const InputError& error) {
    caught.thrown = true;
    caught.message = error.what();
    caught.file = error.file();
    caught.line = error.line();
    return caught;
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected InputError, got another exception: " << error.what();
    return caught;
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return caught;
}

std::shared_ptr<const Model> shared_dataset(const std::string& name, int refinement) {
  return std::make_shared<const Model>(refine(load_model(dataset(name)), refinement));
}

ContactSettings contact_settings(double mu, int cone_edges) {
  ContactSettings settings;
  settings.mu = mu;
  settings.cone_edges = cone_edges;
  return settings;
}

std::string shared_mesh(const std::string& name) {
  const std::string path = std::string(HOLDFAST_SHARED_MESHES_DIR) + "/" + name;
  return fs::exists(path) ? path : std::string();
}

namespace {
struct TempRoot {
  fs::path path;
  TempRoot() {
    std::string pattern = (fs::temp_directory_path() / "holdfast-tests-XXXXXX").string();
    path = ::mkdtemp(pattern.data());
  }
  ~TempRoot() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};
}  // namespace

std::string temp_dir() {
  static TempRoot root;
  static int counter = 0;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
  std::replace(name.begin(), name.end(), '/', '_');
  const fs::path dir = root.path / (name + "-" + std::to_string(counter++));
  fs::create_directories(dir);
  return dir.string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> list_dir(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::map<std::string, std::string>> read_csv_rows(const std::string& path) {
  const auto records = harness::parse_csv(read_text(path), path);
  std::vector<std::map<std::string, std::string>> rows;
  for (std::size_t i = 1; i < records.size(); ++i) {
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < records[0].fields.size() && k < records[i].fields.size(); ++k) {
      row[records[0].fields[k]] = records[i].fields[k];
    }
    rows.push_back(row);
  }
  return rows;
}

std::string unwrapped(const std::string& text) {
  std::string flat;
  for (const char c : text) {
    const bool space = std::isspace(static_cast<unsigned char>(c));
    if (!space || (!flat.empty() && flat.back() != ' ')) flat.push_back(space ? ' ' : c);
  }
  return flat;
}

CliRun run_cli(const std::vector<std::string>& args) {
  std::vector<const char*> argv = {"holdfast"};
  for (const auto& arg : args) argv.push_back(arg.c_str());
  std::ostringstream out, err;
  CliRun run;
  run.status = cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  run.out = out.str();
  run.err = err.str();
  return run;
}

CliRun run_cli_process(const std::vector<std::string>& args) {
  const std::string dir = temp_dir();
  std::string command = std::string("'") + HOLDFAST_CLI + "'";
  for (const auto& arg : args) command += " '" + arg + "'";
  command += " >'" + dir + "/out' 2>'" + dir + "/err' </dev/null";
  const int raw = std::system(command.c_str());
  CliRun run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  run.out = read_text(dir + "/out");
  run.err = read_text(dir + "/err");
  return run;
}

void expect_usage_error(const CliRun& run, const std::vector<std::string>& parts, const std::string& what) {
  EXPECT_EQ(run.status, 2) << what << "\nerr: " << run.err;
  EXPECT_TRUE(run.out.empty()) << what << "\nout: " << run.out;
  ASSERT_FALSE(run.err.empty()) << what;
  EXPECT_EQ(run.err.back(), '\n') << what << "\nerr: " << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << what << "\nerr: " << run.err;
  for (const auto& part : parts) {
    EXPECT_TRUE(contains(run.err, part)) << what << ": '" << part << "' not in: " << run.err;
  }
}

void expect_usage_error(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
  std::string command = "holdfast";
  for (const auto& arg : args) command += " " + arg;
  expect_usage_error(run_cli(args), parts, command);
}

void expect_same_trace(const std::vector<TracePoint>& a, const std::vector<TracePoint>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].evaluations, b[i].evaluations) << what << ", trace point " << i;
    EXPECT_EQ(a[i].force_closure, b[i].force_closure) << what << ", trace point " << i;
    EXPECT_EQ(a[i].value, b[i].value) << what << ", trace point " << i;
  }
}

void expect_same_result(const Result& a, const Result& b, const std::string& what) {
  EXPECT_EQ(a.elements, b.elements) << what;
  EXPECT_EQ(a.quality.q1, b.quality.q1) << what;
  EXPECT_EQ(a.evaluations, b.evaluations) << what;
  expect_same_trace(a.trace, b.trace, what);
}

std::vector<int> random_subset(Rng& rng, int n, int m) {
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  rng.shuffle(all);
  all.resize(m);
  return all;
}

Eigen::MatrixXd simplex_about_origin(Rng& rng, int d) {
  Eigen::MatrixXd p(d, d + 1);
  for (int i = 0; i < d; ++i) {
    for (int r = 0; r < d; ++r) p(r, i) = 2 * rng.uniform() - 1 + (r == i ? 2.0 : 0.0);
  }
  p.col(d) = -p.leftCols(d).rowwise().sum();
  return p;
}

std::vector<Eigen::VectorXd> simplex_facet_planes(const Eigen::MatrixXd& simplex) {
  const auto d = simplex.rows();
  std::vector<Eigen::VectorXd> planes;
  for (Eigen::Index omit = 0; omit <= d; ++omit) {
    Eigen::MatrixXd facet(d, d);
    for (Eigen::Index i = 0, c = 0; i <= d; ++i) {
      if (i != omit) facet.col(c++) = simplex.col(i);
    }
    // Through its d vertices: a = facet^-T 1.
    planes.push_back(facet.transpose().fullPivLu().solve(Eigen::VectorXd::Ones(d)));
  }
  return planes;
}

Eigen::MatrixXd hypercube_vertices(int d) {
  Eigen::MatrixXd points(d, 1 << d);
  for (int v = 0; v < (1 << d); ++v) {
    for (int r = 0; r < d; ++r) points(r, v) = (v >> r) & 1 ? 1.0 : -1.0;
  }
  return points;
}

Eigen::MatrixXd cross_polytope_vertices(int d) {
  Eigen::MatrixXd points = Eigen::MatrixXd::Zero(d, 2 * d);
  for (int r = 0; r < d; ++r) {
    points(r, 2 * r) = 1.0;
    points(r, 2 * r + 1) = -1.0;
  }
  return points;
}

double largest_norm(const Eigen::MatrixXd& wrenches) {
  return wrenches.cols() == 0 ? 0.0 : std::sqrt(wrenches.colwise().squaredNorm().maxCoeff());
}

namespace {

// Calls visit(indices) for every k-subset of {0..n-1}.
void for_each_subset(int n, int k, const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> subset(k);
  std::function<void(int, int)> recurse = [&](int position, int from) {
    if (position == k) {
      visit(subset);
      return;
    }
    for (int i = from; i <= n - (k - position); ++i) {
      subset[position] = i;
      recurse(position + 1, i + 1);
    }
  };
  recurse(0, 0);
}

struct Plane {
  Eigen::VectorXd normal;  // unit
  double offset = 0.0;     // normal . x = offset on the plane
};

// The hyperplane through the given d points, if they are affinely independent.
bool plane_through(const Eigen::MatrixXd& points, Plane& plane) {
  const Eigen::Index d = points.rows();
  Eigen::MatrixXd differences(d, d - 1);
  for (Eigen::Index i = 1; i < d; ++i) differences.col(i - 1) = points.col(i) - points.col(0);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(differences.transpose(), Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  if (s.size() < d - 1 || s(d - 2) < 1e-10 * std::max(1.0, s(0))) return false;
  plane.normal = svd.matrixV().col(d - 1);
  plane.offset = plane.normal.dot(points.col(0));
  return true;
}

// Supporting planes of conv(W) with outward normals, deduplicated; none when W is flat.
std::vector<Plane> supporting_planes(const Eigen::MatrixXd& w) {
  const int d = static_cast<int>(w.rows()), n = static_cast<int>(w.cols());
  const double scale = largest_norm(w);
  const double tolerance = 1e-9 * scale;
  std::vector<Plane> planes;
  if (n < d) return planes;
  bool flat = false;
  for_each_subset(n, d, [&](const std::vector<int>& subset) {
    Eigen::MatrixXd points(d, d);
    for (int i = 0; i < d; ++i) points.col(i) = w.col(subset[i]);
    Plane plane;
    if (!plane_through(points, plane)) return;
    const Eigen::VectorXd values = w.transpose() * plane.normal;
    const double above = values.maxCoeff() - plane.offset, below = plane.offset - values.minCoeff();
    if (above <= tolerance && below <= tolerance) flat = true;  // every point on one hyperplane
    if (above > tolerance && below > tolerance) return;  // points on both sides: not supporting
    if (above > tolerance) {                              // all below: flip to an outward normal
      plane.normal = -plane.normal;
      plane.offset = -plane.offset;
    }
    for (const auto& known : planes) {
      if ((known.normal - plane.normal).norm() < 1e-9 && std::abs(known.offset - plane.offset) < tolerance) return;
    }
    planes.push_back(plane);
  });
  if (flat) planes.clear();  // conv(W) has no interior: no facets, no ball, no volume
  return planes;
}

}  // namespace

double brute_force_q1(const Eigen::MatrixXd& wrenches) {
  const auto planes = supporting_planes(wrenches);
  if (planes.empty()) return 0.0;
  double q1 = std::numeric_limits<double>::infinity();
  for (const auto& plane : planes) q1 = std::min(q1, plane.offset);  // distance of the origin inside
  const double scale = largest_norm(wrenches);
  return q1 > 1e-12 * scale ? q1 : 0.0;
}

// The nearest point lies in the relative interior of the hull of some affinely independent
// subset, where it is the affine projection of the origin with positive weights.
double brute_force_distance(const Eigen::MatrixXd& p) {
  const int n = static_cast<int>(p.cols()), d = static_cast<int>(p.rows());
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> subset;
  std::function<void(int)> recurse = [&](int from) {
    if (!subset.empty()) {
      const Eigen::Index s = static_cast<Eigen::Index>(subset.size());
      Eigen::MatrixXd diff(d, s - 1);
      for (Eigen::Index i = 1; i < s; ++i) diff.col(i - 1) = p.col(subset[i]) - p.col(subset[0]);
      Eigen::VectorXd a = Eigen::VectorXd::Zero(s - 1);
      bool independent = true;
      if (s > 1) {
        Eigen::FullPivHouseholderQR<Eigen::MatrixXd> qr(diff);
        independent = qr.rank() == s - 1;
        if (independent) a = qr.solve(-Eigen::VectorXd(p.col(subset[0])));
      }
      if (independent && 1.0 - a.sum() >= -1e-12 && (a.array() >= -1e-12).all()) {
        best = std::min(best, (p.col(subset[0]) + diff * a).norm());
      }
    }
    if (static_cast<int>(subset.size()) == d + 1) return;
    for (int i = from; i < n; ++i) {
      subset.push_back(i);
      recurse(i + 1);
      subset.pop_back();
    }
  };
  recurse(0);
  return best;
}

double brute_force_volume_3d(const Eigen::MatrixXd& w) {
  if (w.rows() != 3) throw std::invalid_argument("brute_force_volume_3d takes 3 x n points");
  const auto planes = supporting_planes(w);
  if (planes.empty()) return 0.0;
  const Eigen::Vector3d inside = w.rowwise().mean();
  const double scale = largest_norm(w);
  double volume = 0.0;
  for (const auto& plane : planes) {
    // The facet polygon: points on the plane, ordered by angle about their mean.
    std::vector<Eigen::Vector3d> on_plane;
    for (Eigen::Index i = 0; i < w.cols(); ++i) {
      if (std::abs(plane.normal.dot(w.col(i)) - plane.offset) < 1e-9 * scale) on_plane.push_back(w.col(i));
    }
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : on_plane) centre += p;
    centre /= static_cast<double>(on_plane.size());
    const Eigen::Vector3d n = plane.normal;
    const Eigen::Vector3d u = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(n).normalized();
    const Eigen::Vector3d v = n.cross(u);
    std::vector<std::array<double, 2>> flat;
    for (const auto& p : on_plane) flat.push_back({(p - centre).dot(u), (p - centre).dot(v)});
    // 2D convex hull (monotone chain) of the facet's points, then its area.
    std::sort(flat.begin(), flat.end());
    auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
      return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    };
    std::vector<std::array<double, 2>> hull(2 * flat.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < flat.size(); ++i) {
      while (k >= 2 && cross(hull[k - 2], hull[k - 1], flat[i]) <= 0) --k;
      hull[k++] = flat[i];
    }
    for (std::size_t i = flat.size() - 1, t = k + 1; i > 0; --i) {
      while (k >= t && cross(hull[k - 2], hull[k - 1], flat[i - 1]) <= 0) --k;
      hull[k++] = flat[i - 1];
    }
    hull.resize(k > 0 ? k - 1 : 0);
    double area = 0.0;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const auto& a = hull[i];
      const auto& b = hull[(i + 1) % hull.size()];
      area += a[0] * b[1] - a[1] * b[0];
    }
    volume += std::abs(area) / 2.0 * (plane.offset - n.dot(inside)) / 3.0;
  }
  return volume;
}

Model transformed(const Model& model, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                  double scale) {
  if (model.dimension() == 2) {
    std::vector<Eigen::Vector2d> vertices;
    for (const auto& v : model.vertices()) {
      vertices.push_back(scale * rotation.topLeftCorner<2, 2>() * v.head<2>() + translation.head<2>());
    }
    return Model::polygon(vertices, model.source());
  }
  std::vector<Eigen::Vector3d> vertices;
  for (const auto& v : model.vertices()) vertices.push_back(scale * rotation * v + translation);
  return Model::mesh(vertices, model.triangles(), model.source());
}

Model reversed(const Model& model) {
  if (model.dimension() == 2) {
    std::vector<Eigen::Vector2d> vertices;
    for (auto it = model.vertices().rbegin(); it != model.vertices().rend(); ++it) vertices.push_back(it->head<2>());
    return Model::polygon(vertices, model.source());
  }
  auto triangles = model.triangles();
  for (auto& t : triangles) std::swap(t[1], t[2]);
  return Model::mesh(model.vertices(), triangles, model.source());
}

int reversed_id(const Model& model, int e) {
  // Reversed vertex j is old vertex n-1-j, so reversed segment j (j -> j+1) is old segment
  // n-2-j (n-1-j <- n-2-j) for j < n-1, and reversed segment n-1 is old segment n-1.
  if (model.dimension() == 3) return e;
  const int n = model.element_count();
  return e == n - 1 ? n - 1 : n - 2 - e;
}

Eigen::Matrix3d rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

}  // namespace holdfast::test
