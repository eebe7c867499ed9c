// Every endpoint of `holdfast serve` against a server started in-process, with the command
// line's own output as the reference where the API promises the same object.
#include "serve_test_support.h"

#include "../fake_case_setting.h"

#include <api/requests.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

namespace holdfast::serve::test {
namespace {

class ServeApi : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TempFolder();
    fs::create_directories(folder_->path() / "runs");
    fs::copy(HOLDFAST_SMOKE_RUN_DIR, folder_->path() / "runs" / "smoke", fs::copy_options::recursive);
    ServeOptions options;
    options.models = {datasets()};
    options.runs = {folder_->path() / "runs"};
    server_ = new RunningServer(options);
  }
  static void TearDownTestSuite() {
    delete server_;
    delete folder_;
  }
  httplib::Client client() { return server_->client(); }

  static TempFolder* folder_;
  static RunningServer* server_;
};
TempFolder* ServeApi::folder_ = nullptr;
RunningServer* ServeApi::server_ = nullptr;

json find_named(const json& list, const std::string& name) {
  for (const auto& item : list) {
    if (item.value("name", "") == name) return item;
  }
  return nullptr;
}

TEST_F(ServeApi, ListsEveryReadableModelWithItsSize) {
  auto http = client();
  const Answer models = get(http, "/api/models");
  ASSERT_EQ(models.status, 200);
  ASSERT_TRUE(models.body.is_array());
  EXPECT_EQ(find_named(models.body, "square.xy"), (json{{"name", "square.xy"}, {"dimension", 2}, {"element_count", 4}}));
  EXPECT_EQ(find_named(models.body, "pawn-1248.off")["element_count"], 1248);
  EXPECT_EQ(find_named(models.body, "pawn-1248.off")["dimension"], 3);
  // A contacts file has a model's extension but is no model; sources are not models either.
  EXPECT_TRUE(find_named(models.body, "cube-contacts.csv").is_null());
  EXPECT_TRUE(find_named(models.body, "generate.cpp").is_null());
  // Listing again answers the same (from the cache).
  EXPECT_EQ(get(http, "/api/models").body, models.body);
}

// Opened without a model in its URL, the page shows the README's main job's model.
TEST_F(ServeApi, TheMainJobsModelIsMarkedFirst) {
  auto http = client();
  const Answer models = get(http, "/api/models");
  ASSERT_EQ(models.status, 200);
  std::vector<std::string> first;
  for (const auto& model : models.body) {
    if (model.value("first", false)) first.push_back(model["name"]);
  }
  EXPECT_EQ(first, std::vector<std::string>{"pawn-1248.off"});
}

TEST_F(ServeApi, ModelViewHoldsWhatThePageDraws) {
  auto http = client();
  const Answer view = get(http, "/api/models/square.xy");
  ASSERT_EQ(view.status, 200) << view.body.dump();
  const json& body = view.body;
  EXPECT_EQ(body["dimension"], 2);
  EXPECT_EQ(body["element_count"], 4);
  EXPECT_EQ(body["vertices"].size(), 8u);
  EXPECT_EQ(body["centres"].size(), 8u);
  EXPECT_EQ(body["normals"].size(), 8u);
  EXPECT_FALSE(body.contains("faces"));
  // rho is the largest distance from the centroid to a vertex, as the response's own numbers say.
  double rho = 0;
  for (int v = 0; v < 4; ++v) {
    rho = std::max(rho, std::hypot(body["vertices"][2 * v].get<double>() - body["centroid"][0].get<double>(),
                                   body["vertices"][2 * v + 1].get<double>() - body["centroid"][1].get<double>()));
  }
  EXPECT_NEAR(body["rho"].get<double>(), rho, 1e-6);
  // Inward normals: from each segment's centre, a step along the normal goes toward the centroid.
  for (int e = 0; e < 4; ++e) {
    const double cx = body["centres"][2 * e], cy = body["centres"][2 * e + 1];
    const double nx = body["normals"][2 * e], ny = body["normals"][2 * e + 1];
    const double before = std::hypot(cx - body["centroid"][0].get<double>(), cy - body["centroid"][1].get<double>());
    const double after = std::hypot(cx + 0.01 * nx - body["centroid"][0].get<double>(),
                                    cy + 0.01 * ny - body["centroid"][1].get<double>());
    EXPECT_LT(after, before) << "element " << e;
  }

  const Answer mesh = get(http, "/api/models/tetrahedron.off?refine=1");
  ASSERT_EQ(mesh.status, 200) << mesh.body.dump();
  EXPECT_EQ(mesh.body["element_count"], 16);
  EXPECT_EQ(mesh.body["faces"].size(), 48u);
  EXPECT_EQ(mesh.body["refine"], 1);
  EXPECT_EQ(get(http, "/api/models/tetrahedron.off?refine=x").status, 400);
  EXPECT_EQ(get(http, "/api/models/pawn-1248.off?refine=9").status, 400);  // past the element limit
}

