#include "http/http_server.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <cctype>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "common/error.h"

namespace vp::server {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string json_error(const char* code, const std::string& message) {
  // Messages here are our own constants: nothing to escape.
  return std::string("{\"error\":{\"code\":\"") + code + "\",\"message\":\"" + message + "\"}}";
}

Response error_response(int status, const char* code, const std::string& message) {
  Response response;
  response.status = status;
  response.body = json_error(code, message);
  response.route = "http";
  return response;
}

struct Shared {
  HttpSettings settings;
  Handler handler;
  RequestObserver observer;
  asio::thread_pool& handler_pool;
  std::atomic<std::size_t>& connections;
  std::atomic<std::uint64_t>& next_request_id;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket&& socket, Shared& shared, bool over_capacity)
      : stream_(std::move(socket)), shared_(shared), over_capacity_(over_capacity) {
    ++shared_.connections;
  }
  ~Session() { --shared_.connections; }

  void start() {
    asio::dispatch(stream_.get_executor(), [self = shared_from_this()] {
      if (self->over_capacity_) {
        Response response = error_response(503, "unavailable", "too many connections");
        response.headers.emplace_back("Retry-After", "1");
        self->keep_alive_ = false;
        self->write(Request{}, std::move(response), Clock::now());
        return;
      }
      self->read_header();
    });
  }

 private:
  void read_header() {
    parser_.emplace();
    parser_->header_limit(shared_.settings.max_header_bytes);
    parser_->body_limit(shared_.settings.max_body_bytes);
    stream_.expires_after(shared_.settings.idle_timeout);
    http::async_read_header(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_header(ec); });
  }

  void on_header(beast::error_code ec) {
    started_ = Clock::now();
    if (ec == http::error::end_of_stream || ec == beast::error::timeout ||
        ec == asio::error::operation_aborted || ec == asio::error::connection_reset) {
      return close();
    }
    if (ec) return reject(ec);
    const auto& header = parser_->get();
    request_.method = std::string(header.method_string());
    request_.target = std::string(header.target());
    request_.headers.clear();
    for (const auto& field : header) {
      request_.headers[lowercase(std::string(field.name_string()))] = std::string(field.value());
    }
    request_.request_id = std::to_string(++shared_.next_request_id);
    // Refuse an announced oversized body before reading a byte of it.
    const auto length = parser_->content_length();
    if (length && *length > shared_.settings.max_body_bytes) {
      keep_alive_ = false;
      return write(
          request_,
          error_response(413, "too_large",
                         "body of " + std::to_string(*length) + " bytes exceeds the limit of " +
                             std::to_string(shared_.settings.max_body_bytes)),
          started_);
    }
    stream_.expires_after(shared_.settings.request_timeout);
    if (beast::iequals(header[http::field::expect], "100-continue")) {
      auto interim =
          std::make_shared<http::response<http::empty_body>>(http::status::continue_, 11);
      http::async_write(
          stream_, *interim,
          [self = shared_from_this(), interim](beast::error_code write_ec, std::size_t) {
            if (write_ec) return self->close();
            self->read_body();
          });
      return;
    }
    read_body();
  }

  void read_body() {
    http::async_read(
        stream_, buffer_, *parser_,
        [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_body(ec); });
  }

  void on_body(beast::error_code ec) {
    if (ec == beast::error::timeout || ec == asio::error::operation_aborted ||
        ec == http::error::end_of_stream || ec == asio::error::connection_reset) {
      return close();
    }
    if (ec) return reject(ec);
    auto message = parser_->release();
    request_.body = std::move(message.body());
    keep_alive_ = message.keep_alive();
    // Handlers may be slow (registration, database): run them off the I/O threads.
    asio::post(shared_.handler_pool, [self = shared_from_this()] {
      Response response;
      try {
        response = self->shared_.handler(self->request_);
      } catch (...) {
        response = error_response(500, "internal", "internal error");
      }
      asio::post(self->stream_.get_executor(), [self, response = std::move(response)]() mutable {
        self->write(self->request_, std::move(response), self->started_);
      });
    });
  }

  void reject(beast::error_code ec) {
    keep_alive_ = false;
    if (ec == http::error::body_limit) {
      return write(request_, error_response(413, "too_large", "body exceeds the size limit"),
                   started_);
    }
    if (ec == http::error::header_limit) {
      return write(request_, error_response(431, "too_large", "request headers too large"),
                   started_);
    }
    write(request_, error_response(400, "bad_request", "malformed HTTP request"), started_);
  }

  void write(const Request& request, Response response, Clock::time_point started) {
    auto message = std::make_shared<http::response<http::string_body>>();
    message->version(11);
    message->result(static_cast<unsigned>(response.status));
    message->set(http::field::server, "viewpoint-server");
    message->set(http::field::content_type, response.content_type);
    if (!request.request_id.empty()) message->set("X-Request-Id", request.request_id);
    for (const auto& [name, value] : response.headers) message->set(name, value);
    const bool head = request.method == "HEAD";
    message->body() = std::move(response.body);
    message->prepare_payload();
    if (head) message->body().clear();
    message->keep_alive(keep_alive_);
    response.body.clear();
    if (shared_.observer) {
      shared_.observer(request, response, Clock::now() - started);
    }
    stream_.expires_after(shared_.settings.request_timeout);
    if (head) {
      auto serializer = std::make_shared<http::response_serializer<http::string_body>>(*message);
      http::async_write_header(stream_, *serializer,
                               [self = shared_from_this(), message, serializer](
                                   beast::error_code ec, std::size_t) { self->after_write(ec); });
      return;
    }
    http::async_write(stream_, *message,
                      [self = shared_from_this(), message](beast::error_code ec, std::size_t) {
                        self->after_write(ec);
                      });
  }

  void after_write(beast::error_code ec) {
    if (ec) return close();
    if (!keep_alive_) return drain_and_close();
    read_header();
  }

  /// Closing a socket with unread input resets the connection, and the client may lose the answer
  /// (e.g. a 413 sent while it is still sending the body). So: stop sending, read and discard what
  /// is still coming for a short while, then close.
  void drain_and_close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.expires_after(std::chrono::seconds(2));
    drain_buffer_ = std::make_shared<std::array<char, 16384>>();
    drain_next();
  }

  void drain_next() {
    stream_.async_read_some(asio::buffer(*drain_buffer_),
                            [self = shared_from_this()](beast::error_code ec, std::size_t n) {
                              self->drained_ += n;
                              if (ec || self->drained_ > (64u << 20)) return self->close();
                              self->drain_next();
                            });
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.socket().close(ignored);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  Shared& shared_;
  Request request_;
  Clock::time_point started_ = Clock::now();
  bool keep_alive_ = true;
  bool over_capacity_;
  std::shared_ptr<std::array<char, 16384>> drain_buffer_;
  std::size_t drained_ = 0;
};

}  // namespace

