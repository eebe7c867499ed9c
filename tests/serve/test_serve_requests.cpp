// How the server reads what a client sends: bodies whatever their Content-Type (curl -d sends
// application/x-www-form-urlencoded, which httplib's own reading caps at 8 KB), a search's
// settings checked without running (what the page does with its URL), models named by their
// names in every message, and query parameters that are required or bounded.
#include "serve_test_support.h"

#include <holdfast/parallel.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace holdfast::serve::test {
namespace {

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// datasets/ and a folder of its own holding an open surface (a tetrahedron without its base).
class ServeRequests : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder_ = new TempFolder();
    std::ofstream(folder_->path() / "open.off") << "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                                   "3 0 1 3\n3 1 2 3\n3 2 0 3\n";
    ServeOptions options;
    options.models = {datasets(), folder_->path()};
    server_ = new RunningServer(options);
  }
  static void TearDownTestSuite() {
    delete server_;
    delete folder_;
  }
  httplib::Client client() { return server_->client(); }
  static std::string error_of(const httplib::Result& result) {
    return result ? json::parse(result->body, nullptr, false).value("error", "") : "no answer";
  }

  static TempFolder* folder_;
  static RunningServer* server_;
};
TempFolder* ServeRequests::folder_ = nullptr;
RunningServer* ServeRequests::server_ = nullptr;

constexpr const char* kForm = "application/x-www-form-urlencoded";