TEST_F(ServeApi, UnknownModelIs404WithAnError) {
  auto http = client();
  const Answer missing = get(http, "/api/models/no-such-model.off");
  EXPECT_EQ(missing.status, 404);
  EXPECT_NE(missing.body.value("error", "").find("no-such-model.off"), std::string::npos);
  EXPECT_EQ(post(http, "/api/evaluate", json{{"model", "nope.xy"}, {"elements", {0}}}).status, 404);
}

TEST_F(ServeApi, NoSettingReadsAFileOnTheServer) {
  // --task and --candidates take files on the command line; over HTTP the server would read any
  // file it may and quote it in its errors. They come inline instead (a task as rows, as from Python).
  auto http = client();
  const TempFolder folder;
  const std::string secret = (folder.path() / "secret.txt").string();
  std::ofstream(secret) << "password hunter2 x\n";
  for (const json& body : {json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}, {"task", secret}},
                           json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}, {"task", "/etc/passwd"}}}) {
    const Answer refused = post(http, "/api/evaluate", body);
    EXPECT_EQ(refused.status, 400) << refused.body.dump();
    const std::string error = refused.body.value("error", "");
    EXPECT_EQ(error, "--task: over HTTP the task wrenches inline (\"fx,fy,tz;fx,fy,tz\" or a list of rows), not a file "
                     "on the server");
    EXPECT_EQ(error.find("password"), std::string::npos) << error;
  }
  const Answer ids = post(http, "/api/search", json{{"model", "square.xy"}, {"points", 3}, {"candidates", secret}});
  EXPECT_EQ(ids.status, 400) << ids.body.dump();
  EXPECT_EQ(ids.body.value("error", ""),
            "--candidates: over HTTP element ids (a list, or \"1,2,3\"), not a file on the server");
  const Answer rows = post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}, {"mu", 0.5},
                                                       {"task", {{0, -1, 0}, {1, 0, 0}}}});
  ASSERT_EQ(rows.status, 200) << rows.body.dump();
  const CliRun cli = run_cli({"evaluate", datasets() + "/square.xy", "--elements", "0,1,2,3", "--mu", "0.5", "--task",
                              "0,-1,0;1,0,0", "--json"});
  ASSERT_EQ(cli.status, 0) << cli.err;
  EXPECT_EQ(rows.body.at("task_factor"), json::parse(cli.out).at("task_factor"));
  EXPECT_EQ(rows.body.at("task"), "0,-1,0;1,0,0");
}

TEST_F(ServeApi, EvaluateIsTheCommandLinesObject) {
  auto http = client();
  const std::string square = datasets() + "/square.xy";
  const Answer answer = post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}, {"mu", 0.5}});
  ASSERT_EQ(answer.status, 200) << answer.body.dump();
  const CliRun cli = run_cli({"evaluate", square, "--elements", "0,1,2,3", "--mu", "0.5", "--json"});
  ASSERT_EQ(cli.status, 0) << cli.err;
  json expected = json::parse(cli.out);
  json got = answer.body;
  for (const char* key : {"q1", "q2", "q3", "signed_q1", "force_closure", "elements", "mu", "cone_edges", "lambda",
                          "rho", "wrenches", "contacts"}) {
    EXPECT_EQ(got[key], expected[key]) << key;
  }
  EXPECT_NEAR(got["q1"].get<double>(), std::sqrt(2.0) / 4, 1e-9);
  // The text the page shows is the command line's text.
  const CliRun text = run_cli({"evaluate", square, "--elements", "0,1,2,3", "--mu", "0.5"});
  EXPECT_EQ(got["q1_text"], text_field(text.out, "Q1"));
  EXPECT_EQ(got["elements_text"], text_field(text.out, "elements"));
}

