// viewpoint upload: sends meshes to a running server and waits for their ingestion jobs.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "command.h"
#include "common/error.h"
#include "json_output.h"
#include "remote.h"

namespace vp::cli {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::bad_input, "cannot read " + path);
  std::ostringstream content;
  content << in.rdbuf();
  return content.str();
}

/// Polls the job until it ends, drawing progress on stderr when it is a terminal.
nlohmann::json wait_for_job(const Remote& remote, long long job, const std::string& label) {
  const bool terminal = isatty(STDERR_FILENO) != 0;
  for (;;) {
    const auto state =
        reply_json(remote_call(remote, make_call("GET", "/api/jobs/" + std::to_string(job))));
    const std::string name = state.value("state", "");
    if (terminal) {
      std::fprintf(stderr, "\r%s: %s %3.0f%%", label.c_str(), name.c_str(),
                   100.0 * state.value("progress", 0.0));
      std::fflush(stderr);
    }
    if (name == "done" || name == "failed") {
      if (terminal) std::fprintf(stderr, "\n");
      return state;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
}

int run(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"server", "name"}, {"json", "no-wait"});
  args.expect_positional(1);
  if (args.has("name") && args.positional().size() > 1) {
    throw UsageError("--name needs exactly one mesh");
  }
  const Remote remote = remote_from(args);
  nlohmann::json results = nlohmann::json::array();
  int status = 0;
  for (const std::string& path : args.positional()) {
    const std::string name = args.value_or("name", std::filesystem::path(path).filename().string());
    const HttpCall call = make_call("POST", "/api/models?name=" + url_encode(name), read_file(path),
                                    "application/octet-stream");
    const auto accepted = reply_json(remote_call(remote, call));
    nlohmann::json result = {{"path", path}, {"id", accepted["id"]}, {"job", accepted["job"]}};
    result["state"] = accepted["job"].is_null() ? "done" : "pending";
    if (!args.has("no-wait") && !accepted["job"].is_null()) {
      const auto job = wait_for_job(remote, accepted["job"].get<long long>(), name);
      result["state"] = job["state"];
      result["error"] = job["error"];
      if (job["state"] == "failed") status = 1;
    }
    if (!args.has("json")) {
      std::cout << result["id"].get<std::string>() << "  " << name << "  "
                << result["state"].get<std::string>();
      if (result.contains("error") && result["error"].is_string()) {
        std::cout << ": " << result["error"].get<std::string>();
      }
      std::cout << "\n";
    }
    results.push_back(result);
  }
  if (args.has("json")) print_json(results);
  return status;
}

}  // namespace

extern const Command upload_command{
    "upload", "upload MESH... --server URL [--name NAME] [--no-wait] [--json]",
    "send meshes to a running viewpoint-server and wait for their analysis", run};

}  // namespace vp::cli
