// Names resolve only inside the served folders: "..", absolute paths, encoded separators and
// symbolic links that lead out all find nothing (404), as a name that does not exist.
#include "serve_test_support.h"

#include <serve/safe_path.h>

#include <gtest/gtest.h>

#include <fstream>

namespace holdfast::serve::test {
namespace {

// models/ holds square.xy, sub/tetra.off, a link to a file outside and a link to a folder
// outside; outside/ holds secret.off. runs/ holds a run log and a link to one outside.
class ServeSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path root = folder_.path();
    fs::create_directories(root / "models" / "sub");
    fs::create_directories(root / "outside" / "log");
    fs::create_directories(root / "runs");
    fs::copy_file(datasets() + "/square.xy", root / "models" / "square.xy");
    fs::copy_file(datasets() + "/tetrahedron.off", root / "models" / "sub" / "tetra.off");
    fs::copy_file(datasets() + "/cube.off", root / "outside" / "secret.off");
    fs::create_symlink(root / "outside" / "secret.off", root / "models" / "link-out.off");
    fs::create_directory_symlink(root / "outside", root / "models" / "dir-out");
    fs::create_symlink("sub/tetra.off", root / "models" / "link-in.off");  // stays inside: allowed
    fs::copy(HOLDFAST_SMOKE_RUN_DIR, root / "outside" / "log", fs::copy_options::recursive);
    fs::copy(HOLDFAST_SMOKE_RUN_DIR, root / "runs" / "mine", fs::copy_options::recursive);
    fs::create_directory_symlink(root / "outside" / "log", root / "runs" / "log-out");
    ServeOptions options;
    options.models = {root / "models"};
    options.runs = {root / "runs"};
    server_ = std::make_unique<RunningServer>(options);
  }

  TempFolder folder_;
  std::unique_ptr<RunningServer> server_;
};

TEST_F(ServeSafety, ModelsInsideAreFound) {
  auto http = server_->client();
  EXPECT_EQ(get(http, "/api/models/square.xy").status, 200);
  EXPECT_EQ(get(http, "/api/models/sub/tetra.off").status, 200);
  EXPECT_EQ(get(http, "/api/models/link-in.off").status, 200);
  EXPECT_EQ(get(http, "/api/models/sub/../square.xy").status, 404);  // ".." refused even when it stays inside
}

TEST_F(ServeSafety, NamesLeadingOutAre404) {
  auto http = server_->client();
  const std::string outside = (folder_.path() / "outside" / "secret.off").string();
  for (const std::string& name :
       {std::string("../outside/secret.off"), std::string("..%2Foutside%2Fsecret.off"), std::string("%2E%2E/outside/secret.off"),
        "/" + outside, "%2F" + outside.substr(1), std::string("link-out.off"), std::string("dir-out/secret.off"),
        std::string("sub/../../outside/secret.off"), std::string("./../outside/secret.off"),
        std::string("square.xy%00.off")}) {
    const Answer answer = get(http, "/api/models/" + name);
    EXPECT_EQ(answer.status, 404) << name << ": " << answer.body.dump();
    EXPECT_TRUE(answer.body.contains("error")) << name;
    EXPECT_EQ(post(http, "/api/evaluate", json{{"model", name}, {"elements", {0}}}).status, 404) << name;
    EXPECT_EQ(get(http, "/api/distances?model=" + name + "&from=0").status, 404) << name;
  }
  // Nor are they listed.
  const Answer list = get(http, "/api/models");
  for (const auto& model : list.body) {
    const std::string name = model["name"];
    EXPECT_EQ(name.find("secret"), std::string::npos) << name;
    EXPECT_NE(name, "link-out.off");
  }
  EXPECT_EQ(list.body.size(), 3u) << list.body.dump();  // square, sub/tetra, link-in
}

TEST_F(ServeSafety, RunLogsLeadingOutAre404) {
  auto http = server_->client();
  EXPECT_EQ(get(http, "/api/runs/mine").status, 200);
  for (const std::string& name : std::vector<std::string>{"log-out", "../outside/log", "..%2Foutside%2Flog",
                                                         "/" + (folder_.path() / "outside/log").string()}) {
    EXPECT_EQ(get(http, "/api/runs/" + name).status, 404) << name;
  }
  const Answer list = get(http, "/api/runs");
  ASSERT_EQ(list.body.size(), 1u) << list.body.dump();
  EXPECT_EQ(list.body[0]["name"], "mine");
}

TEST(SafePath, ResolvesOnlyInside) {
  TempFolder folder;
  fs::create_directories(folder.path() / "a" / "b");
  fs::create_directories(folder.path() / "a-sibling");
  std::ofstream(folder.path() / "a" / "b" / "f.xy") << "0 0\n";
  std::ofstream(folder.path() / "a-sibling" / "g.xy") << "0 0\n";
  const fs::path root = folder.path() / "a";
  EXPECT_TRUE(resolve_inside(root, "b/f.xy").has_value());
  EXPECT_FALSE(resolve_inside(root, "../a-sibling/g.xy").has_value());
  EXPECT_FALSE(resolve_inside(root, "").has_value());
  EXPECT_FALSE(resolve_inside(root, "/etc/passwd").has_value());
  EXPECT_FALSE(resolve_inside(root, std::string("b/f.xy\0x", 8)).has_value());
  // A prefix of the text is not a parent folder: a-sibling is not inside a.
  EXPECT_FALSE(is_inside(root, folder.path() / "a-sibling" / "g.xy"));
  EXPECT_TRUE(is_inside(root, root / "b" / "f.xy"));
}

}  // namespace
}  // namespace holdfast::serve::test
