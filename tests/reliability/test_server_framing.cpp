// viewpoint-server over real HTTP on loopback against requests that try to walk around its limits
// or to be read two ways: chunk extensions and trailers are bounded by the header limit and
// answered at once; the key (and the announced length) is checked on the headers, before the body,
// with no `100 Continue` to a request that will be refused; every framing RFC 9112 calls ambiguous
// is a 400 that closes the connection, so an appended request is never answered.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <string>

#include "mesh/procedural.h"
#include "server_fixture.h"
#include "server_process.h"
#include "support/test_paths.h"

namespace vp::server::test {
namespace {

namespace asio = boost::asio;

std::string temp_path(const std::string& tag) {
  return (vp::test::temporary_directory(tag) / "viewpoint.db").string();
}

/// What a client that keeps sending got: the bytes it managed to send before the server
/// answered (or stopped reading), and the answer's first bytes.
struct Streamed {
  std::size_t sent = 0;
  std::string answer;
};

/// Sends `head`, then `filler` bytes without end (up to `limit`), watching for an answer after
/// every piece: a server that waits for the end of an unbounded field never answers.
Streamed stream_until_answered(unsigned short port, const std::string& head, char filler,
                               std::size_t limit) {
  asio::io_context io;
  asio::ip::tcp::socket socket(io);
  socket.connect({asio::ip::make_address("127.0.0.1"), port});
  asio::write(socket, asio::buffer(head));
  socket.non_blocking(true);
  const std::string piece(64 << 10, filler);
  Streamed result;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (result.sent < limit && std::chrono::steady_clock::now() < deadline) {
    pollfd fd{socket.native_handle(), POLLIN | POLLOUT, 0};
    if (::poll(&fd, 1, 100) <= 0) continue;
    if (fd.revents & (POLLIN | POLLHUP | POLLERR)) {
      char buffer[4096];
      boost::system::error_code ec;
      const std::size_t n = socket.read_some(asio::buffer(buffer), ec);
      result.answer.append(buffer, n);
      if (n > 0 || ec) break;
    }
    if (fd.revents & POLLOUT) {
      boost::system::error_code ec;
      result.sent += socket.write_some(asio::buffer(piece), ec);
      if (ec && ec != asio::error::would_block) break;
    }
  }
  return result;
}

/// The status line of the first answer, "" if none.
std::string status_line(const std::string& answer) {
  return answer.substr(0, answer.find("\r\n"));
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(ServerFraming, ChunkExtensionsAndTrailersAreBoundedAndAnsweredAtOnce) {
  auto args = small_server_args(temp_path("framing-chunks"));
  args.insert(args.end(), {"--max-body-bytes", "1048576"});
  ServerProcess server(args, temp_path("framing-chunks-log") + ".log");
  const std::string chunked =
      "POST /api/query HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n";
  // One chunk whose extension never ends: 413 long before 64 MiB are sent.
  const Streamed extension = stream_until_answered(server.port(), chunked + "1;", 'e', 64 << 20);
  EXPECT_TRUE(status_line(extension.answer).starts_with("HTTP/1.1 413")) << extension.answer;
  EXPECT_LT(extension.sent, 8u << 20);
  // A trailer field that never ends, after a valid last chunk.
  const Streamed trailer =
      stream_until_answered(server.port(), chunked + "1\r\na\r\n0\r\nX-Trailer: ", 't', 64 << 20);
  EXPECT_TRUE(status_line(trailer.answer).starts_with("HTTP/1.1 413")) << trailer.answer;
  EXPECT_LT(trailer.sent, 8u << 20);
  // Many one-byte chunks, each with a short extension: together over the header limit (16 KiB).
  std::string many = chunked;
  for (int i = 0; i < 2000; ++i) many += "1;name=" + std::string(20, 'v') + "\r\na\r\n";
  many += "0\r\n\r\n";
  const std::string answer = raw_exchange(server.port(), many);
  EXPECT_TRUE(answer.starts_with("HTTP/1.1 413")) << answer.substr(0, 200);
  EXPECT_NE(answer.find("chunk extensions"), std::string::npos) << answer.substr(0, 300);
  // Short extensions and a short trailer are still fine: the query sees the chunked body.
  const std::string cube = obj_text(make_cube());
  char size[16];
  std::snprintf(size, sizeof size, "%zx", cube.size());
  const std::string fine = raw_exchange(
      server.port(), chunked.substr(0, chunked.size() - 2) + "Connection: close\r\n\r\n" + size +
                         ";note=ok\r\n" + cube + "\r\n0\r\nX-Checksum: none\r\n\r\n");
  EXPECT_TRUE(fine.starts_with("HTTP/1.1 200")) << fine.substr(0, 300);
  EXPECT_EQ(server.get("/healthz").status, 200);
  const auto [rss, peak] = server.resident_kib();
  std::printf("server memory after the chunk attacks: %ld KiB resident, %ld KiB peak\n", rss, peak);
}

TEST(ServerFraming, TheKeyIsCheckedOnTheHeadersBeforeTheBody) {
  auto args = small_server_args(temp_path("framing-auth"));
  args.insert(args.end(), {"--api-key", "k3y"});
  ServerProcess server(args, temp_path("framing-auth-log") + ".log");
  // Expect: 100-continue without the key: a final 401, never an invitation to send the body.
  const std::string expect =
      "POST /api/models HTTP/1.1\r\nHost: x\r\nContent-Length: 52428800\r\n"
      "Expect: 100-continue\r\n\r\n";
  const std::string refused = raw_exchange(server.port(), expect);
  EXPECT_TRUE(refused.starts_with("HTTP/1.1 401")) << refused.substr(0, 200);
  EXPECT_EQ(refused.find("100 Continue"), std::string::npos) << refused.substr(0, 200);
  EXPECT_NE(refused.find("WWW-Authenticate: Bearer"), std::string::npos);
  // A 50 MiB upload with a wrong key is answered 401 before its body: the answer arrives while
  // only the headers and the start of the body are sent.
  const Streamed wrong = stream_until_answered(
      server.port(),
      "POST /api/models HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer wrong\r\n"
      "Content-Length: 52428800\r\n\r\n",
      'v', 50 << 20);
  EXPECT_TRUE(status_line(wrong.answer).starts_with("HTTP/1.1 401")) << wrong.answer;
  EXPECT_LT(wrong.sent, 40u << 20);
  // With the key, 100 Continue comes first, then the answer to the body.
  const std::string cube = obj_text(make_cube());
  const std::string accepted =
      raw_exchange(server.port(),
                   "POST /api/models?name=cube HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer k3y"
                   "\r\nExpect: 100-continue\r\nConnection: close\r\nContent-Length: " +
                       std::to_string(cube.size()) + "\r\n\r\n" + cube);
  EXPECT_TRUE(accepted.starts_with("HTTP/1.1 100 Continue")) << accepted.substr(0, 200);
  EXPECT_NE(accepted.find("HTTP/1.1 202"), std::string::npos) << accepted.substr(0, 400);
  EXPECT_EQ(server.get("/healthz").status, 200);
}

TEST(ServerFraming, AmbiguousFramingIsRefusedAndTheConnectionClosed) {
  ServerProcess server(small_server_args(temp_path("framing-smuggle")),
                       temp_path("framing-smuggle-log") + ".log");
  // Each request is followed by a second one on the same connection: a server that read the
  // first by its Content-Length (or folded a line) would answer the appended GET too.
  const std::string appended = "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n";
  const std::string body = "0\r\n\r\n";
  const std::string length = "Content-Length: " + std::to_string(body.size()) + "\r\n";
  const std::string cases[] = {
      "POST /api/query HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: identity\r\n" + length,
      "POST /api/query HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: xchunked\r\n" + length,
      "POST /api/query HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked, identity\r\n" + length,
      "POST /api/query HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: gzip, chunked\r\n",
      "POST /api/query HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n" + length,
      "POST /api/query HTTP/1.1\r\nHost: x\r\nContent-Length:\r\n 5\r\n",
      "POST /api/query HTTP/1.1\r\nHost: x\r\nTransfer-Encoding:\r\n chunked\r\n",
      "POST /api/query HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer\r\n\tk3y\r\n" + length,
      "GET /healthz HTTP/1.1\r\n",
      "GET /healthz HTTP/1.1\r\nHost: a\r\nHost: b\r\n",
      "GET /healthz HTTP/1.0\r\nHost: a\r\nHost: b\r\n",
      "POST /api/query HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\nContent-Length: 5\r\n",
  };
  for (const std::string& head : cases) {
    const std::string answer = raw_exchange(server.port(), head + "\r\n" + body + appended);
    EXPECT_TRUE(answer.starts_with("HTTP/1.1 400")) << head << "\n-> " << answer.substr(0, 200);
    EXPECT_NE(answer.find("\"bad_request\""), std::string::npos) << head;
    EXPECT_EQ(count_of(answer, "Server: viewpoint-server"), 1u)
        << head << "\n-> the appended request was answered";
    EXPECT_NE(answer.find("Connection: close"), std::string::npos) << head;
  }
  // HTTP/1.0 without Host is fine, and so is a plain chunked request.
  EXPECT_TRUE(
      raw_exchange(server.port(), "GET /healthz HTTP/1.0\r\n\r\n").starts_with("HTTP/1.1 200"));
  EXPECT_EQ(server.get("/healthz").status, 200);
}

TEST(ServerFraming, OneAuthorizationHeaderWithACaseInsensitiveScheme) {
  auto args = small_server_args(temp_path("framing-bearer"));
  args.insert(args.end(), {"--api-key", "k3y"});
  ServerProcess server(args, temp_path("framing-bearer-log") + ".log");
  const std::string cube = obj_text(make_cube());
  const auto upload = [&](const std::string& authorization) {
    return raw_exchange(server.port(), "POST /api/models?name=cube HTTP/1.1\r\nHost: x\r\n" +
                                           authorization + "Connection: close\r\nContent-Length: " +
                                           std::to_string(cube.size()) + "\r\n\r\n" + cube);
  };
  // Two Authorization headers: refused, whichever of them holds the key.
  const std::string twice = upload("Authorization: Bearer wrong\r\nAuthorization: Bearer k3y\r\n");
  EXPECT_TRUE(twice.starts_with("HTTP/1.1 400")) << twice.substr(0, 200);
  const std::string reversed = upload("Authorization: Bearer k3y\r\nauthorization: Bearer k3y\r\n");
  EXPECT_TRUE(reversed.starts_with("HTTP/1.1 400")) << reversed.substr(0, 200);
  // The scheme in any case (RFC 7235: the same scheme); the key itself is exact.
  for (const std::string scheme : {"bearer", "BEARER", "BeArEr"}) {
    const std::string answer = upload("Authorization: " + scheme + " k3y\r\n");
    EXPECT_TRUE(answer.starts_with("HTTP/1.1 202") || answer.starts_with("HTTP/1.1 200"))
        << scheme << ": " << answer.substr(0, 200);
  }
  EXPECT_TRUE(upload("Authorization: Bearer K3Y\r\n").starts_with("HTTP/1.1 401"));
  EXPECT_TRUE(upload("Authorization: Basic k3y\r\n").starts_with("HTTP/1.1 401"));
}

}  // namespace
}  // namespace vp::server::test
