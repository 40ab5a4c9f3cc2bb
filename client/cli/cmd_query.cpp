// viewpoint query: the stored models most similar to a mesh file or to a stored model.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "common/error.h"
#include "json_output.h"
#include "remote.h"

namespace vp::cli {
namespace {

int run(const std::vector<std::string>& raw) {
  const Arguments args(raw, {"server", "k", "id"}, {"json", "exhaustive"});
  args.expect_positional(args.has("id") ? 0 : 1, args.has("id") ? 0 : 1);
  const Remote remote = remote_from(args);
  const long k = args.integer_or("k", 10, 1, 1000);
  std::string query = "k=" + std::to_string(k);
  if (args.has("exhaustive")) query += "&exhaustive=true";
  HttpCall call;
  if (const auto id = args.value("id")) {
    call = make_call("GET", "/api/models/" + url_encode(*id) + "/similar?" + query);
  } else {
    const std::string path = args.positional()[0];
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(ErrorCode::bad_input, "cannot read " + path);
    std::ostringstream content;
    content << in.rdbuf();
    const auto extension = std::filesystem::path(path).extension().string();
    if (extension.size() > 1) query += "&format=" + url_encode(extension.substr(1));
    call = make_call("POST", "/api/query?" + query, content.str(), "application/octet-stream");
  }
  const auto results = reply_json(remote_call(remote, call));
  if (args.has("json")) {
    print_json(results);
    return 0;
  }
  std::cout << "rank  id                d         d_vmi     d_saliency  name\n";
  int rank = 1;
  for (const auto& r : results) {
    std::cout << std::setw(4) << rank++ << "  " << r["id"].get<std::string>() << "  " << std::fixed
              << std::setprecision(5) << std::setw(8) << r["d"].get<double>() << "  "
              << std::setw(8) << r["d_vmi"].get<double>() << "  " << std::setw(10)
              << r["d_saliency"].get<double>() << "  " << r["name"].get<std::string>() << "\n";
  }
  return 0;
}

}  // namespace

extern const Command query_command{
    "query", "query (MESH | --id ID) --server URL [--k 10] [--exhaustive] [--json]",
    "rank the stored models of a running server by similarity to a mesh or a stored model", run};

}  // namespace vp::cli
