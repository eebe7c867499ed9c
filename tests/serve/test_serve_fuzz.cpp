// A few thousand malformed requests, seeded and bounded, on loopback: the server answers every
// one with a status and a JSON error (never 500: every failure a request can cause has a
// message), and still answers a plain request at the end.
#include "serve_test_support.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <random>

namespace holdfast::serve::test {
namespace {

// Values of every JSON type, some near the limits of what the settings take.
json random_value(std::mt19937& rng, int depth = 0) {
  switch (std::uniform_int_distribution<int>(0, 13)(rng)) {
    case 0: return nullptr;
    case 1: return std::uniform_int_distribution<int>(0, 1)(rng) == 1;
    case 2: return std::uniform_int_distribution<long long>(-5, 12)(rng);
    case 3: return std::uniform_real_distribution<double>(-1, 2)(rng);
    case 4: return 1e308;
    case 5: return -9223372036854775807LL;
    case 6: return "";
    case 7: return std::string(std::uniform_int_distribution<int>(1, 3000)(rng), 'x');
    case 8: return "0,1,2";
    case 9: return "1e999";
    case 10: return std::string("\xff\xfe bad utf8", 12);
    case 11: {
      json list = json::array();
      for (int i = std::uniform_int_distribution<int>(0, 6)(rng); i > 0; --i) {
        list.push_back(depth < 2 ? random_value(rng, depth + 1) : json(i));
      }
      return list;
    }
    case 12: return depth < 2 ? json{{"a", random_value(rng, depth + 1)}} : json::object();
    default: return "swap";
  }
}

std::string random_body(std::mt19937& rng) {
  static const std::vector<std::string> keys{"model", "elements", "mu", "points", "solver", "cone-edges", "cone_edges",
                                             "max-visited", "max_visited", "refine", "lambda", "torque-origin",
                                             "contacts", "measure", "seed", "threads", "candidates", "kernel",
                                             "time-limit", "starts", "sampling", "", "nonsense", "polish"};
  static const std::vector<std::string> models{"square.xy", "triangle.xy", "lshape.xy", "../square.xy", "/etc/passwd",
                                               "nope.off", ""};
  const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
  if (kind == 0) {  // bytes
    std::string bytes(std::uniform_int_distribution<int>(0, 200)(rng), '\0');
    for (char& c : bytes) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    return bytes;
  }
  json body = json::object();
  body["model"] = models[std::uniform_int_distribution<std::size_t>(0, models.size() - 1)(rng)];
  for (int i = std::uniform_int_distribution<int>(0, 5)(rng); i > 0; --i) {
    body[keys[std::uniform_int_distribution<std::size_t>(0, keys.size() - 1)(rng)]] = random_value(rng);
  }
  if (std::uniform_int_distribution<int>(0, 3)(rng) == 0) body["model"] = random_value(rng);
  std::string text = body.dump(-1, ' ', false, json::error_handler_t::replace);
  if (kind == 1) text = text.substr(0, std::uniform_int_distribution<std::size_t>(0, text.size())(rng));  // cut off
  return text;
}

std::string random_path(std::mt19937& rng) {
  static const std::vector<std::string> paths{
      "/api/models", "/api/models/square.xy", "/api/models/%2e%2e/x", "/api/models/square.xy?refine=99",
      "/api/models/square.xy?refine=-1", "/api/evaluate", "/api/search", "/api/jobs/1", "/api/jobs/abc",
      "/api/jobs/", "/api/solvers", "/api/runs", "/api/runs/..", "/api/runs/%00", "/api/distances?model=square.xy&from=-1",
      "/api/distances?model=square.xy&from=99999999999", "/api/sampling?model=triangle.xy&start=2", "/api/contribution",
      "/api/models?name=x.xy", "/", "/static/x.js", "/api/%ff%fe", "/api/models/square.xy?refine=1e3"};
  return paths[std::uniform_int_distribution<std::size_t>(0, paths.size() - 1)(rng)];
}

TEST(ServeFuzz, MalformedRequestsAreAnsweredNeverCrash) {
  ServeOptions options;
  options.models = {datasets()};
  RunningServer server(options);
  auto http = server.client();
  std::mt19937 rng(20261219);
  int answered = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::string path = random_path(rng);
    const std::string body = random_body(rng);
    const int method = std::uniform_int_distribution<int>(0, 3)(rng);
    httplib::Result result = method == 0   ? http.Get(path.c_str())
                             : method == 1 ? http.Post(path.c_str(), body, "application/json")
                             : method == 2 ? http.Delete(path.c_str())
                                           : http.Put(path.c_str(), body, "application/json");
    ASSERT_TRUE(result) << "no answer to request " << i << ": " << path << " " << body;
    ++answered;
    EXPECT_NE(result->status, 500) << path << " " << body << " -> " << result->body;
    if (result->status >= 400 && path.rfind("/api/", 0) == 0) {
      const json error = json::parse(result->body, nullptr, false);
      EXPECT_TRUE(error.is_object() && error.contains("error")) << path << " -> " << result->body;
    }
  }
  EXPECT_EQ(answered, 3000);
  server.server().jobs().cancel_all();  // searches the fuzz happened to start
  EXPECT_EQ(get(http, "/api/solvers").status, 200);
}

// Bytes that are not HTTP at all, on raw connections: each is dropped or refused, and the
// server goes on answering.
TEST(ServeFuzz, GarbageConnectionsLeaveTheServerAnswering) {
  ServeOptions options;
  options.models = {datasets()};
  RunningServer server(options);
  std::mt19937 rng(7);
  const std::vector<std::string> openings{"GET", "POST /api/evaluate HTTP/1.1\r\nContent-Length: 99999999999\r\n\r\n",
                                          "GET / HTTP/9.9\r\n\r\n", "\r\n\r\n", "GET /" + std::string(10000, 'a') + " HTTP/1.1\r\n\r\n",
                                          "POST /api/search HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n"};
  for (int i = 0; i < 200; ++i) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>(server.port()));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    std::string bytes = openings[i % openings.size()];
    if (i % 3 == 0) {
      for (int k = std::uniform_int_distribution<int>(1, 300)(rng); k > 0; --k) {
        bytes.push_back(static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng)));
      }
    }
    (void)::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    ::shutdown(fd, SHUT_WR);
    char reply[256];
    timeval timeout{2, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    (void)::recv(fd, reply, sizeof reply, 0);
    ::close(fd);
  }
  auto http = server.client();
  EXPECT_EQ(get(http, "/api/models").status, 200);
}

}  // namespace
}  // namespace holdfast::serve::test
