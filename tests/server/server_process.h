#pragma once
// A viewpoint-server child process on an ephemeral loopback port, for integration tests over real
// HTTP: started with --listen 127.0.0.1:0, its port read from the line it prints.
#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "http_client.h"
#include "mesh/mesh.h"

namespace vp::server::test {

/// How to start the server besides its arguments.
struct Launch {
  /// A command the server runs under: e.g. {"unshare", "--mount", "sh", "-c", SCRIPT, NAME}, the
  /// server's path and arguments following as "$@".
  std::vector<std::string> prefix;
  std::vector<std::string> environment;  ///< "NAME=VALUE" set in the child
};

class ServerProcess {
 public:
  /// Starts build/bin/viewpoint-server with `args` (plus --listen 127.0.0.1:0); stderr goes to
  /// `log`. A server that exits by itself before the test stops it fails the test with its log.
  ServerProcess(std::vector<std::string> args, std::string log, const Launch& launch = {});
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  vp::cli::ServerAddress address() const { return {"127.0.0.1", std::to_string(port_)}; }
  unsigned short port() const { return port_; }
  /// SIGTERM and wait; returns the exit status (-1 if it did not exit normally).
  int stop();
  /// SIGKILL and wait (a crash).
  void kill();

  pid_t pid() const { return pid_; }
  /// The server's resident memory now and at its peak (VmRSS, VmHWM), KiB.
  std::pair<long, long> resident_kib() const;

  vp::cli::HttpReply get(const std::string& target) const;
  vp::cli::HttpReply post(const std::string& target, const std::string& body,
                          const std::string& api_key = "") const;
  vp::cli::HttpReply del(const std::string& target, const std::string& api_key = "") const;
  vp::cli::HttpReply patch(const std::string& target, const std::string& json) const;

 private:
  /// Performs a call; when the server cannot be reached, throws std::runtime_error with the end of
  /// its log (the reason it died, if it did).
  vp::cli::HttpReply exchange(const vp::cli::HttpCall& call) const;
  std::string log_tail(std::size_t max_lines = 40) const;

  std::string log_;
  pid_t pid_ = -1;
  unsigned short port_ = 0;
};

/// What a server that refuses to start leaves: its exit status and everything it wrote.
struct ServerExit {
  int status = -1;  ///< exit status, -1 if it was still running after the timeout (then killed)
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs build/bin/viewpoint-server with `args` (plus --listen 127.0.0.1:0) until it exits by
/// itself (or is killed after the timeout).
ServerExit run_server_to_exit(const std::vector<std::string>& args, const Launch& launch = {},
                              int timeout_seconds = 20);

/// The reply's body as JSON, or a discarded value when it is not JSON.
nlohmann::json parse_or_null(const vp::cli::HttpReply& reply);
/// Polls a job until it is done or failed (two minutes at most); returns its last state.
nlohmann::json wait_for_job(const ServerProcess& server, long job);
/// Uploads the mesh as OBJ, waits for its job (the test fails if it does not end done) and
/// returns the model id.
std::string upload_and_wait(const ServerProcess& server, const Mesh& mesh, const std::string& name);

/// Settings that keep ingestion fast in tests.
std::vector<std::string> small_server_args(const std::string& database);

/// Runs body(0) .. body(count - 1) on `count` threads and joins them. An exception thrown by a
/// body fails the test with its message instead of terminating the test process.
void run_in_threads(std::size_t count, const std::function<void(std::size_t)>& body);

/// Sends raw bytes on a fresh loopback connection to `port` and returns whatever the server answers
/// until it closes the connection.
std::string raw_exchange(unsigned short port, const std::string& bytes);

}  // namespace vp::server::test
