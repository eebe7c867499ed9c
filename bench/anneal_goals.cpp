// The goals of the annealing solver (issue 7), measured:
//   small      at its default budget, anneal against the exhaustive optimum on small models (every
//              model of datasets/ refined as far as C(n, m) stays within 2,000,000, m 3 to 6,
//              several mu): the mean and the worst of Q1 / optimum over cases and seeds;
//   reference  on the paper's five objects, the paper's swap (three starts, every element visited,
//              at most 200 visits on the dodecahedron and 300 on the pawn) and anneal given the
//              evaluations the swap used: the mean of anneal's Q1 / swap's Q1.
//
//   build/bench/holdfast_anneal_goals small|reference [--seeds N] [--jobs N] [--set NAME=VALUE]...
//                                      [--optima FILE] [--only TEXT] [--rows] [--solver ID]
//
// Every run is on one thread, seeded 1 to N (printed in the summary); results do not depend on
// --jobs. --set passes an anneal setting (to compare variants); --solver scores another solver
// against the optimum in `small` (its settings through --set); --optima keeps the exhaustive optima in
// a file, so that a second run does not compute them again; --only keeps the cases whose label
// contains TEXT; --rows prints every case.
#include <exhaustive/exhaustive.h>
#include <holdfast/model_io.h>
#include <holdfast/problem.h>
#include <registry.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace holdfast;

namespace {

struct Case {
  std::string model;
  int refinement = 0;
  int points = 0;
  double mu = 0.0;
  long long max_visits = 0;  // of the swap, 0 = every element

  std::string label() const {
    char text[160];
    std::snprintf(text, sizeof text, "%s r%d m%d mu%.2f", model.c_str(), refinement, points, mu);
    return text;
  }
};

struct Arguments {
  std::string goal;
  int seeds = 3;
  int jobs = 1;
  ParamMap settings;
  std::string optima;
  std::string only;  // cases whose label contains this
  std::string solver = "anneal";  // small: the solver to score against the optimum
  bool rows = false;
};

Arguments parse(int argc, char** argv) {
  Arguments arguments;
  if (argc < 2) throw std::invalid_argument("usage: holdfast_anneal_goals small|reference [--seeds N] [--jobs N] "
                                            "[--set NAME=VALUE]... [--optima FILE] [--only TEXT] [--rows] [--solver ID]");
  arguments.goal = argv[1];
  if (arguments.goal != "small" && arguments.goal != "reference") {
    throw std::invalid_argument("the goal must be small or reference, not '" + arguments.goal + "'");
  }
  for (int i = 2; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--seeds") {
      arguments.seeds = std::stoi(value());
    } else if (flag == "--jobs") {
      arguments.jobs = std::max(1, std::stoi(value()));
    } else if (flag == "--set") {
      const std::string setting = value();
      const auto equals = setting.find('=');
      if (equals == std::string::npos) throw std::invalid_argument("--set takes NAME=VALUE, not '" + setting + "'");
      arguments.settings[setting.substr(0, equals)] = setting.substr(equals + 1);
    } else if (flag == "--optima") {
      arguments.optima = value();
    } else if (flag == "--solver") {
      arguments.solver = value();
    } else if (flag == "--only") {
      arguments.only = value();
    } else if (flag == "--rows") {
      arguments.rows = true;
    } else {
      throw std::invalid_argument("unknown flag " + flag);
    }
  }
  return arguments;
}

std::shared_ptr<const Model> load(const std::string& name, int refinement) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, int>, std::shared_ptr<const Model>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{name, refinement}];
  if (!slot) slot = std::make_shared<const Model>(refine(load_model(std::string(HOLDFAST_DATASETS_DIR) + "/" + name), refinement));
  return slot;
}

