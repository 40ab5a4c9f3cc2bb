#pragma once
// A throwaway PostgreSQL cluster for tests: initdb (as the postgres user when run as root) into a
// temporary folder, listening only on a Unix socket in it; stopped and removed by the destructor,
// whatever the test did. When PostgreSQL cannot be started, unavailable() says why (tests skip
// with it).
#include <string>

namespace vp::server::test {

class PostgresCluster {
 public:
  PostgresCluster();
  ~PostgresCluster();
  PostgresCluster(const PostgresCluster&) = delete;
  PostgresCluster& operator=(const PostgresCluster&) = delete;

  /// Empty when the cluster runs; otherwise why it does not.
  const std::string& unavailable() const { return unavailable_; }
  /// A new empty database and its URL (postgresql://postgres@SOCKET_DIR:PORT/NAME).
  std::string create_database(const std::string& name);
  /// Stops the server (fast shutdown: connections are cut) and starts it again.
  void stop();
  void start();

 private:
  /// Runs a PostgreSQL program (as the postgres user when root); true on exit status 0.
  bool run(const std::string& command, std::string* output = nullptr) const;

  std::string bin_;
  std::string dir_;
  std::string unavailable_;
  bool running_ = false;
};

}  // namespace vp::server::test
