#include "server_process.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "common/error.h"
#include "server_fixture.h"
#include "support/test_paths.h"

namespace vp::server::test {

std::vector<std::string> small_server_args(const std::string& database) {
  return {"--db",    database,           "--viewpoints", "162",         "--resolution",
          "160x120", "--thumbnail-size", "64",           "--log-level", "warn"};
}

namespace {

/// In the child: sets the environment and executes the server (under the launch prefix).
[[noreturn]] void exec_server(std::vector<std::string> args, const Launch& launch) {
  const std::string binary = (vp::test::binary_dir() / "bin" / "viewpoint-server").string();
  std::vector<std::string> command = launch.prefix;
  command.push_back(binary);
  command.insert(command.end(), args.begin(), args.end());
  for (const std::string& assignment : launch.environment) {
    const auto eq = assignment.find('=');
    setenv(assignment.substr(0, eq).c_str(), assignment.substr(eq + 1).c_str(), 1);
  }
  std::vector<char*> argv;
  for (auto& arg : command) argv.push_back(arg.data());
  argv.push_back(nullptr);
  execvp(argv[0], argv.data());
  _exit(127);
}

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  for (;;) {
    const auto n = read(fd, buffer, sizeof buffer);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace

ServerProcess::ServerProcess(std::vector<std::string> args, std::string log, const Launch& launch)
    : log_(log) {
  args.insert(args.begin(), {"--listen", "127.0.0.1:0"});
  int out[2];
  if (pipe(out) != 0) throw std::runtime_error("pipe failed");
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    dup2(out[1], STDOUT_FILENO);
    const int err = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (err >= 0) dup2(err, STDERR_FILENO);
    close(out[0]);
    exec_server(args, launch);
  }
  close(out[1]);
  // The first stdout line is "listening on 127.0.0.1:PORT".
  std::string line;
  char c;
  while (read(out[0], &c, 1) == 1 && c != '\n') line.push_back(c);
  close(out[0]);
  const auto colon = line.rfind(':');
  if (!line.starts_with("listening on") || colon == std::string::npos) {
    kill();
    throw std::runtime_error("server did not start: '" + line + "' (see " + log + ")");
  }
  port_ = static_cast<unsigned short>(std::stoi(line.substr(colon + 1)));
}

ServerProcess::~ServerProcess() {
  if (pid_ <= 0) return;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) == pid_) {
    pid_ = -1;
    ADD_FAILURE() << "viewpoint-server exited by itself (status " << status << ")\n" << log_tail();
    return;
  }
  kill();
}

int ServerProcess::stop() {
  if (pid_ <= 0) return -1;
  ::kill(pid_, SIGTERM);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // A sanitizer's report or a failed shutdown is in the log: show it beside the failed check.
  if (code != 0)
    std::cerr << "viewpoint-server stopped with status " << code << "\n" << log_tail(200);
  return code;
}

void ServerProcess::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

std::pair<long, long> ServerProcess::resident_kib() const {
  std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
  long rss = -1, peak = -1;
  for (std::string line; std::getline(status, line);) {
    if (line.starts_with("VmRSS:")) rss = std::stol(line.substr(6));
    if (line.starts_with("VmHWM:")) peak = std::stol(line.substr(6));
  }
  return {rss, peak};
}

vp::cli::HttpReply ServerProcess::get(const std::string& target) const {
  return exchange(vp::cli::make_call("GET", target));
}

vp::cli::HttpReply ServerProcess::post(const std::string& target, const std::string& body,
                                       const std::string& api_key) const {
  auto call = vp::cli::make_call("POST", target, body, "application/octet-stream");
  call.api_key = api_key;
  return exchange(call);
}

vp::cli::HttpReply ServerProcess::del(const std::string& target, const std::string& api_key) const {
  auto call = vp::cli::make_call("DELETE", target);
  call.api_key = api_key;
  return exchange(call);
}

vp::cli::HttpReply ServerProcess::patch(const std::string& target, const std::string& json) const {
  return exchange(vp::cli::make_call("PATCH", target, json, "application/json"));
}

vp::cli::HttpReply ServerProcess::exchange(const vp::cli::HttpCall& call) const {
  try {
    return vp::cli::http_request(address(), call);
  } catch (const vp::Error& e) {
    // Most often the server died (a sanitizer report, a crash): say so with what it last logged.
    throw std::runtime_error(std::string(e.what()) + "\n" + log_tail());
  }
}

std::string ServerProcess::log_tail(std::size_t max_lines) const {
  std::ifstream in(log_);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    if (lines.size() > max_lines) lines.pop_front();
  }
  std::string tail = "server log " + log_ + " ends with:\n";
  for (const auto& line : lines) tail += "  | " + line + "\n";
  return tail;
}

ServerExit run_server_to_exit(const std::vector<std::string>& args, const Launch& launch,
                              int timeout_seconds) {
  int out[2], err[2];
  if (pipe(out) != 0 || pipe(err) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    dup2(err[1], STDERR_FILENO);
    close(out[0]);
    close(err[0]);
    std::vector<std::string> listening{"--listen", "127.0.0.1:0"};
    listening.insert(listening.end(), args.begin(), args.end());
    exec_server(listening, launch);
  }
  close(out[1]);
  close(err[1]);
  // The streams are read after the exit: a refusing server writes a few lines only.
  ServerExit result;
  int status = 0;
  for (int waited = 0;; waited += 50) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      break;
    }
    if (waited > timeout_seconds * 1000) {
      ::kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  result.out = read_all(out[0]);
  result.err = read_all(err[0]);
  close(out[0]);
  close(err[0]);
  return result;
}

nlohmann::json parse_or_null(const vp::cli::HttpReply& reply) {
  return nlohmann::json::parse(reply.body, nullptr, /*allow_exceptions=*/false);
}

nlohmann::json wait_for_job(const ServerProcess& server, long job) {
  for (int i = 0; i < 2400; ++i) {
    const auto state = parse_or_null(server.get("/api/jobs/" + std::to_string(job)));
    if (state.is_object() && (state["state"] == "done" || state["state"] == "failed")) return state;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return {};
}

std::string upload_and_wait(const ServerProcess& server, const Mesh& mesh,
                            const std::string& name) {
  const auto reply = server.post("/api/models?name=" + name, obj_text(mesh));
  EXPECT_TRUE(reply.status == 202 || reply.status == 200) << reply.body;
  const auto accepted = parse_or_null(reply);
  if (accepted.contains("job") && !accepted["job"].is_null()) {
    EXPECT_EQ(wait_for_job(server, accepted["job"])["state"], "done");
  }
  return accepted.value("id", "");
}

void run_in_threads(std::size_t count, const std::function<void(std::size_t)>& body) {
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < count; ++i) {
    threads.emplace_back([&body, i] {
      try {
        body(i);
      } catch (const std::exception& e) {
        ADD_FAILURE() << "thread " << i << ": " << e.what();
      }
    });
  }
  for (auto& thread : threads) thread.join();
}

std::string raw_exchange(unsigned short port, const std::string& bytes) {
  namespace asio = boost::asio;
  asio::io_context io;
  asio::ip::tcp::socket socket(io);
  socket.connect({asio::ip::make_address("127.0.0.1"), port});
  asio::write(socket, asio::buffer(bytes));
  std::string answer;
  boost::system::error_code ec;
  char buffer[4096];
  for (;;) {
    const std::size_t n = socket.read_some(asio::buffer(buffer), ec);
    if (ec) break;
    answer.append(buffer, n);
  }
  return answer;
}

}  // namespace vp::server::test