// Every small model, refined as far as C(n, m) stays within the exhaustive solver's default
// limit (and n >= 2m, so that there is a choice to make), for m = 3 to 6 and three mu.
std::vector<Case> small_cases() {
  struct Base {
    std::string name;
    int elements, growth;  // elements before refinement, and the factor of one refinement
  };
  const std::vector<Base> models = {{"triangle.xy", 3, 2},     {"lshape.xy", 6, 2},     {"rectangle-3x1.xy", 8, 2},
                                    {"square.xy", 4, 2},       {"tetrahedron.off", 4, 4}, {"octahedron.off", 8, 4},
                                    {"cube.off", 12, 4},       {"dodecahedron-60.off", 60, 4}};
  std::vector<Case> cases;
  for (const auto& model : models) {
    for (int m = 3; m <= 6; ++m) {
      int chosen = -1;
      long long n = model.elements;
      for (int r = 0; r <= 6; ++r, n *= model.growth) {
        if (n >= 2 * m && binomial(static_cast<std::uint64_t>(n), static_cast<std::uint64_t>(m)) <= 2'000'000) chosen = r;
      }
      if (chosen < 0) continue;
      for (double mu : {0.1, 0.3, 0.5}) cases.push_back({model.name, chosen, m, mu, 0});
    }
  }
  return cases;
}

// The paper's objects with its visit limits, at m and mu across its ranges.
std::vector<Case> reference_cases() {
  const std::vector<std::pair<std::string, long long>> objects = {{"rectangle-3x1-256.xy", 0},
                                                                  {"ellipse-2x1-400.xy", 0},
                                                                  {"tetrahedron-256.off", 0},
                                                                  {"dodecahedron-960.off", 200},
                                                                  {"pawn-1248.off", 300}};
  std::vector<Case> cases;
  for (const auto& [name, visits] : objects) {
    for (int m : {4, 6, 8, 10}) {
      for (double mu : {0.05, 0.1, 0.2}) cases.push_back({name, 0, m, mu, visits});
    }
  }
  return cases;
}

Problem problem_of(const Case& c) {
  ContactSettings contact;
  contact.mu = c.mu;
  return Problem(load(c.model, c.refinement), contact, c.points);
}

RunSettings one_thread(std::uint64_t seed = 1) {
  RunSettings run;
  run.seed = seed;
  run.threads = 1;
  return run;
}

// Runs `work(i)` for i in [0, count) on `jobs` threads.
void parallel(int count, int jobs, const std::function<void(int)>& work) {
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) work(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < jobs; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
}

std::map<std::string, Score> read_optima(const std::string& path) {
  std::map<std::string, Score> optima;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    std::istringstream values(line.substr(tab + 1));
    Score score;
    values >> score.resists >> score.value;
    optima[line.substr(0, tab)] = score;
  }
  return optima;
}

void write_optima(const std::string& path, const std::map<std::string, Score>& optima) {
  std::ofstream out(path);
  out.precision(17);
  for (const auto& [label, score] : optima) out << label << '\t' << score.resists << ' ' << score.value << '\n';
}

std::vector<Case> selected(std::vector<Case> cases, const std::string& only) {
  cases.erase(std::remove_if(cases.begin(), cases.end(),
                             [&](const Case& c) { return c.label().find(only) == std::string::npos; }),
              cases.end());
  return cases;
}