// The page's picture download is what `evaluate --svg` (2D) or `--ply` (3D) writes, byte for byte.
TEST_F(ServeApi, PictureIsWhatTheCommandLineDraws) {
  auto http = client();
  struct Case {
    std::string model, ids, extension;
    std::vector<int> elements;
  };
  for (const Case& c : {Case{"square.xy", "0,1,2,3", "svg", {0, 1, 2, 3}},
                        Case{"pawn-312.off", "0,40,80,120,160,200,240", "ply", {0, 40, 80, 120, 160, 200, 240}}}) {
    const Answer evaluated = post(http, "/api/evaluate", json{{"model", c.model}, {"elements", c.elements}, {"mu", 0.5}});
    ASSERT_EQ(evaluated.status, 200) << evaluated.body.dump();
    const auto picture = http.Post("/api/picture", json{{"model", c.model}, {"contacts", evaluated.body["contacts"]},
                                                        {"mu", 0.5}}.dump(), "application/json");
    ASSERT_TRUE(picture);
    ASSERT_EQ(picture->status, 200) << picture->body;
    TempFolder out;
    const std::string path = (out.path() / ("cli." + c.extension)).string();
    const CliRun cli = run_cli({"evaluate", datasets() + "/" + c.model, "--elements", c.ids, "--mu", "0.5",
                                "--" + c.extension, path});
    ASSERT_EQ(cli.status, 0) << cli.err;
    std::ifstream in(path, std::ios::binary);
    const std::string drawn((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_FALSE(drawn.empty());
    EXPECT_EQ(picture->body, drawn) << c.model;
  }
  // A contact off the model and a setting that is not the contacts' are refused as the command line refuses them.
  const Answer off = post(http, "/api/picture", json{{"model", "square.xy"}, {"contacts", json::array({{0.5, 0.5, 1, 0}})}});
  EXPECT_EQ(off.status, 400) << off.body.dump();
  const Answer search_setting = post(http, "/api/picture", json{{"model", "square.xy"}, {"points", 3},
                                                                {"contacts", json::array({{0.5, 0, 0, 1}})}});
  EXPECT_EQ(search_setting.status, 400);
  EXPECT_NE(search_setting.body.value("error", "").find("--points does not apply to a picture"), std::string::npos)
      << search_setting.body.dump();
}

TEST_F(ServeApi, KeysTakeDashesOrUnderscoresAndValuesAnyJsonType) {
  auto http = client();
  const json set = {0, 40, 80, 120, 160, 200, 240, 280};
  const Answer dashed = post(http, "/api/evaluate", json{{"model", "pawn-312.off"}, {"elements", set}, {"cone-edges", 4}});
  const Answer under = post(http, "/api/evaluate", json{{"model", "pawn-312.off"}, {"elements", set}, {"cone_edges", "4"}});
  const Answer text_ids = post(http, "/api/evaluate",
                               json{{"model", "pawn-312.off"}, {"elements", "0,40,80,120,160,200,240,280"}, {"cone_edges", 4}});
  ASSERT_EQ(dashed.status, 200) << dashed.body.dump();
  EXPECT_EQ(dashed.body["cone_edges"], 4);
  EXPECT_EQ(under.body["q1"], dashed.body["q1"]);
  EXPECT_EQ(text_ids.body["q1"], dashed.body["q1"]);
  const Answer eight = post(http, "/api/evaluate", json{{"model", "pawn-312.off"}, {"elements", set}});
  EXPECT_NE(eight.body["q1"], dashed.body["q1"]);  // the setting was read, not dropped
  EXPECT_EQ(post(http, "/api/evaluate", json{{"model", "pawn-312.off"}, {"elements", set}, {"cone-edges", 4}, {"cone_edges", 4}})
                .status,
            400);
}

// --flip-normals false without --allow-open: at its default it counts as not given (issue 17),
// in a body as on the command line; true is refused.
TEST_F(ServeApi, FlipNormalsAtItsDefaultNeedsNoAllowOpen) {
  auto http = client();
  const Answer plain = post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}});
  const Answer flip_off = post(http, "/api/evaluate",
                               json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}, {"flip_normals", false}});
  ASSERT_EQ(flip_off.status, 200) << flip_off.body.dump();
  EXPECT_EQ(flip_off.body["q1"], plain.body["q1"]);
  const Answer flip_on = post(http, "/api/evaluate",
                              json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}, {"flip_normals", true}});
  EXPECT_EQ(flip_on.status, 400);
  EXPECT_NE(flip_on.body.value("error", "").find("--flip-normals does not apply to --allow-open false"), std::string::npos)
      << flip_on.body.dump();
}

