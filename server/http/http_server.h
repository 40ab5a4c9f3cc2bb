#pragma once
// The socket side: an asynchronous Boost.Beast HTTP/1.1 server on a small I/O thread pool. It reads
// requests within limits (header size, body size: 413 as soon as the headers announce too much),
// enforces timeouts and a connection cap, and hands each complete request to one handler function
// on a separate handler pool, so no handler ever blocks an I/O thread. It knows nothing of routes.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "http/message.h"

namespace vp::server {

struct HttpSettings {
  std::string host = "127.0.0.1";
  unsigned short port = 8080;  ///< 0: any free port (see HttpServer::port)
  std::size_t io_threads = 2;
  std::size_t handler_threads = 4;
  std::uint64_t max_body_bytes = 256ull << 20;  ///< larger bodies: 413
  std::uint32_t max_header_bytes = 16 << 10;    ///< larger headers: 431
  std::chrono::seconds request_timeout{60};     ///< to receive a whole request once it started
  std::chrono::seconds idle_timeout{30};        ///< keep-alive connection waiting for a request
  std::size_t max_connections = 512;            ///< more: 503 with Retry-After
};

using Handler = std::function<Response(const Request&)>;
/// Called once per answered request, on a handler or I/O thread (thread-safe): access log, metrics.
using RequestObserver =
    std::function<void(const Request&, const Response&, std::chrono::duration<double> elapsed)>;

class HttpServer {
 public:
  HttpServer(HttpSettings settings, Handler handler, RequestObserver observer);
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
