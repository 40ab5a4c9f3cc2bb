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
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "http/ascii.h"
#include "http/request_framing.h"

namespace vp::server {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

/// Beyond the header limit, room for one read while body bytes pass through the buffer. A header,
/// one chunk-size line with its extensions, or the trailer section must fit in the buffer whole;
/// body bytes are moved out as they arrive.
constexpr std::size_t kBufferSlack = 64 << 10;

struct Shared {
  HttpSettings settings;
  HttpCallbacks callbacks;
  asio::thread_pool& handler_pool;
  asio::thread_pool& heavy_pool;
  std::atomic<std::size_t>& connections;
  std::atomic<std::size_t>& heavy_in_flight;
  std::atomic<std::uint64_t>& next_request_id;

  Response error(ErrorCode code, const std::string& message) const {
    Response response = callbacks.error_response(Error(code, message));
    response.route = "http";
    return response;
  }
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket&& socket, Shared& shared, bool over_capacity)
      : stream_(std::move(socket)),
        buffer_(shared.settings.max_header_bytes + kBufferSlack),
        shared_(shared),
        over_capacity_(over_capacity) {
    ++shared_.connections;
  }
  ~Session() {
    release_heavy_slot();
    --shared_.connections;
  }

  void start() {
    asio::dispatch(stream_.get_executor(), [self = shared_from_this()] {
      if (self->over_capacity_) {
        self->refuse(self->shared_.error(ErrorCode::unavailable, "too many connections"));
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
    extension_bytes_ = 0;
    extensions_too_long_ = false;
    parser_->on_chunk_header(count_extensions_);
    request_ = Request{};
    header_scanned_ = 0;
    stream_.expires_after(shared_.settings.idle_timeout);
    find_header_end();
  }

  /// Reads until the buffer holds a whole header block, so that its raw lines can be checked
  /// (obs-fold and repeated fields cannot be seen after Beast has parsed them).
  void find_header_end() {
    auto data = buffer_.data();
    std::string_view text(static_cast<const char*>(data.data()), data.size());
    // Empty lines before the request line are allowed (RFC 9112 2.2): drop them.
    const std::size_t blank = std::min(text.find_first_not_of("\r\n"), text.size());
    if (blank > 0) {
      buffer_.consume(blank);
      header_scanned_ = 0;
      return find_header_end();
    }
    const std::size_t from = header_scanned_ > 3 ? header_scanned_ - 3 : 0;
    const auto crlf = text.find("\n\r\n", from);
    const auto lf = text.find("\n\n", from);
    if (crlf != std::string_view::npos || lf != std::string_view::npos) {
      const std::size_t length = crlf < lf ? crlf + 3 : lf + 2;
      return on_header_block(text.substr(0, length));
    }
    header_scanned_ = text.size();
    if (text.size() > shared_.settings.max_header_bytes) {
      return refuse(shared_.error(ErrorCode::headers_too_large, "request headers too large"));
    }
    const std::size_t room = std::min<std::size_t>(buffer_.max_size() - buffer_.size(), 16384);
    stream_.async_read_some(
        buffer_.prepare(room), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
          if (ec) return self->close();  // closed, reset, timed out: nothing to answer
          self->buffer_.commit(n);
          self->find_header_end();
        });
  }

  void on_header_block(std::string_view block) {
    started_ = Clock::now();
    request_.request_id = std::to_string(++shared_.next_request_id);
    if (block.size() > shared_.settings.max_header_bytes) {
      return refuse(shared_.error(ErrorCode::headers_too_large, "request headers too large"));
    }
    if (const auto problem = framing_problem(block)) {
      return refuse(shared_.error(ErrorCode::bad_request, *problem));
    }
    beast::error_code ec;
    const std::size_t used = parser_->put(asio::buffer(block.data(), block.size()), ec);
    if (ec == http::error::header_limit) {
      return refuse(shared_.error(ErrorCode::headers_too_large, "request headers too large"));
    }
    if (ec == http::error::body_limit) {  // the announced Content-Length, before any body byte
      return refuse(shared_.error(ErrorCode::too_large,
                                  "the announced body exceeds the limit of " +
                                      std::to_string(shared_.settings.max_body_bytes) + " bytes"));
    }
    if (ec || !parser_->is_header_done()) {
      return refuse(shared_.error(ErrorCode::bad_request, "malformed HTTP request"));
    }
    buffer_.consume(used);
    on_header();
  }

  void on_header() {
    const auto& header = parser_->get();
    request_.method = std::string(header.method_string());
    request_.target = std::string(header.target());
    header_field_bytes_ = 0;
    for (const auto& field : header) {
      request_.headers[ascii_lowercase(std::string(field.name_string()))] =
          std::string(field.value());
      header_field_bytes_ += field.name_string().size() + field.value().size();
    }
    Admission admission;
    try {
      admission = shared_.callbacks.admit(request_);
    } catch (const Error& e) {
      return refuse(shared_.callbacks.error_response(e));
    }
    if (admission.refusal) return refuse(std::move(*admission.refusal));
    heavy_ = admission.heavy;
    if (heavy_) {
      if (shared_.heavy_in_flight.fetch_add(1) >= shared_.settings.max_heavy_requests) {
        --shared_.heavy_in_flight;
        return refuse(shared_.error(ErrorCode::unavailable,
                                    "too many expensive requests at once (" +
                                        std::to_string(shared_.settings.max_heavy_requests) +
                                        "); retry later"));
      }
      holding_heavy_slot_ = true;
    }
    stream_.expires_after(shared_.settings.request_timeout);
    if (header.version() == 11 && beast::iequals(header[http::field::expect], "100-continue")) {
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
    if (ec) return reject_body(ec);
    auto message = parser_->release();
    if (trailer_bytes(message) > shared_.settings.max_header_bytes) {
      return refuse(shared_.error(ErrorCode::too_large, "trailer fields exceed the header limit"));
    }
    request_.body = std::move(message.body());
    keep_alive_ = message.keep_alive();
    // Handlers may be slow (registration, database): run them off the I/O threads, expensive ones
    // on their own pool so that they never hold up the cheap ones.
    asio::post(heavy_ ? shared_.heavy_pool : shared_.handler_pool, [self = shared_from_this()] {
      Response response;
      try {
        response = self->shared_.callbacks.handle(self->request_);
      } catch (const Error& e) {
        response = self->shared_.callbacks.error_response(e);
      } catch (...) {
        response = self->shared_.error(ErrorCode::internal, "internal error");
      }
      asio::post(self->stream_.get_executor(), [self, response = std::move(response)]() mutable {
        self->release_heavy_slot();
        self->write(self->request_, std::move(response), self->started_);
      });
    });
  }

  /// Bytes of the fields that arrived after the body (chunked trailers): what the message holds
  /// beyond the header that was read first.
  std::size_t trailer_bytes(const http::request<http::string_body>& message) const {
    std::size_t all = 0;
    for (const auto& field : message) all += field.name_string().size() + field.value().size();
    return all > header_field_bytes_ ? all - header_field_bytes_ : 0;
  }

  void reject_body(beast::error_code ec) {
    if (ec == http::error::body_limit) {
      return refuse(shared_.error(ErrorCode::too_large, "body exceeds the size limit"));
    }
    if (extensions_too_long_) {
      return refuse(
          shared_.error(ErrorCode::too_large, "chunk extensions exceed the header limit"));
    }
    if (ec == http::error::buffer_overflow) {
      // A chunk-size line or a trailer section that does not fit the bounded buffer.
      return refuse(shared_.error(ErrorCode::too_large,
                                  "chunk extension or trailer section exceeds the header limit"));
    }
    refuse(shared_.error(ErrorCode::bad_request, "malformed HTTP request body"));
  }

  /// Answers and closes: whatever of the request is still unread is drained, never parsed.
  void refuse(Response response) {
    release_heavy_slot();
    keep_alive_ = false;
    write(request_, std::move(response), started_);
  }

  void release_heavy_slot() {
    if (!holding_heavy_slot_) return;
    holding_heavy_slot_ = false;
    --shared_.heavy_in_flight;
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
    if (shared_.callbacks.observe) {
      shared_.callbacks.observe(request, response, Clock::now() - started);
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
  beast::flat_buffer buffer_;  ///< bounded: max_header_bytes + kBufferSlack
  std::optional<http::request_parser<http::string_body>> parser_;
  Shared& shared_;
  Request request_;
  Clock::time_point started_ = Clock::now();
  bool keep_alive_ = true;
  bool over_capacity_;
  bool heavy_ = false;
  bool holding_heavy_slot_ = false;
  std::size_t header_scanned_ = 0;      ///< bytes of the buffer already searched for the header end
  std::size_t header_field_bytes_ = 0;  ///< names and values of the header's fields
  std::uint64_t extension_bytes_ = 0;
  bool extensions_too_long_ = false;
  /// Sums every chunk's extensions: together they may not exceed the header limit.
  std::function<void(std::uint64_t, beast::string_view, beast::error_code&)> count_extensions_ =
      [this](std::uint64_t, beast::string_view extensions, beast::error_code& ec) {
        extension_bytes_ += extensions.size();
        if (extension_bytes_ > shared_.settings.max_header_bytes) {
          extensions_too_long_ = true;
          ec = http::error::bad_chunk_extension;
        }
      };
  std::shared_ptr<std::array<char, 16384>> drain_buffer_;
  std::size_t drained_ = 0;
};

}  // namespace

struct HttpServer::Impl {
  // Declared so that the io_context (and the sessions its queue still holds) goes before what the
  // sessions reference.
  HttpSettings settings;
  std::atomic<std::size_t> connections{0};
  std::atomic<std::size_t> heavy_in_flight{0};
  std::atomic<std::uint64_t> next_request_id{0};
  asio::thread_pool handler_pool;
  asio::thread_pool heavy_pool;
  Shared shared;
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::vector<std::thread> threads;
  std::mutex stop_mutex;
  std::condition_variable stopped_signal;
  bool stopped = false;
  bool started = false;

  Impl(HttpSettings s, HttpCallbacks callbacks)
      : settings(std::move(s)),
        handler_pool(std::max<std::size_t>(1, settings.handler_threads)),
        heavy_pool(std::max<std::size_t>(1, settings.heavy_threads)),
        shared{settings,    std::move(callbacks), handler_pool,   heavy_pool,
               connections, heavy_in_flight,      next_request_id} {}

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

HttpServer::HttpServer(HttpSettings settings, HttpCallbacks callbacks)
    : impl_(std::make_unique<Impl>(std::move(settings), std::move(callbacks))) {}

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
  s.heavy_pool.join();
  s.io.stop();
  for (auto& thread : s.threads) {
    if (thread.joinable()) thread.join();
  }
  s.threads.clear();
}

}  // namespace vp::server