// Issue 17: a case setting declared once reaches the server with no code of its own. The fake
// one of tests/fake_case_setting.h, installed before a server of its own starts, is listed by
// /api/solvers (among the settings /api/evaluate takes too), taken by /api/evaluate, and a bad
// value is a 400 naming it.
TEST(ServeDeclarations, AFakeCaseSettingReachesTheServer) {
  const ScopedCaseDeclarations fake(holdfast::test::contact_with_fake_setting(),
                                    CaseSettings::production_search_declaration());
  ServeOptions options;
  options.models = {datasets()};
  RunningServer server(options);
  auto http = server.client();
  const Answer listing = get(http, "/api/solvers");
  ASSERT_EQ(listing.status, 200);
  const json listed = find_named(listing.body["case_settings"], "fake-grip");
  ASSERT_TRUE(listed.is_object()) << listing.body.dump();
  EXPECT_EQ(listed.value("default", json()), 4) << listing.body.dump();
  EXPECT_EQ(listed.value("maximum", json()), 9);
  const auto& evaluate_settings = listing.body["evaluate_settings"];
  EXPECT_NE(std::find(evaluate_settings.begin(), evaluate_settings.end(), "fake-grip"), evaluate_settings.end());
  const json set = {0, 1, 2, 3};
  const Answer taken = post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", set}, {"fake_grip", 7}});
  EXPECT_EQ(taken.status, 200) << taken.body.dump();
  const Answer refused = post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", set}, {"fake_grip", 0}});
  EXPECT_EQ(refused.status, 400);
  EXPECT_NE(refused.body.value("error", "").find("--fake-grip"), std::string::npos) << refused.body.dump();
}

TEST_F(ServeApi, BadInputIs400WithTheCommandLinesMessage) {
  auto http = client();
  const Answer range = post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {0, 9}}});
  EXPECT_EQ(range.status, 400);
  const CliRun cli = run_cli({"evaluate", datasets() + "/square.xy", "--elements", "0,9"});
  EXPECT_EQ(cli.status, 2);
  // The same problem is named (the command line's line names the path as typed, the server the model's name).
  EXPECT_NE(range.body.value("error", "").find("9"), std::string::npos) << range.body.dump() << " / " << cli.err;
  EXPECT_EQ(post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {0, 1}}, {"mu", -1}}).status, 400);
  EXPECT_EQ(post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {0, 1}}, {"bogus", 1}}).status, 400);
  EXPECT_EQ(post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {-1}}}).status, 400);
  EXPECT_EQ(post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {0.5}}}).status, 400);
  EXPECT_EQ(post(http, "/api/evaluate", json{{"model", "square.xy"}}).status, 400);
  EXPECT_EQ(post(http, "/api/evaluate", json{{"elements", {0}}}).status, 400);
  EXPECT_EQ(post(http, "/api/evaluate", json{{"model", 3}, {"elements", {0}}}).status, 400);
  EXPECT_EQ(post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {0}}, {"mu", {{"a", 1}}}}).status, 400);
  EXPECT_EQ(post(http, "/api/evaluate", std::string("{not json")).status, 400);
  EXPECT_EQ(post(http, "/api/evaluate", std::string("[1,2]")).status, 400);
  // A number beyond a double is refused as bad JSON, in the caller's words, not the library's.
  const Answer huge = post(http, "/api/evaluate", std::string(R"({"model": "square.xy", "elements": [0, 1], "mu": 1e400})"));
  EXPECT_EQ(huge.status, 400);
  EXPECT_EQ(huge.body.value("error", ""), "the request body is not JSON: number overflow parsing '1e400'");
  const Answer unparsed = post(http, "/api/evaluate", std::string("{not json"));
  EXPECT_EQ(unparsed.body.value("error", "").find("[json.exception"), std::string::npos) << unparsed.body.dump();
  const Answer empty = post(http, "/api/evaluate", std::string(""));
  EXPECT_EQ(empty.status, 400);
  EXPECT_TRUE(empty.body.contains("error"));
}

