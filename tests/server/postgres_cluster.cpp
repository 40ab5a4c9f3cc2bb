#include "postgres_cluster.h"

#include <glob.h>
#include <pwd.h>
#include <unistd.h>

#include <filesystem>

#include <pqxx/pqxx>

#include "support/run_viewpoint.h"

namespace vp::server::test {
namespace {

constexpr const char* kPort = "5432";  // only names the socket file in our own folder

/// The newest Debian PostgreSQL's bin folder (/usr/lib/postgresql/N/bin), empty when none.
std::string postgres_bin() {
  glob_t found{};
  std::string bin;
  if (glob("/usr/lib/postgresql/*/bin/initdb", 0, nullptr, &found) == 0 && found.gl_pathc > 0) {
    bin = std::filesystem::path(found.gl_pathv[found.gl_pathc - 1]).parent_path().string();
  }
  globfree(&found);
  return bin;
}

}  // namespace

bool PostgresCluster::run(const std::string& command, std::string* output) const {
  const vp::test::CommandResult r =
      vp::test::run_shell((geteuid() == 0 ? "runuser -u postgres -- " : "") + command + " 2>&1");
  if (output) *output = r.out;
  return r.status == 0;
}

PostgresCluster::PostgresCluster() {
  bin_ = postgres_bin();
  if (bin_.empty()) {
    unavailable_ =
        "PostgreSQL is not installed (no /usr/lib/postgresql/*/bin/initdb; "
        "apt-get install postgresql)";
    return;
  }
  if (geteuid() == 0 && !getpwnam("postgres")) {
    unavailable_ = "running as root and there is no postgres user to run initdb as";
    return;
  }
  char folder[] = "/tmp/vp-pg-XXXXXX";
  if (!mkdtemp(folder)) {
    unavailable_ = "cannot create a temporary folder";
    return;
  }
  dir_ = folder;
  if (geteuid() == 0) {
    const passwd* postgres = getpwnam("postgres");
    if (chown(dir_.c_str(), postgres->pw_uid, postgres->pw_gid) != 0) {
      unavailable_ = "cannot hand " + dir_ + " to the postgres user";
      return;
    }
  }
  std::string output;
  if (!run(bin_ + "/initdb -A trust -U postgres -D " + dir_ + "/data", &output)) {
    unavailable_ = "initdb failed: " + output;
    return;
  }
  start();
}

void PostgresCluster::start() {
  std::string output;
  const std::string options =
      "-c listen_addresses='' -k " + dir_ + " -p " + kPort + " -c fsync=off -c max_connections=200";
  if (!run(bin_ + "/pg_ctl -w -t 60 -D " + dir_ + "/data -l " + dir_ + "/log -o \"" + options +
               "\" start",
           &output)) {
    unavailable_ = "pg_ctl start failed: " + output;
    return;
  }
  running_ = true;
}

void PostgresCluster::stop() {
  if (!running_) return;
  run(bin_ + "/pg_ctl -w -t 60 -D " + dir_ + "/data -m fast stop");
  running_ = false;
}

std::string PostgresCluster::create_database(const std::string& name) {
  // The socket folder as a host: libpq takes a host starting with '/' as a Unix socket folder.
  const std::string admin = "host=" + dir_ + " port=" + kPort + " user=postgres dbname=postgres";
  pqxx::connection connection(admin);
  pqxx::nontransaction session(connection);
  session.exec("DROP DATABASE IF EXISTS " + session.quote_name(name));
  session.exec("CREATE DATABASE " + session.quote_name(name));
  std::string encoded;
  for (const char c : dir_) encoded += c == '/' ? std::string("%2F") : std::string(1, c);
  return "postgresql://postgres@" + encoded + ":" + kPort + "/" + name;
}

PostgresCluster::~PostgresCluster() {
  stop();
  if (!dir_.empty()) {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
}

}  // namespace vp::server::test