int run_small(const Arguments& arguments) {
  const std::vector<Case> cases = selected(small_cases(), arguments.only);
  std::map<std::string, Score> optima = arguments.optima.empty() ? std::map<std::string, Score>{} : read_optima(arguments.optima);
  std::vector<Score> optimum(cases.size());
  std::vector<char> known_optimum(cases.size(), 0);
  std::vector<std::vector<double>> ratios(cases.size());
  std::vector<long long> evaluations(cases.size(), 0);
  std::mutex mutex;
  parallel(static_cast<int>(cases.size()), arguments.jobs, [&](int i) {
    const Problem problem = problem_of(cases[i]);
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto known = optima.find(cases[i].label());
      if (known != optima.end()) {
        optimum[i] = known->second;
        known_optimum[i] = 1;
      }
    }
    if (!known_optimum[i]) {
      const Result best = ExhaustiveSolver({}, one_thread()).solve(problem, Termination{});
      optimum[i] = problem.score(best.quality);
      std::lock_guard<std::mutex> lock(mutex);
      optima[cases[i].label()] = optimum[i];
    }
    if (!optimum[i].resists) return;  // no force-closure set: no ratio to take
    for (int seed = 1; seed <= arguments.seeds; ++seed) {
      const Result annealed = make_solver(arguments.solver, arguments.settings, one_thread(seed))->solve(problem, Termination{});
      ratios[i].push_back(annealed.quality.q1 / optimum[i].value);
      evaluations[i] += annealed.evaluations;
    }
  });
  if (!arguments.optima.empty()) write_optima(arguments.optima, optima);

  double sum = 0.0, worst = 1.0;
  int runs = 0, closure_cases = 0, optimal_runs = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (ratios[i].empty()) {
      if (arguments.rows) std::printf("%-40s no force-closure set\n", cases[i].label().c_str());
      continue;
    }
    ++closure_cases;
    double case_sum = 0.0, case_worst = 1.0;
    for (double ratio : ratios[i]) {
      case_sum += ratio;
      case_worst = std::min(case_worst, ratio);
      optimal_runs += ratio >= 1.0 - 1e-9 ? 1 : 0;
    }
    sum += case_sum;
    runs += static_cast<int>(ratios[i].size());
    worst = std::min(worst, case_worst);
    if (arguments.rows) {
      std::printf("%-40s n %4d optimum %.6g  mean %.4f worst %.4f  evaluations %lld\n", cases[i].label().c_str(),
                  problem_of(cases[i]).model().element_count(), optimum[i].value, case_sum / ratios[i].size(),
                  case_worst, evaluations[i] / static_cast<long long>(ratios[i].size()));
    }
  }
  std::printf("small models: %d cases with a force-closure optimum (of %zu), seeds 1 to %d: mean Q1/optimum %.4f, worst "
              "%.4f, optimum reached in %d of %d runs\n",
              closure_cases, cases.size(), arguments.seeds, sum / runs, worst, optimal_runs, runs);
  return 0;
}

int run_reference(const Arguments& arguments) {
  const std::vector<Case> cases = selected(reference_cases(), arguments.only);
  std::vector<double> swap_q1(cases.size(), 0.0);
  std::vector<long long> swap_evaluations(cases.size(), 0);
  std::vector<std::vector<double>> ratios(cases.size());
  parallel(static_cast<int>(cases.size()), arguments.jobs, [&](int i) {
    const Problem problem = problem_of(cases[i]);
    Termination paper;
    if (cases[i].max_visits) paper.max_visits = cases[i].max_visits;
    const Result swapped = make_solver("swap", {}, one_thread())->solve(problem, paper);
    swap_q1[i] = swapped.quality.q1;
    swap_evaluations[i] = swapped.evaluations;
    Termination same;
    same.max_evaluations = swapped.evaluations;
    for (int seed = 1; seed <= arguments.seeds; ++seed) {
      const Result annealed = make_solver("anneal", arguments.settings, one_thread(seed))->solve(problem, same);
      ratios[i].push_back(swapped.quality.q1 > 0 ? annealed.quality.q1 / swapped.quality.q1 : 1.0);
    }
  });
  double sum = 0.0, worst = 1e300, best = 0.0;
  int runs = 0, wins = 0, losses = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    double case_sum = 0.0;
    for (double ratio : ratios[i]) {
      case_sum += ratio;
      worst = std::min(worst, ratio);
      best = std::max(best, ratio);
      wins += ratio > 1.0 + 1e-9 ? 1 : 0;
      losses += ratio < 1.0 - 1e-9 ? 1 : 0;
    }
    sum += case_sum;
    runs += static_cast<int>(ratios[i].size());
    if (arguments.rows) {
      std::printf("%-40s swap Q1 %.6g with %lld evaluations  anneal/swap mean %.4f\n", cases[i].label().c_str(), swap_q1[i],
                  swap_evaluations[i], case_sum / ratios[i].size());
    }
  }
  std::printf("reference objects: %zu cases, seeds 1 to %d, anneal at the swap's evaluations: mean anneal/swap Q1 %.4f "
              "(worst %.4f, best %.4f), better in %d runs, worse in %d of %d\n",
              cases.size(), arguments.seeds, sum / runs, worst, best, wins, losses, runs);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Arguments arguments = parse(argc, argv);
    return arguments.goal == "small" ? run_small(arguments) : run_reference(arguments);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "holdfast_anneal_goals: %s\n", error.what());
    return 2;
  }
}