TEST_F(ServeApi, BodiesOverTheirLimitAre413) {
  auto http = client();
  const std::string big(1200 * 1024, ' ');
  const Answer answer = post(http, "/api/evaluate", big);
  EXPECT_EQ(answer.status, 413);
  EXPECT_TRUE(answer.body.contains("error"));
  const std::string huge(9 * 1024 * 1024, '1');
  const auto upload = http.Post("/api/models?name=big.xy", huge, "text/plain");
  EXPECT_EQ(upload->status, 413);
  // A scan over the upload limit: the refusal says how to serve it instead.
  EXPECT_NE(upload->body.find("holdfast serve --models DIR"), std::string::npos) << upload->body;
}

TEST_F(ServeApi, SearchRunsAsAJobAndGivesTheCommandLinesResult) {
  auto http = client();
  const Answer started = post(http, "/api/search",
                              json{{"model", "square.xy"}, {"points", 4}, {"mu", 0.5}, {"solver", "swap"}});
  ASSERT_EQ(started.status, 200) << started.body.dump();
  const std::string id = started.body["job"];
  const json job = wait_for_job(http, id);
  ASSERT_EQ(job["state"], "done") << job.dump();
  const CliRun cli = run_cli({"search", datasets() + "/square.xy", "--points", "4", "--mu", "0.5", "--solver", "swap",
                              "--json", "--quiet"});
  ASSERT_EQ(cli.status, 0) << cli.err;
  const json expected = json::parse(cli.out);
  for (const char* key : {"solver", "q1", "q2", "elements", "evaluations", "visited", "status", "start", "seed"}) {
    EXPECT_EQ(job["result"][key], expected[key]) << key;
  }
  const CliRun text = run_cli({"search", datasets() + "/square.xy", "--points", "4", "--mu", "0.5", "--quiet"});
  EXPECT_EQ(job["result"]["q1_text"], text_field(text.out, "Q1"));
  EXPECT_EQ(job["result"]["elements_text"], text_field(text.out, "elements"));
  EXPECT_TRUE(job["error"].is_null());
}

TEST_F(ServeApi, SearchSettingsAreCheckedAndRefusedAs400) {
  auto http = client();
  EXPECT_EQ(post(http, "/api/search", json{{"model", "square.xy"}, {"mu", 0.5}}).status, 400);  // no points
  const Answer solver = post(http, "/api/search", json{{"model", "square.xy"}, {"points", 4}, {"solver", "nope"}});
  EXPECT_EQ(solver.status, 400) << solver.body.dump();
  EXPECT_NE(solver.body.value("error", "").find("nope"), std::string::npos);
  const Answer limit = post(http, "/api/search",
                            json{{"model", "square.xy"}, {"points", 2}, {"solver", "exhaustive"}, {"max_visited", 3}});
  EXPECT_EQ(limit.status, 400) << limit.body.dump();
  EXPECT_EQ(post(http, "/api/search", json{{"model", "square.xy"}, {"points", 9}}).status, 400);
}

