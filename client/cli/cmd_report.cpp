// viewpoint report: a dissimilarity report of stored models from a running server.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "command.h"
#include "common/error.h"
#include "remote.h"

namespace vp::cli {
namespace {

int run(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"server", "ids", "format", "out"}, {});
  args.expect_positional(0, 0);
  const Remote remote = remote_from(args);
  std::string format = args.value_or("format", "");
  const std::string out = args.value_or("out", "");
  if (format.empty()) {
    const auto extension = std::filesystem::path(out).extension().string();
    format = extension.size() > 1 ? extension.substr(1) : "json";
  }
  const std::string target =
      "/api/reports/dissimilarity?ids=" + url_encode(args.value_or("ids", "all")) +
      "&format=" + url_encode(format);
  const HttpReply reply = remote_call(remote, make_call("GET", target));
  if (out.empty()) {
    std::cout << reply.body;
    if (!reply.body.empty() && reply.body.back() != '\n') std::cout << "\n";
    return 0;
  }
  std::ofstream file(out, std::ios::binary);
  if (!file || !file.write(reply.body.data(), static_cast<std::streamsize>(reply.body.size()))) {
    throw Error(ErrorCode::bad_input, "cannot write " + out);
  }
  std::cerr << "wrote " << out << " (" << reply.body.size() << " bytes)\n";
  return 0;
}

}  // namespace

extern const Command report_command{
    "report",
    "report --server URL [--ids ID,ID,...|all] [--format json|csv|svg|png|html] [--out FILE]",
    "fetch a dissimilarity report of stored models from a running server", run};

}  // namespace vp::cli