TEST_F(ServeRequests, BodiesAreTakenWhateverTheirContentType) {
  auto http = client();
  const std::string pawn = file_text(datasets() + "/pawn-1248.off");
  ASSERT_GT(pawn.size(), 40'000u);  // past httplib's 8 KB for form bodies
  for (const char* type : {kForm, "application/octet-stream", "text/plain"}) {
    const auto stored = http.Post("/api/models?name=pawn-copy.off", pawn, type);
    ASSERT_TRUE(stored) << type;
    EXPECT_EQ(stored->status, 200) << type << ": " << stored->body;
    EXPECT_EQ(json::parse(stored->body).value("element_count", 0), 1248) << type;
  }
  // A JSON body over 8 KB sent as a form (padded with spaces): read as JSON all the same.
  const std::string evaluate = json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}, {"mu", 0.5}}.dump();
  const auto padded = http.Post("/api/evaluate", evaluate + std::string(20'000, ' '), kForm);
  ASSERT_TRUE(padded);
  EXPECT_EQ(padded->status, 200) << padded->body;
  EXPECT_EQ(json::parse(padded->body)["q1"], post(http, "/api/evaluate", evaluate).body["q1"]);
  // A form body's fields are not taken as query parameters: the name comes from the query only.
  const auto named = http.Post("/api/models?name=tri.xy", "0 0\n2 0\n0 1\n", kForm);
  EXPECT_EQ(named->status, 200) << named->body;
}

TEST_F(ServeRequests, OurLimitsHoldForEveryContentType) {
  auto http = client();
  const auto body = http.Post("/api/evaluate", std::string(1200 * 1024, ' '), kForm);
  ASSERT_TRUE(body);
  EXPECT_EQ(body->status, 413);
  EXPECT_NE(error_of(body).find("at most 1048576 bytes"), std::string::npos) << body->body;
  const auto upload = http.Post("/api/models?name=big.xy", std::string(9 * 1024 * 1024, '1'), kForm);
  ASSERT_TRUE(upload);
  EXPECT_EQ(upload->status, 413);
  // The connection is still usable after a refusal.
  EXPECT_EQ(get(http, "/api/solvers").status, 200);
  // A multipart form (curl -F) is refused in words that say what to send.
  const auto form = http.Post("/api/models?name=tri.xy", "--x\r\n\r\n0 0\n--x--\r\n", "multipart/form-data; boundary=x");
  ASSERT_TRUE(form);
  EXPECT_EQ(form->status, 400);
  EXPECT_NE(error_of(form).find("--data-binary"), std::string::npos) << form->body;
}

// The verdict: {accepted: true}, or the status and error /api/search would answer.
json check(httplib::Client& http, const json& body) {
  const Answer answer = post(http, "/api/search/check", body);
  EXPECT_EQ(answer.status, 200) << answer.body.dump();
  return answer.body;
}

TEST_F(ServeRequests, SearchSettingsAreCheckedWithoutRunning) {
  auto http = client();
  EXPECT_EQ(check(http, json{{"model", "square.xy"}, {"points", 4}, {"mu", 0.5}}), (json{{"accepted", true}}));
  // A view without a search: no points, checked as for one.
  EXPECT_EQ(check(http, json{{"model", "pawn-1248.off"}})["accepted"], true);

  const json model = check(http, json{{"model", "sqare.xy"}, {"points", 4}});
  EXPECT_EQ(model["accepted"], false);
  EXPECT_EQ(model["status"], 404);
  const std::string said = model.value("error", "");
  EXPECT_EQ(said.rfind("unknown model 'sqare.xy' (the server has: ", 0), 0u) << said;
  EXPECT_NE(said.find("square.xy"), std::string::npos) << said;
  EXPECT_EQ(post(http, "/api/search", json{{"model", "sqare.xy"}, {"points", 4}}).body.value("error", ""), said);
  EXPECT_EQ(check(http, json{{"model", "../../etc/passwd"}})["status"], 404);

  const json setting = check(http, json{{"model", "square.xy"}, {"points", 4}, {"max-visits", 10}});
  EXPECT_EQ(setting["status"], 400);
  EXPECT_EQ(setting.value("error", "").rfind("--max-visits ", 0), 0u) << setting.dump();
  const json solver = check(http, json{{"model", "square.xy"}, {"points", 4}, {"solver", "nosuch"}});
  EXPECT_EQ(solver["status"], 400);
  EXPECT_NE(solver.value("error", "").find("unknown solver 'nosuch'"), std::string::npos) << solver.dump();
  const json value = check(http, json{{"model", "square.xy"}, {"points", 4}, {"mu", "abc"}});
  EXPECT_EQ(value["status"], 400);
  EXPECT_NE(value.value("error", "").find("--mu"), std::string::npos) << value.dump();
  // What depends on the model too: a 2D contour takes no cone edges, an open surface needs allow-open.
  EXPECT_EQ(check(http, json{{"model", "square.xy"}, {"cone-edges", 8}})["status"], 400);
  EXPECT_EQ(check(http, json{{"model", "open.off"}})["status"], 400);
  EXPECT_EQ(check(http, json{{"model", "open.off"}, {"allow-open", true}})["accepted"], true);
  // A body that is no JSON object is the route's own 400.
  EXPECT_EQ(post(http, "/api/search/check", std::string("[1]")).status, 400);
}

TEST_F(ServeRequests, ModelsAreNamedByTheirNamesNotTheServersPaths) {
  auto http = client();
  const std::string folder = folder_->path().string();
  const json checked = check(http, json{{"model", "open.off"}, {"points", 3}});
  const std::string said = checked.value("error", "");
  EXPECT_EQ(said.rfind("open.off: the mesh is not closed", 0), 0u) << said;
  EXPECT_EQ(said.find(folder), std::string::npos) << said;
  const Answer evaluated = post(http, "/api/evaluate", json{{"model", "open.off"}, {"elements", {0, 1, 2}}});
  ASSERT_EQ(evaluated.status, 400);
  EXPECT_EQ(evaluated.body.value("error", "").find(folder), std::string::npos) << evaluated.body.dump();
  EXPECT_NE(evaluated.body.value("error", "").find("open.off"), std::string::npos) << evaluated.body.dump();
  const Answer searched = post(http, "/api/search", json{{"model", "open.off"}, {"points", 3}});
  ASSERT_EQ(searched.status, 400);
  EXPECT_EQ(searched.body.value("error", ""), said);
}

TEST_F(ServeRequests, ElementParametersAreRequiredOrBounded) {
  auto http = client();
  const Answer no_from = get(http, "/api/distances?model=square.xy");
  EXPECT_EQ(no_from.status, 400);
  EXPECT_NE(no_from.body.value("error", "").find("from"), std::string::npos) << no_from.body.dump();
  const Answer negative = get(http, "/api/sampling?model=square.xy&start=-1");
  EXPECT_EQ(negative.status, 400);
  EXPECT_NE(negative.body.value("error", "").find("--start: '-1'"), std::string::npos) << negative.body.dump();
  EXPECT_EQ(get(http, "/api/sampling?model=square.xy&start=4").status, 400);
  const Answer central = get(http, "/api/sampling?model=square.xy");
  ASSERT_EQ(central.status, 200) << central.body.dump();
  EXPECT_EQ(get(http, "/api/sampling?model=square.xy&start=" + central.body["start"].dump()).body, central.body);
}

// The page hides what a model refuses even at its default: the cone edges of a contour.
TEST_F(ServeRequests, AModelViewNamesTheSettingsItRefuses) {
  auto http = client();
  EXPECT_EQ(get(http, "/api/models/square.xy").body["inapplicable_settings"], json{"cone-edges"});
  EXPECT_EQ(get(http, "/api/models/pawn-1248.off").body["inapplicable_settings"], json::array());
}

// Contacts sent as a list are named by their index in it, as Python names an array's rows; results
// name the model as served.
TEST_F(ServeRequests, ContactsAreNamedByTheirIndexAndModelsByTheirName) {
  auto http = client();
  const Answer off = post(http, "/api/evaluate", json{{"model", "square.xy"}, {"contacts", {{0, 0.5, 1, 0}, {5, 0.5, -1, 0}}}});
  EXPECT_EQ(off.status, 400);
  EXPECT_EQ(off.body.value("error", "").rfind("contacts[1]: the contact is 4 from the model's surface", 0), 0u)
      << off.body.dump();
  const Answer short_row = post(http, "/api/evaluate", json{{"model", "square.xy"}, {"contacts", {{0, 0.5, 1}}}});
  EXPECT_EQ(short_row.status, 400);
  EXPECT_EQ(short_row.body.value("error", "").rfind("contacts[0]: a contact of a 2D model is 4 numbers", 0), 0u)
      << short_row.body.dump();
  const Answer taken = post(http, "/api/evaluate", json{{"model", "square.xy"}, {"elements", {0, 1, 2, 3}}});
  ASSERT_EQ(taken.status, 200) << taken.body.dump();
  EXPECT_EQ(taken.body["model"], "square.xy");
}

// A caller shares the server's cores: a search asks for at most one thread per core.
TEST_F(ServeRequests, ASearchTakesAtMostOneThreadPerCore) {
  auto http = client();
  const int cores = thread_count(0);
  const json body = {{"model", "square.xy"}, {"points", 3}, {"threads", cores + 1}};
  const Answer refused = post(http, "/api/search", body);
  EXPECT_EQ(refused.status, 400);
  EXPECT_EQ(refused.body.value("error", ""), "--threads: at most " + std::to_string(cores) +
                                                 " on this server (its cores), got " + std::to_string(cores + 1));
  EXPECT_EQ(post(http, "/api/search/check", body).body.value("accepted", true), false);
  const Answer taken = post(http, "/api/search", json{{"model", "square.xy"}, {"points", 3}, {"threads", cores}});
  EXPECT_EQ(taken.status, 200) << taken.body.dump();
}

}  // namespace
}  // namespace holdfast::serve::test