TEST_F(ServeApi, CancelledSearchKeepsItsBestSet) {
  auto http = client();
  // Long on purpose: anneal with a budget of minutes.
  const Answer started = post(http, "/api/search", json{{"model", "pawn-1248.off"}, {"points", 7}, {"solver", "anneal"},
                                                        {"max-evaluations", 50'000'000}});
  ASSERT_EQ(started.status, 200) << started.body.dump();
  const std::string id = started.body["job"];
  // Progress comes while it runs.
  json running;
  for (int i = 0; i < 500; ++i) {
    running = get(http, "/api/jobs/" + id).body;
    if (!running["progress"].is_null() && running["progress"]["evaluations"].get<long long>() > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(running["state"], "running");
  EXPECT_GT(running["progress"].value("evaluations", 0LL), 0) << running.dump();
  const Answer cancelled = del(http, "/api/jobs/" + id);
  EXPECT_EQ(cancelled.status, 200);
  const json job = wait_for_job(http, id, 60);
  EXPECT_EQ(job["state"], "cancelled") << job.dump();
  EXPECT_EQ(job["result"]["status"], "cancelled");
  EXPECT_EQ(job["result"]["elements"].size(), 7u);
}

TEST_F(ServeApi, TooManyJobsAre429) {
  auto http = client();
  std::vector<std::string> ids;
  const json slow = {{"model", "pawn-1248.off"}, {"points", 7}, {"solver", "anneal"}, {"max-evaluations", 50'000'000}};
  for (std::size_t i = 0; i < server_->server().jobs().limits().max_running; ++i) {
    const Answer started = post(http, "/api/search", slow);
    ASSERT_EQ(started.status, 200) << started.body.dump();
    ids.push_back(started.body["job"]);
  }
  const Answer refused = post(http, "/api/search", slow);
  EXPECT_EQ(refused.status, 429);
  EXPECT_TRUE(refused.body.contains("error"));
  for (const auto& id : ids) EXPECT_EQ(del(http, "/api/jobs/" + id).status, 200);
  for (const auto& id : ids) EXPECT_EQ(wait_for_job(http, id, 60)["state"], "cancelled");
  EXPECT_EQ(post(http, "/api/search", json{{"model", "square.xy"}, {"points", 4}}).status, 200);  // room again
}

TEST_F(ServeApi, UnknownJobsAre404) {
  auto http = client();
  EXPECT_EQ(get(http, "/api/jobs/999999").status, 404);
  EXPECT_EQ(del(http, "/api/jobs/999999").status, 404);
  EXPECT_EQ(get(http, "/api/jobs/..%2f..%2fetc").status, 404);
}

TEST_F(ServeApi, SolversAreTheLibrarysDeclarations) {
  auto http = client();
  const Answer solvers = get(http, "/api/solvers");
  ASSERT_EQ(solvers.status, 200);
  const CliRun cli = run_cli({"solvers", "--json"});
  const json expected = json::parse(cli.out);
  ASSERT_TRUE(solvers.body["solvers"].is_array());
  EXPECT_EQ(solvers.body["solvers"], expected["solvers"]);
  EXPECT_EQ(solvers.body["run_settings"], expected["run_settings"]);
}

TEST_F(ServeApi, RunLogsListAndRead) {
  auto http = client();
  const Answer runs = get(http, "/api/runs");
  ASSERT_EQ(runs.status, 200);
  const json smoke = find_named(runs.body, "smoke");
  ASSERT_FALSE(smoke.is_null()) << runs.body.dump();
  std::ifstream lines(fs::path(HOLDFAST_SMOKE_RUN_DIR) / "runs.jsonl");
  std::size_t count = 0;
  for (std::string line; std::getline(lines, line);) count += line.empty() ? 0 : 1;
  EXPECT_EQ(smoke["rows"], count);
  const Answer log = get(http, "/api/runs/smoke");
  ASSERT_EQ(log.status, 200) << log.body.dump();
  EXPECT_EQ(log.body["rows"].size(), count);
  EXPECT_TRUE(log.body["rows"][0].contains("q1"));
  EXPECT_TRUE(log.body["traces"].is_object());
  EXPECT_EQ(get(http, "/api/runs/nothing").status, 404);
}

TEST_F(ServeApi, DistanceMapAndSamplingOrder) {
  auto http = client();
  const Answer map = get(http, "/api/distances?model=square.xy&from=0&distance=discrete");
  ASSERT_EQ(map.status, 200) << map.body.dump();
  EXPECT_EQ(map.body["distances"], (json{0.0, 1.0, 2.0, 1.0}));
  EXPECT_EQ(get(http, "/api/distances?model=square.xy&from=4").status, 400);
  EXPECT_EQ(get(http, "/api/distances?model=square.xy&from=0&distance=crow").status, 400);
  EXPECT_EQ(get(http, "/api/distances?model=nope.xy&from=0").status, 404);

  const Answer order = get(http, "/api/sampling?model=pawn-312.off");
  ASSERT_EQ(order.status, 200) << order.body.dump();
  std::set<int> seen;
  for (const auto& id : order.body["order"]) seen.insert(id.get<int>());
  EXPECT_EQ(seen.size(), 312u);  // a permutation of the elements
  EXPECT_EQ(order.body["rank"][order.body["start"].get<int>()], 0);
}

TEST_F(ServeApi, ContributionOfEveryElement) {
  auto http = client();
  const Answer map = post(http, "/api/contribution", json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}, {"mu", 0.5}});
  ASSERT_EQ(map.status, 200) << map.body.dump();
  ASSERT_EQ(map.body["contribution"].size(), 4u);
  EXPECT_NEAR(map.body["q1"].get<double>(), std::sqrt(2.0) / 4, 1e-9);
  // The four midpoints at mu 0.5: each member's removal costs Q1 (three contacts give less).
  for (const auto& value : map.body["contribution"]) EXPECT_GT(value.get<double>(), 0.0);
  EXPECT_EQ(post(http, "/api/contribution", json{{"model", "square.xy"}, {"elements", {0, 0}}}).status, 400);
}

