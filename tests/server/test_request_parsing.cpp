// Request targets, multipart bodies, settings and static files: the parsers in front of the
// handlers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "routes/handlers.h"
#include "routes/multipart.h"
#include "routes/responses.h"
#include "routes/target.h"
#include "settings.h"
#include "support/test_paths.h"

namespace vp::server {
namespace {

TEST(Target, SplitsDecodesAndReadsQueries) {
  const Target t = parse_target("/api/models/a%20b/similar?k=5&name=x+y%2Bz&flag");
  EXPECT_EQ(t.segments, (std::vector<std::string>{"api", "models", "a b", "similar"}));
  EXPECT_EQ(t.query.at("k"), "5");
  EXPECT_EQ(t.query.at("name"), "x y+z");
  EXPECT_EQ(t.query.at("flag"), "");
  EXPECT_TRUE(parse_target("/").segments.empty());
  EXPECT_THROW(parse_target("api"), Error);
  EXPECT_THROW(parse_target("/a%2"), Error);
  EXPECT_THROW(parse_target("/a%g0"), Error);
  EXPECT_THROW(parse_target("/a%00"), Error);
  EXPECT_THROW(parse_target("/a?x=%"), Error);
}

TEST(Target, PercentDecodeRoundTripsEveryByte) {
  std::string all;
  std::string encoded;
  for (int c = 1; c < 256; ++c) {
    all.push_back(static_cast<char>(c));
    char buffer[4];
    std::snprintf(buffer, sizeof buffer, "%%%02X", c);
    encoded += buffer;
  }
  EXPECT_EQ(percent_decode(encoded, false), all);
}

TEST(Target, QueryNumbersAndFlagsAreChecked) {
  const Target t = parse_target("/x?k=12&bad=1x&on=true&off=0&odd=maybe");
  EXPECT_EQ(query_integer(t, "k", 10, 1, 100), 12);
  EXPECT_EQ(query_integer(t, "missing", 10, 1, 100), 10);
  EXPECT_THROW(query_integer(t, "k", 10, 1, 5), Error);
  EXPECT_THROW(query_integer(t, "bad", 10, 1, 100), Error);
  EXPECT_TRUE(query_flag(t, "on", false));
  EXPECT_FALSE(query_flag(t, "off", true));
  EXPECT_THROW(query_flag(t, "odd", false), Error);
}

TEST(Multipart, FindsTheFilePart) {
  EXPECT_EQ(multipart_boundary("multipart/form-data; boundary=abc"), "abc");
  EXPECT_EQ(multipart_boundary("Multipart/Form-Data; boundary=\"a b\""), "a b");
  EXPECT_FALSE(multipart_boundary("application/octet-stream"));
  EXPECT_THROW(multipart_boundary("multipart/form-data"), Error);
  const std::string body =
      "--b\r\nContent-Disposition: form-data; name=\"file\"; filename=\"x.stl\"\r\n\r\n"
      "solid\r\n--b\r\n\r\n--b--\r\n";
  const UploadedFile file = extract_multipart_file(body, "b");
  EXPECT_EQ(file.filename, "x.stl");
  EXPECT_EQ(file.content, "solid");
  const std::string named =
      "--b\r\nContent-Disposition: form-data; name=\"file\"\r\n\r\nabc\r\n--b--";
  EXPECT_EQ(extract_multipart_file(named, "b").content, "abc");
  EXPECT_THROW(extract_multipart_file(
                   "--b\r\nContent-Disposition: form-data; name=\"x\"\r\n\r\n1\r\n--b--", "b"),
               Error);
  EXPECT_THROW(extract_multipart_file("no boundary here", "b"), Error);
  EXPECT_THROW(extract_multipart_file("--b\r\nheaders without end", "b"), Error);
}

TEST(Settings, FlagsOverDefaults) {
  const ServerSettings s =
      parse_settings({"--listen", "0.0.0.0:0", "--db=/tmp/x.db", "--workers", "3", "--viewpoints",
                      "162", "--resolution", "160x120", "--api-key", "k", "--protect-reads"});
  EXPECT_EQ(s.http.host, "0.0.0.0");
  EXPECT_EQ(s.http.port, 0);
  EXPECT_EQ(s.service.database, "/tmp/x.db");
  EXPECT_EQ(s.service.workers, 3u);
  EXPECT_EQ(s.service.ingest.channel.viewpoints, 162u);
  EXPECT_EQ(s.service.ingest.channel.visibility.width, 160);
  EXPECT_EQ(s.service.api_key, "k");
  EXPECT_TRUE(s.service.protect_reads);
  const ServerSettings d = parse_settings({});
  EXPECT_EQ(d.http.port, 8080);
  EXPECT_EQ(d.http.max_body_bytes, 256ull << 20);
  for (const auto& bad : std::vector<std::vector<std::string>>{{"--listen", "nohost"},
                                                               {"--listen", "a:99999"},
                                                               {"--viewpoints", "100"},
                                                               {"--workers", "0"},
                                                               {"--resolution", "10"},
                                                               {"--unknown"},
                                                               {"--db"},
                                                               {"--protect-reads=yes"},
                                                               {"--alpha", "2"}}) {
    EXPECT_THROW(parse_settings(bad), Error) << bad[0];
  }
}

class StaticFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = vp::test::temporary_directory("static");
    root_ = base_ / "web";
    write(root_ / "index.html", "<html>home</html>");
    write(root_ / "js" / "app.js", "export {}");
    write(root_ / "node_modules" / "three" / "build" / "three.module.js", "three");
    write(root_ / "node_modules" / "other" / "x.js", "other");
    write(root_ / ".env", "hidden");
    write(base_ / "secret.txt", "secret");
    std::filesystem::create_directory_symlink(base_, root_ / "escape");
  }

  static void write(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
  }

  Response get(const std::string& target) {
    Request request;
    request.method = "GET";
    request.target = target;
    return static_file(request, parse_target(target), root_.string());
  }

  std::filesystem::path base_, root_;
};

TEST_F(StaticFiles, ServesTheClientAndThree) {
  EXPECT_EQ(get("/").body, "<html>home</html>");
  EXPECT_TRUE(get("/").content_type.starts_with("text/html"));
  EXPECT_EQ(get("/js/app.js").body, "export {}");
  EXPECT_TRUE(get("/js/app.js").content_type.starts_with("text/javascript"));
  EXPECT_EQ(get("/vendor/three/build/three.module.js").body, "three");
}

TEST_F(StaticFiles, NothingLeavesTheRoot) {
  for (const std::string target :
       {"/../secret.txt", "/js/../../secret.txt", "/%2e%2e/secret.txt", "/%2E%2E%2Fsecret.txt",
        "/escape/secret.txt", "/node_modules/three/build/three.module.js", "/vendor/other/x.js",
        "/vendor/three/../other/x.js", "/vendor/three/%2e%2e/other/x.js", "/.env", "/js",
        "/missing.html", "/js%5c..%5c..%5csecret.txt"}) {
    EXPECT_EQ(get(target).status, 404) << target;
  }
}

}  // namespace
}  // namespace vp::server