struct HttpServer::Impl {
  // Declared so that the io_context (and the sessions its queue still holds) goes before what the
  // sessions reference.
  HttpSettings settings;
  std::atomic<std::size_t> connections{0};
  std::atomic<std::uint64_t> next_request_id{0};
  asio::thread_pool handler_pool;
  Shared shared;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::vector<std::thread> threads;
  std::mutex stop_mutex;
  std::condition_variable stopped_signal;
  bool stopped = false;
  bool started = false;

  Impl(HttpSettings s, Handler handler, RequestObserver observer)
      : settings(std::move(s)),
        handler_pool(std::max<std::size_t>(1, settings.handler_threads)),
        shared{settings,     std::move(handler), std::move(observer),
               handler_pool, connections,        next_request_id} {}

  void accept() {
    acceptor.async_accept(asio::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
      if (ec == asio::error::operation_aborted || !acceptor.is_open()) return;
      if (!ec) {
        const bool over = connections.load() >= settings.max_connections;
        std::make_shared<Session>(std::move(socket), shared, over)->start();
      }
      accept();
    });
  }
};

HttpServer::HttpServer(HttpSettings settings, Handler handler, RequestObserver observer)
    : impl_(std::make_unique<Impl>(std::move(settings), std::move(handler), std::move(observer))) {}

HttpServer::~HttpServer() {
  stop();
}

void HttpServer::start() {
  Impl& s = *impl_;
  beast::error_code ec;
  const auto address = asio::ip::make_address(s.settings.host, ec);
  if (ec) throw Error(ErrorCode::invalid_argument, "bad listen address '" + s.settings.host + "'");
  const tcp::endpoint endpoint(address, s.settings.port);
  s.acceptor.open(endpoint.protocol(), ec);
  if (!ec) s.acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) s.acceptor.bind(endpoint, ec);
  if (!ec) s.acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw Error(ErrorCode::unavailable, "cannot listen on " + s.settings.host + ":" +
                                            std::to_string(s.settings.port) + ": " + ec.message());
  }
  s.accept();
  s.started = true;
  for (std::size_t i = 0; i < std::max<std::size_t>(1, s.settings.io_threads); ++i) {
    s.threads.emplace_back([&s] { s.io.run(); });
  }
}

unsigned short HttpServer::port() const {
  return impl_->acceptor.local_endpoint().port();
}

void HttpServer::run_until_signal() {
  Impl& s = *impl_;
  asio::signal_set signals(s.io, SIGINT, SIGTERM);
  signals.async_wait([&s](beast::error_code, int) {
    std::lock_guard lock(s.stop_mutex);
    s.stopped = true;
    s.stopped_signal.notify_all();
  });
  {
    std::unique_lock lock(s.stop_mutex);
    s.stopped_signal.wait(lock, [&s] { return s.stopped; });
  }
  signals.cancel();
  stop();
}

void HttpServer::stop() {
  Impl& s = *impl_;
  {
    std::lock_guard lock(s.stop_mutex);
    s.stopped = true;
    s.stopped_signal.notify_all();
  }
  if (!s.started) return;
  s.started = false;
  asio::post(s.io, [&s] {
    beast::error_code ignored;
    s.acceptor.close(ignored);
  });
  // Handlers in flight finish (their writes to the store commit or roll back) before the I/O stops.
  s.handler_pool.join();
  s.io.stop();
  for (auto& thread : s.threads) {
    if (thread.joinable()) thread.join();
  }
  s.threads.clear();
}

}  // namespace vp::server