// Each element's contribution against an evaluation of its own set (the set with the element
// added, or without the member), for sets in and short of force closure under both norms: the
// elements the support bound proves to add nothing are 0 without an evaluation, the rest as
// evaluated, and both kinds occur.
TEST_F(ServeApi, ContributionsAgreeWithEvaluatingEachSet) {
  auto http = client();
  const auto source = api::load_model_source(datasets() + "/pawn-312.off");
  struct Case {
    std::vector<int> set;
    std::string norm;
    bool force_closure;
  };
  for (const auto& [set, norm, force_closure] : {Case{{7, 13, 26, 43, 132, 165}, "l1", true},
                                                 Case{{13, 18, 25, 30, 153, 285}, "linf", true},
                                                 Case{{7, 13}, "l1", false},
                                                 Case{{7, 13}, "linf", false}}) {
    const Answer map = post(http, "/api/contribution",
                            json{{"model", "pawn-312.off"}, {"elements", set}, {"mu", 0.5}, {"force_norm", norm}});
    ASSERT_EQ(map.status, 200) << map.body.dump();
    const double base = map.body["signed_q1"];
    EXPECT_EQ(base > 0, force_closure) << norm;
    const api::Request request{{"mu", "0.5"}, {"force-norm", norm}, {"quality", "q1"}};
    int unchanged = 0, changed = 0;
    for (int e = 0; e < 312; ++e) {
      std::vector<int> other = set;
      const bool member = std::find(set.begin(), set.end(), e) != set.end();
      if (member) {
        other.erase(std::find(other.begin(), other.end(), e));
      } else {
        other.push_back(e);
      }
      const double q = api::evaluate(source, other, request)["signed_q1"];
      const double expected = member ? base - q : q - base;
      const double value = map.body["contribution"][e];
      EXPECT_NEAR(value, expected, 1e-12) << norm << ", element " << e;
      (value == 0.0 ? unchanged : changed) += 1;
    }
    EXPECT_GT(unchanged, 0) << norm;
    EXPECT_GT(changed, 0) << norm;
  }
}

TEST_F(ServeApi, UploadsAreReadKeptApartAndListed) {
  auto http = client();
  const auto stored = http.Post("/api/models?name=tri.xy", "0 0\n2 0\n0 1\n", "text/plain");
  ASSERT_EQ(stored->status, 200) << stored->body;
  EXPECT_EQ(json::parse(stored->body)["name"], "uploads/tri.xy");
  EXPECT_FALSE(find_named(get(http, "/api/models").body, "uploads/tri.xy").is_null());
  EXPECT_EQ(get(http, "/api/models/uploads/tri.xy").body["element_count"], 3);
  EXPECT_TRUE(fs::exists(server_->server().models().upload_folder() / "tri.xy"));
  // Stored in the upload folder only, not in a served folder.
  EXPECT_FALSE(fs::exists(fs::path(datasets()) / "tri.xy"));

  const auto bad = http.Post("/api/models?name=bad.xy", "this is no polygon\n", "text/plain");
  EXPECT_EQ(bad->status, 400);
  EXPECT_TRUE(find_named(get(http, "/api/models").body, "uploads/bad.xy").is_null());
  EXPECT_FALSE(fs::exists(server_->server().models().upload_folder() / "bad.xy"));
  EXPECT_EQ(http.Post("/api/models?name=..%2Fescape.xy", "0 0\n1 0\n0 1\n", "text/plain")->status, 400);
  EXPECT_EQ(http.Post("/api/models?name=notes.txt", "0 0\n1 0\n0 1\n", "text/plain")->status, 400);
  EXPECT_EQ(http.Post("/api/models", "0 0\n1 0\n0 1\n", "text/plain")->status, 400);
}

