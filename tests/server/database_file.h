#pragma once
// The server's database file seen with the sqlite3 API alone (no server code), as an operator or
// another program would see it: for tests that inspect or damage what the server stored.
#include <string>

namespace vp::server::test {

/// The first column of the first row as text ("" when there is none or the query fails).
std::string sqlite_scalar(const std::string& path, const std::string& sql);
/// Runs statements; the test fails when they do.
void sqlite_execute(const std::string& path, const std::string& sql);

}  // namespace vp::server::test
