// Shared helpers for the tests: data paths, temporary files, the command line in-process, and
// independent (brute-force) computations of the quality measures to check the kernel against.
#pragma once

#include <holdfast/contact.h>
#include <holdfast/model.h>
#include <holdfast/random.h>
#include <holdfast/result.h>

#include <Eigen/Core>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace holdfast::test {

// datasets/NAME in the source tree.
std::string dataset(const std::string& name);
bool contains(const std::string& text, const std::string& part);

// What an InputError thrown by `make` said; a test failure (and thrown = false) when `make`
// throws something else or nothing.
struct Caught {
  bool thrown = false;
  std::string message;
  std::string file;
  long line = -1;
};
Caught input_error(const std::function<void()>& make);

// datasets/NAME loaded and refined `refinement` times, ready for a Problem.
std::shared_ptr<const Model> shared_dataset(const std::string& name, int refinement = 0);
// Default contact settings with the given friction and cone size.
ContactSettings contact_settings(double mu, int cone_edges = 8);
// ../shared/meshes/NAME; empty when the folder is missing (tests then GTEST_SKIP).
std::string shared_mesh(const std::string& name);

// A fresh folder for the running test, removed at the end of the program.
std::string temp_dir();
void write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);
std::vector<std::string> list_dir(const std::string& dir);
// A CSV file (runs.csv, a report's table) as rows of fields named by its header.
std::vector<std::map<std::string, std::string>> read_csv_rows(const std::string& path);

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};
// `text` with every run of white space one space: help text, wrapped to the terminal, as one line.
std::string unwrapped(const std::string& text);
// Runs `holdfast ARGS...` in-process (fast); `run_cli_process` spawns the built program.
CliRun run_cli(const std::vector<std::string>& args);
CliRun run_cli_process(const std::vector<std::string>& args);
// A refusal as the SPEC asks of every command: exit status 2, nothing on standard output, exactly
// one line on standard error, containing every one of `parts`; `what` names the case on failure.
void expect_usage_error(const CliRun& run, const std::vector<std::string>& parts, const std::string& what);
// The same for `holdfast ARGS...` run in-process, named by its command line.
void expect_usage_error(const std::vector<std::string>& args, const std::vector<std::string>& parts);

// --- Determinism ------------------------------------------------------------------------------

// Two traces point for point, apart from the seconds: evaluations, force closure and value.
void expect_same_trace(const std::vector<TracePoint>& a, const std::vector<TracePoint>& b, const std::string& what = "");
// Two results of the same solve: chosen elements, Q1, evaluations and the trace, apart from timings.
void expect_same_result(const Result& a, const Result& b, const std::string& what = "");

// --- Sets and point sets for the kernel tests -----------------------------------------------

// m distinct ids of 0..n-1, the first m of a seeded shuffle (in drawn order, not sorted).
std::vector<int> random_subset(Rng& rng, int n, int m);
// The 2^d vertices (+-1, ..., +-1) of the cube [-1, 1]^d, as columns: Q1 = 1, Q2 = 2^d.
Eigen::MatrixXd hypercube_vertices(int d);
// The 2d vertices +-e_i of the cross-polytope, as columns: Q1 = 1/sqrt(d).
Eigen::MatrixXd cross_polytope_vertices(int d);
// The largest column norm of W (the wrench scale tolerances are taken against).
double largest_norm(const Eigen::MatrixXd& wrenches);
// d + 1 points (columns) about the origin: 2 e_i plus uniform noise in [-1, 1) on every entry
// (drawn column by column), and the last minus their sum, so that weights 1/(d + 1) balance at 0.
Eigen::MatrixXd simplex_about_origin(Rng& rng, int d);
// The facet planes a . x = 1 of the simplex of d + 1 columns with the origin inside, a_j that of
// the facet omitting vertex j: the facet's distance from the origin is 1 / |a_j|.
std::vector<Eigen::VectorXd> simplex_facet_planes(const Eigen::MatrixXd& simplex);

// --- Independent computations, deliberately naive -------------------------------------------

// Q1 by enumerating every hyperplane through d affinely independent points of W (d x n) and
// keeping the supporting ones: Q1 = the smallest distance from the origin to a supporting
// hyperplane with the origin strictly inside, and 0 when the origin is on or beyond one (or W
// does not span the space). Exponential in n: for small sets only.
double brute_force_q1(const Eigen::MatrixXd& wrenches);

// The distance from the origin to conv(P), by enumerating the affinely independent subsets of
// up to d + 1 points. Exponential in n: for small sets only.
double brute_force_distance(const Eigen::MatrixXd& points);

// Volume of conv(W) for 3 x n points (the wrench space of 2D objects), from the supporting
// planes found by enumeration: each facet's polygon area times its distance from an interior
// point, over 3.
double brute_force_volume_3d(const Eigen::MatrixXd& wrenches);

// The same model with every vertex mapped by x -> scale * R x + t (2D models use the top-left
// 2 x 2 block of R and t's first two entries).
Model transformed(const Model& model, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
                  double scale = 1.0);
// The same model with its orientation reversed: 2D vertex order reversed (element i becomes
// n - 1 - i), 3D triangles rewound (ids kept).
Model reversed(const Model& model);
// Element id in reversed(model) of element `e` of `model`.
int reversed_id(const Model& model, int e);

Eigen::Matrix3d rotation(double angle, const Eigen::Vector3d& axis);

}  // namespace holdfast::test
