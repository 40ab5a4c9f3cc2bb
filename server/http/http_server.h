#pragma once
// The socket side: an asynchronous Boost.Beast HTTP/1.1 server on a small I/O thread pool. It reads
// requests within limits and refuses what RFC 9112 calls ambiguous framing (a Transfer-Encoding
// other than chunked, Transfer-Encoding with Content-Length, obs-fold, a missing or repeated Host,
// a repeated Authorization) with 400 and a closed connection. On the headers alone, before any byte
// of the body, it refuses an announced oversized body (413) and asks the routes whether to refuse
// the request (e.g. 401) and whether it is expensive; only then does it send `100 Continue`. Chunk
// extensions and trailers count against the header limit and sit in a bounded buffer, so no part
// of a request grows memory past its limit. Cheap requests run on the handler pool, expensive ones
// on their own bounded pool (503 with Retry-After when it is full), so no handler blocks an I/O
// thread and no expensive request delays /healthz. It knows nothing of routes.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/error.h"
#include "http/message.h"

namespace vp::server {

struct HttpSettings {
  std::string host = "127.0.0.1";
  unsigned short port = 8080;  ///< 0: any free port (see HttpServer::port)
  std::size_t io_threads = 2;
  std::size_t handler_threads = 4;  ///< cheap requests (reads, /healthz, /metrics)
  std::size_t heavy_threads = 2;    ///< expensive requests (mesh parsing, queries, reports)
  /// Expensive requests admitted at once (running, waiting for a heavy thread or still sending
  /// their body); more: 503 with Retry-After.
  std::size_t max_heavy_requests = 16;
  std::uint64_t max_body_bytes = 256ull << 20;  ///< larger bodies: 413
  /// Larger headers: 431; chunk extensions (all of a request's) and trailers over it: 413.
  std::uint32_t max_header_bytes = 16 << 10;
  std::chrono::seconds request_timeout{60};  ///< to receive a whole request once it started
  std::chrono::seconds idle_timeout{30};     ///< keep-alive connection waiting for a request
  std::size_t max_connections = 512;         ///< more: 503 with Retry-After
};

/// What the server calls: the handler of a complete request (on a handler or heavy thread), the
/// admission of its headers (on an I/O thread: must be quick and must not block), the answer to an
/// error the socket side finds itself, and an observer of every answer (access log, metrics).
struct HttpCallbacks {
  std::function<Response(const Request&)> handle;
  std::function<Admission(const Request&)> admit;
  std::function<Response(const Error&)> error_response;
  std::function<void(const Request&, const Response&, std::chrono::duration<double> elapsed)>
      observe;
};

class HttpServer {
 public:
  HttpServer(HttpSettings settings, HttpCallbacks callbacks);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// Binds and starts the threads; throws vp::Error(unavailable) if the address cannot be bound.
  void start();
  /// The bound port (useful with port 0).
  unsigned short port() const;
  /// Blocks until SIGINT or SIGTERM (or stop() from another thread), then stops cleanly.
  void run_until_signal();
  /// Stops accepting, lets running handlers finish, closes connections, joins the threads.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vp::server