TEST_F(ServeApi, UploadFolderIsRemovedWithTheServer) {
  fs::path folder;
  {
    ServeOptions options;
    options.models = {datasets()};
    RunningServer local(options);
    auto http = local.client();
    ASSERT_EQ(http.Post("/api/models?name=tri.xy", "0 0\n2 0\n0 1\n", "text/plain")->status, 200);
    folder = local.server().models().upload_folder();
    EXPECT_TRUE(fs::exists(folder / "tri.xy"));
  }
  EXPECT_FALSE(fs::exists(folder));
}

// The library would compress these with brotli at quality 11, 1 MB/s, for any browser (it asks
// for br): minutes for the view of a scan (content_types.h). They come as they are.
TEST_F(ServeApi, LargeAnswersComeUncompressedToABrowser) {
  auto http = client();
  const httplib::Headers browser{{"Accept-Encoding", "gzip, deflate, br"}};
  std::vector<std::string> paths = {"/api/models/pawn-1248.off", "/api/models", "/api/solvers", "/app.js"};
  for (const char* script : {"/static/three.min.js", "/static/chart.min.js"}) {
    if (http.Get(script)->status == 200) paths.push_back(script);  // where the Debian package is installed
  }
  for (const auto& path : paths) {
    const auto answer = http.Get(path.c_str(), browser);
    ASSERT_TRUE(answer) << path;
    EXPECT_EQ(answer->status, 200) << path;
    EXPECT_FALSE(answer->has_header("Content-Encoding")) << path << ": " << answer->get_header_value("Content-Encoding");
    EXPECT_GT(answer->body.size(), 0u) << path;
  }
  const auto view = http.Get("/api/models/pawn-1248.off", browser);
  EXPECT_EQ(nlohmann::json::parse(view->body).at("element_count"), 1248);
}

TEST_F(ServeApi, PageAndItsScriptsAreServedLocally) {
  auto http = client();
  const auto page = http.Get("/");
  ASSERT_EQ(page->status, 200);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  EXPECT_NE(page->body.find("id=\"q1\""), std::string::npos);
  // No script from elsewhere: every src is one of ours.
  EXPECT_EQ(page->body.find("http://"), std::string::npos);
  EXPECT_EQ(page->body.find("https://"), std::string::npos);
  // Every script of the page's own is served (the Debian packages' below, where installed).
  int own_scripts = 0;
  for (std::size_t at = page->body.find("<script src=\""); at != std::string::npos;
       at = page->body.find("<script src=\"", at + 1)) {
    const std::size_t begin = at + 13, end = page->body.find('"', begin);
    const std::string src = page->body.substr(begin, end - begin);
    if (src.rfind("/static/", 0) == 0) continue;
    ++own_scripts;
    const auto answer = http.Get(src);
    EXPECT_EQ(answer->status, 200) << src;
    EXPECT_NE(answer->get_header_value("Content-Type").find("javascript"), std::string::npos) << src;
  }
  EXPECT_EQ(own_scripts, 4);
  EXPECT_EQ(http.Get("/style.css")->status, 200);
  for (const char* script : {"/static/three.min.js", "/static/OrbitControls.js", "/static/chart.min.js"}) {
    const auto answer = http.Get(script);
    if (answer->status == 404) {
      GTEST_LOG_(WARNING) << script << ": " << answer->body;  // the Debian package is not installed here
      continue;
    }
    EXPECT_EQ(answer->status, 200) << script;
    EXPECT_GT(answer->body.size(), 1000u) << script;
  }
  EXPECT_EQ(http.Get("/static/../../etc/passwd")->status, 404);
  EXPECT_EQ(http.Get("/nothing-here")->status, 404);
}

TEST(ServeNames, LoopbackAndUrls) {
  EXPECT_TRUE(is_loopback("127.0.0.1"));
  EXPECT_TRUE(is_loopback("localhost"));
  EXPECT_TRUE(is_loopback("::1"));
  EXPECT_FALSE(is_loopback("0.0.0.0"));
  EXPECT_FALSE(is_loopback("192.168.1.2"));
  EXPECT_EQ(server_url("127.0.0.1", 8765), "http://127.0.0.1:8765/");
  EXPECT_EQ(server_url("::1", 80), "http://[::1]:80/");
}

}  // namespace
}  // namespace holdfast::serve::test
