#include "support/postgres_cluster.h"

#include <libpq-fe.h>
#include <pwd.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "support/plan_check.h"

namespace hp::test {
namespace {

bool has_tools(const std::filesystem::path& dir) {
  std::error_code ec;
  return std::filesystem::exists(dir / "initdb", ec) && std::filesystem::exists(dir / "pg_ctl", ec);
}

std::string server_bin() {
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    for (std::string d; std::getline(dirs, d, ':');)
      if (!d.empty() && has_tools(d)) return d;
  }
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/usr/lib/postgresql", ec))
    if (has_tools(e.path() / "bin")) found.push_back(e.path() / "bin");
  if (found.empty()) return "";
  std::sort(found.begin(), found.end());
  return found.back().string();
}

std::unique_ptr<PostgresCluster>& instance() {
  static std::unique_ptr<PostgresCluster> cluster;
  return cluster;
}

}  // namespace

std::string PostgresCluster::run(const std::string& tool, const std::string& args, int* code) const {
  const std::string command = bin_ + "/" + tool + " " + args;
  return run_command(as_postgres_ ? "runuser -u postgres -- " + command : command, code);
}

PostgresCluster* PostgresCluster::get(std::string* why_not) {
  auto& cluster = instance();
  if (cluster) return cluster.get();
  const std::string bin = server_bin();
  if (bin.empty()) {
    *why_not = "no PostgreSQL server binaries (initdb, pg_ctl) on PATH or in /usr/lib/postgresql/*/bin (scripts/install-deps.sh installs Debian's postgresql)";
    return nullptr;
  }
  std::unique_ptr<PostgresCluster> c(new PostgresCluster);
  c->bin_ = bin;
  c->as_postgres_ = geteuid() == 0;
  const passwd* postgres = c->as_postgres_ ? getpwnam("postgres") : nullptr;
  if (c->as_postgres_ && !postgres) {
    *why_not = "running as root, and there is no postgres user to run the server as";
    return nullptr;
  }
  char tmpl[] = "/tmp/hangarplan-pg-XXXXXX";
  if (!mkdtemp(tmpl)) {
    *why_not = "cannot make a temporary folder";
    return nullptr;
  }
  c->dir_ = tmpl;
  if (postgres && chown(tmpl, postgres->pw_uid, postgres->pw_gid) != 0) {
    *why_not = "cannot give the temporary folder to the postgres user";
    return nullptr;
  }
  int code = -1;
  const std::string init = c->run("initdb", "-D " + c->dir_ + "/data -U postgres --auth=trust -E UTF8 --no-sync", &code);
  if (code != 0) {
    *why_not = "initdb failed: " + init;
    return nullptr;
  }
  for (int attempt = 0; attempt < 8; ++attempt) {
    const int port = 20000 + static_cast<int>((getpid() * 7 + attempt * 1009) % 30000);
    c->run("pg_ctl", "-D " + c->dir_ + "/data -w -l " + c->dir_ + "/log -o \"-p " + std::to_string(port) + " -k " + c->dir_ +
                         " -c listen_addresses='' -c fsync=off -c max_connections=30\" start",
           &code);
    if (code == 0) {
      c->port_ = port;
      break;
    }
  }
  if (c->port_ == 0) {
    *why_not = "the server did not start (" + c->dir_ + "/log)";
    return nullptr;
  }
  cluster = std::move(c);
  return cluster.get();
}

PostgresCluster::~PostgresCluster() {
  int code = -1;
  run("pg_ctl", "-D " + dir_ + "/data -m immediate stop", &code);
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::string PostgresCluster::create_database(const std::string& name) {
  query("postgresql://postgres@/postgres?host=" + dir_ + "&port=" + std::to_string(port_), "CREATE DATABASE \"" + name + "\"");
  return "postgresql://postgres@/" + name + "?host=" + dir_ + "&port=" + std::to_string(port_);
}

std::string PostgresCluster::query(const std::string& uri, const std::string& sql) {
  PGconn* conn = PQconnectdb(uri.c_str());
  if (PQstatus(conn) != CONNECTION_OK) {
    const std::string why = PQerrorMessage(conn);
    PQfinish(conn);
    throw std::runtime_error("cannot connect to " + uri + ": " + why);
  }
  PGresult* r = PQexec(conn, sql.c_str());
  const ExecStatusType status = PQresultStatus(r);
  std::string out;
  if (status == PGRES_TUPLES_OK && PQntuples(r) > 0) out = PQgetvalue(r, 0, 0);
  const std::string why = PQresultErrorMessage(r);
  PQclear(r);
  PQfinish(conn);
  if (status != PGRES_TUPLES_OK && status != PGRES_COMMAND_OK) throw std::runtime_error(sql + ": " + why);
  return out;
}

}  // namespace hp::test
