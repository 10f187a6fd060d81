#pragma once
// A throwaway PostgreSQL cluster for the store tests: initdb into a temporary folder, the server on
// a Unix socket there and a port of its own, stopped and removed when the test process ends. Run as
// the postgres user when the tests run as root (initdb refuses root). Debian's server binaries
// (/usr/lib/postgresql/<version>/bin, or initdb and pg_ctl on PATH); without them there is no
// cluster, and the caller skips visibly.

#include <memory>
#include <string>

namespace hp::test {

class PostgresCluster {
 public:
  // The process's cluster, started on first use; null (and why_not set) if it cannot be.
  static PostgresCluster* get(std::string* why_not);
  ~PostgresCluster();

  // A new, empty database; its URI.
  std::string create_database(const std::string& name);
  // Runs SQL on a database (by URI); returns the first column of the first row, or "".
  static std::string query(const std::string& uri, const std::string& sql);

 private:
  PostgresCluster() = default;
  std::string bin_, dir_;
  int port_ = 0;
  bool as_postgres_ = false;
  std::string run(const std::string& tool, const std::string& args, int* code) const;
};

}  // namespace hp::test
