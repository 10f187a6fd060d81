// The reservation store end to end: the hangarplan commands on a SQLite store, as a network runs
// through the day (init, book, cancel, outage), racing bookers, a booker killed mid-way, and the
// store's own index read in process.
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <iostream>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <thread>
#include <unordered_set>

#include "hangarplan/geometry/errors.h"
#include "hangarplan/geometry/diagnostics.h"
#include "hangarplan/store/booker.h"
#include "hangarplan/store/reservation_store.h"
#include "hangarplan/store/store_booking.h"
#include "support/plan_check.h"
#include "support/postgres_cluster.h"

using namespace hp;
using Json = nlohmann::json;

namespace {

const std::string kCli = HANGARPLAN_CLI;
const std::string kFleet40 = std::string(HANGARPLAN_SOURCE_DIR) + "/data/scenarios/paper_fleet40.json";

std::string run(const std::string& args, int expected) {
  int code = -1;
  const std::string log = test::run_command(kCli + " " + args, &code);
  INFO(args << "\n" << log);
  CHECK(code == expected);
  return log;
}

// The scenario's missions as an orders file, those for which keep(k) holds.
template <class Keep>
std::string orders_file(const std::string& name, Keep keep) {
  const Json scenario = Json::parse(test::read_text(kFleet40));
  Json orders = Json::array();
  for (std::size_t k = 0; k < scenario.at("missions").size(); ++k)
    if (keep(k)) orders.push_back(scenario.at("missions")[k]);
  const std::string path = test::temp_path(name);
  std::ofstream(path) << Json{{"missions", orders}}.dump();
  return path;
}
std::string all_orders() {
  return orders_file("orders-all.json", [](std::size_t) { return true; });
}

// Where a test's stores live: SQLite files in the test's folder, or databases of a throwaway
// PostgreSQL cluster (skipped visibly without the server binaries).
struct Backend {
  bool postgres = false;
  test::PostgresCluster* cluster = nullptr;

  explicit Backend(bool pg) : postgres(pg) {
    if (!pg) return;
    std::string why;
    cluster = test::PostgresCluster::get(&why);
    if (!cluster) std::cout << "HANGARPLAN-SKIP: " << why << std::endl;
  }
  bool available() const { return !postgres || cluster; }
  // A place for a new store: a file path, or a fresh database's URI (quoted for the shell by q()).
  std::string place(const std::string& name) {
    if (!postgres) return test::temp_path(name);
    std::string db = "hp_" + name;
    for (char& c : db)
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return cluster->create_database(db);
  }
  // Runs one statement on the store's own database.
  void sql(const std::string& where, const std::string& statement) const {
    if (postgres) {
      test::PostgresCluster::query(where, statement);
      return;
    }
    sqlite3* db = nullptr;
    REQUIRE(sqlite3_open(where.c_str(), &db) == SQLITE_OK);
    sqlite3_busy_timeout(db, 1000);
    const int rc = sqlite3_exec(db, statement.c_str(), nullptr, nullptr, nullptr);
    sqlite3_close(db);
    REQUIRE(rc == SQLITE_OK);
  }
  // Missions committed so far, read beside a writer (WAL on SQLite; MVCC on PostgreSQL); -1 if unreadable.
  std::int64_t committed(const std::string& where) const {
    if (postgres) {
      try {
        return std::stoll(test::PostgresCluster::query(where, "SELECT count(*) FROM missions"));
      } catch (const std::exception&) {
        return -1;
      }
    }
    sqlite3* db = nullptr;
    std::int64_t n = -1;
    if (sqlite3_open_v2(where.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
      sqlite3_busy_timeout(db, 1000);
      sqlite3_stmt* st = nullptr;
      if (sqlite3_prepare_v2(db, "SELECT count(*) FROM missions", -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW) n = sqlite3_column_int64(st, 0);
      sqlite3_finalize(st);
    }
    sqlite3_close(db);
    return n;
  }
};

std::string q(const std::string& s) { return "'" + s + "'"; }

// A store of the fleet-40 network (its legs cached in the test's own folder).
std::string new_store(Backend& b, const std::string& name) {
  const std::string store = b.place(name);
  run("store init " + q(store) + " --scenario " + kFleet40 + " --cache-dir " + test::temp_path("cache"), 0);
  return store;
}

Json store_plan(const std::string& store) {
  const std::string out = test::temp_path("store-plan.json");
  std::filesystem::remove(out);
  run("export " + q(store) + " --format plan -o " + out, 0);
  return Json::parse(test::read_text(out));
}

std::map<std::string, Json> by_id(const Json& plan) {
  std::map<std::string, Json> out;
  for (const Json& m : plan.at("missions")) out[m.at("id")] = m;
  return out;
}

std::string book_args(const std::string& store, const std::string& orders) { return "book " + q(store) + " " + orders + " --cache-dir " + test::temp_path("cache"); }

}  // namespace

void same_answers(Backend& backend) {
  const std::string store = new_store(backend, "same.db");
  const std::string log = run(book_args(store, all_orders()), 0);
  CHECK(log.find("40 of 40 orders booked") != std::string::npos);
  const std::string plan_file = test::temp_path("same-plan.json");
  run("plan " + kFleet40 + " -o " + plan_file + " --cache-dir " + test::temp_path("cache"), 0);
  const Json plan = Json::parse(test::read_text(plan_file));
  const Json stored = store_plan(store);
  const auto a = by_id(plan), b = by_id(stored);
  REQUIRE(a.size() == 40);
  REQUIRE(b.size() == 40);
  for (const auto& [id, m] : a) {
    INFO("mission " << id);
    CHECK(b.at(id).dump() == m.dump());
  }
  CHECK(stored.at("pad_bookings") == plan.at("pad_bookings"));
  CHECK(stored.at("hangars") == plan.at("hangars"));
  CHECK(stored.at("fleet") == plan.at("fleet"));
  run("check " + q(store), 0);
}

// A PostgreSQL store as the hangarplan before made it (no xid columns; pads excluded by hangar text,
// with an index of their spans of its own): opened, it is given what it lacks and books on, and the
// database still refuses a double-booked pad.
void older_postgres_store(Backend& backend) {
  const std::string store = new_store(backend, "older.db");
  run(book_args(store, orders_file("older-first.json", [](std::size_t k) { return k < 20; })), 0);
  backend.sql(store,
              "ALTER TABLE pad_holds DROP CONSTRAINT pad_holds_no_overlap; ALTER TABLE pad_holds DROP COLUMN hangar_no; DROP TABLE hangars; "
              "ALTER TABLE pad_holds ADD CONSTRAINT pad_holds_hangar_pad_span_mission_seq_excl EXCLUDE USING gist "
              "(hangar WITH =, pad WITH =, span WITH &&, mission_seq WITH <>); CREATE INDEX pad_holds_span ON pad_holds USING gist (span); "
              "DROP INDEX missions_xid; ALTER TABLE missions DROP COLUMN xid; ALTER TABLE outages DROP COLUMN xid");
  const std::string log = run(book_args(store, orders_file("older-rest.json", [](std::size_t k) { return k >= 20; })), 0);
  CHECK(log.find("20 of 20 orders booked") != std::string::npos);
  const Json stored = store_plan(store);
  CHECK(stored.at("missions").size() == 40);
  CHECK(stored.at("fleet").at("violations") == 0);
  run("check " + q(store), 0);
  // Every hold numbered; a second mission on a held pad refused by the exclusion constraint.
  CHECK(test::PostgresCluster::query(store, "SELECT count(*) FROM pad_holds WHERE hangar_no IS NULL") == "0");
  CHECK_THROWS_WITH(test::PostgresCluster::query(store, "INSERT INTO missions(id, order_json, plan_json, takeoff_s) VALUES ('twin', '{}', '{}', 0); "
                                                        "INSERT INTO pad_holds(mission_seq, k, hangar, hangar_no, pad, from_s, to_s, span) "
                                                        "SELECT (SELECT seq FROM missions WHERE id = 'twin'), 0, hangar, hangar_no, pad, from_s, to_s, span "
                                                        "FROM pad_holds LIMIT 1"),
                    Catch::Contains("pad_holds_no_overlap"));
}

void duplicates_and_cancel(Backend& backend) {
  const std::string store = new_store(backend, "cancel.db");
  run(book_args(store, all_orders()), 0);
  // Everything again: every order is a duplicate, named, and nothing changes.
  const std::string again = run(book_args(store, all_orders()), 1);
  CHECK(again.find("refused f1: the id \"f1\" is in the store already") != std::string::npos);
  CHECK(again.find("0 of 40 orders booked") != std::string::npos);
  CHECK(store_plan(store).at("missions").size() == 40);

  const Json before = by_id(store_plan(store)).at("f1");
  const std::string cancelled = run("cancel " + q(store) + " f1 f2 nosuch", 1);
  CHECK(cancelled.find("cancelled f1") != std::string::npos);
  CHECK(cancelled.find("not in the store: nosuch") != std::string::npos);
  const Json after = store_plan(store);
  CHECK(after.at("missions").size() == 38);
  for (const Json& b : after.at("pad_bookings")) CHECK(b.at("mission") != "f1");
  run("check " + q(store), 0);
  // Booked again into the room it left, the same mission gets a route again.
  const std::string f1 = orders_file("orders-f1.json", [](std::size_t k) { return k == 1; });
  const std::string rebook = run(book_args(store, f1), 0);
  CHECK(rebook.find("booked f1: take-off") != std::string::npos);
  CHECK(by_id(store_plan(store)).count("f1") == 1);
  CHECK(before.at("hangar_sequence").front() == by_id(store_plan(store)).at("f1").at("hangar_sequence").front());
  run("check " + q(store), 0);
}

void racing_bookers(Backend& backend) {
  // Both halves of the fleet at once, three times: each booker commits mission by mission, re-reading
  // what the other committed. (With that re-read left out, every round here found 14 to 27 violations.)
  const std::string odd = orders_file("orders-odd.json", [](std::size_t k) { return k % 2 == 0; });
  const std::string even = orders_file("orders-even.json", [](std::size_t k) { return k % 2 == 1; });
  for (int round = 0; round < 3; ++round) {
    const std::string store = new_store(backend, "race" + std::to_string(round) + ".db");
    int code_a = -1, code_b = -1;
    std::string log_a, log_b;
    std::thread a([&] { log_a = test::run_command(kCli + " " + book_args(store, odd), &code_a); });
    std::thread b([&] { log_b = test::run_command(kCli + " " + book_args(store, even), &code_b); });
    a.join();
    b.join();
    INFO(log_a << "\n" << log_b);
    CHECK((code_a == 0 || code_a == 1));
    CHECK((code_b == 0 || code_b == 1));
    const std::string check = run("check " + q(store), 0);
    CHECK(check.find("0 violations") != std::string::npos);
    // Every order is accounted for: booked (in the store) or refused with its reason.
    const auto stored = by_id(store_plan(store));
    for (const std::string* log : {&log_a, &log_b})
      for (std::size_t at = log->find("refused "); at != std::string::npos; at = log->find("refused ", at + 1)) CHECK(log->find(": ", at) != std::string::npos);
    CHECK(stored.size() <= 40);
    CHECK(stored.size() >= 30);
  }
}

void killed_booker(Backend& backend) {
  const std::string orders = all_orders();
  std::set<std::int64_t> counts;
  // Killed early (while it builds the world), and as soon as 1, 5 and 20 missions are committed:
  // the kill then falls inside a later mission's planning or its transaction.
  for (int after : {0, 1, 5, 20}) {
    const std::string store = new_store(backend, "kill" + std::to_string(after) + ".db");
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      const std::string cache = test::temp_path("cache");
      const int null = ::open("/dev/null", O_WRONLY);
      dup2(null, 1);
      dup2(null, 2);
      execl(kCli.c_str(), kCli.c_str(), "book", store.c_str(), orders.c_str(), "--cache-dir", cache.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    if (after > 0)
      while (backend.committed(store) < after && waitpid(child, nullptr, WNOHANG) == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    const std::int64_t kept = backend.committed(store);
    INFO("killed after " << after << " commits: " << kept << " missions in the store");
    counts.insert(kept);
    run("check " + q(store), 0);
    REQUIRE(store_plan(store).at("missions").size() == static_cast<std::size_t>(kept));
    // The next booker: what is there is refused as booked, the rest is booked round it.
    const std::string log = run(book_args(store, orders), kept == 0 ? 0 : 1);
    CHECK(log.find(std::to_string(40 - kept) + " of 40 orders booked") != std::string::npos);
    CHECK(store_plan(store).at("missions").size() == 40);
    run("check " + q(store), 0);
  }
  // At least one kill fell between two commits.
  CHECK(std::any_of(counts.begin(), counts.end(), [](std::int64_t n) { return n > 0 && n < 40; }));
}

void outage(Backend& backend) {
  const std::string store = new_store(backend, "outage.db");
  run(book_args(store, all_orders()), 0);
  // A relay stop of some mission: the hangar goes out of service over that stay.
  const Json plan = store_plan(store);
  std::string hangar, mission;
  double from = 0, to = 0, takeoff = 0;
  for (const Json& m : plan.at("missions")) {
    const Json& stops = m.at("schedule").at("stops");
    if (stops.empty()) continue;
    hangar = stops[0].at("hangar");
    from = stops[0].at("arrive_s");
    to = stops[0].at("depart_s");
    takeoff = m.at("legs")[0].at("times_s")[0];
    mission = m.at("id");
    break;
  }
  REQUIRE(!hangar.empty());
  // Whole seconds, so that the window the command reads is the one checked here.
  from = std::floor(from) - 30.0;
  to = std::ceil(to) + 30.0;
  // Taken off already by --now-s: reported, not moved.
  const std::string store_late = new_store(backend, "outage-late.db");
  run(book_args(store_late, all_orders()), 0);
  const std::string late = run("outage " + q(store_late) + " --hangar " + hangar + " --from-s " + std::to_string(from) + " --to-s " +
                                   std::to_string(to) + " --now-s " + std::to_string(takeoff + 1) + " --cache-dir " + test::temp_path("cache"),
                               0);
  CHECK(late.find("not moved: " + mission) != std::string::npos);
  CHECK(by_id(store_plan(store_late)).at(mission) == by_id(plan).at(mission));

  const std::string log = run("outage " + q(store) + " --hangar " + hangar + " --from-s " + std::to_string(from) + " --to-s " + std::to_string(to) +
                                  " --cache-dir " + test::temp_path("cache"),
                              0);
  CHECK(log.find("re-planned " + mission + ": take-off") != std::string::npos);
  const Json after = store_plan(store);
  CHECK(after.at("missions").size() == 40);
  // Nobody stands on the hangar in the window (nor within the turnaround of it).
  const double turnaround = after.at("fleet").at("pad_turnaround_s");
  for (const Json& b : after.at("pad_bookings")) {
    if (b.at("hangar") != hangar) continue;
    const double b_from = b.at("from_s");
    const double b_to = b.at("to_s").is_null() ? std::numeric_limits<double>::infinity() : b.at("to_s").get<double>();
    INFO("booking of " << b.at("mission") << " at " << hangar << ": " << b_from << " to " << b_to);
    CHECK((b_to + turnaround <= from || b_from >= to + turnaround));
  }
  run("check " + q(store), 0);
}

void refusals(Backend& backend) {
  const std::string orders = all_orders();
  // A made store whose format is another's.
  const std::string store = new_store(backend, "old.db");
  backend.sql(store, "UPDATE meta SET value = 'hangarplan.store/0' WHERE key = 'format'");
  std::string log = run(book_args(store, orders), 2);
  CHECK(log.find("a store of format \"hangarplan.store/0\"") != std::string::npos);
  CHECK(log.find("reads hangarplan.store/1 only") != std::string::npos);

  if (backend.postgres) {
    // A server that is not there, and a database that is not a store.
    log = run(book_args("postgresql://postgres@/nowhere?host=/nonexistent-hangarplan&port=1", orders), 2);
    CHECK(log.find("cannot connect to the PostgreSQL server") != std::string::npos);
    log = run(book_args(backend.place("empty"), orders), 2);
    CHECK(log.find("not a hangarplan store") != std::string::npos);
  } else {
    log = run(book_args(test::temp_path("nothing-here.db"), orders), 2);
    CHECK(log.find("no store here") != std::string::npos);
    log = run(book_args(kFleet40, orders), 2);
    CHECK(log.find("not a hangarplan store") != std::string::npos);
  }
  log = run("store init " + q(new_store(backend, "twice.db")) + " --scenario " + kFleet40, 2);
  CHECK(log.find("a store is made once") != std::string::npos);

  // Bad orders: nothing is booked, the store is unchanged.
  const std::string fresh = new_store(backend, "bad-orders.db");
  const std::string bad = test::temp_path("bad-orders.json");
  std::ofstream(bad) << R"({"missions": [{"id": "x", "start": {"hangar": "H1"}, "goal": {"hangar": "NOPE"}}]})";
  log = run(book_args(fresh, bad), 2);
  CHECK(log.find("bad-orders.json") != std::string::npos);
  CHECK(log.find("NOPE") != std::string::npos);
  std::ofstream(bad) << R"({"orders": []})";
  log = run(book_args(fresh, bad), 2);
  CHECK(log.find("unknown key") != std::string::npos);
  CHECK(store_plan(fresh).at("missions").empty());
}

// The fleet-40 missions as orders between hangars named by id (the hangars `plan` gives their ends),
// a document a line.
std::vector<std::string> hangar_orders() {
  const std::string plan_file = test::temp_path("hangar-orders-plan.json");
  run("plan " + kFleet40 + " -o " + plan_file + " --cache-dir " + test::temp_path("cache"), 0);
  const Json plan = Json::parse(test::read_text(plan_file));
  const Json scenario = Json::parse(test::read_text(kFleet40));
  const std::map<std::string, Json> planned = by_id(plan);
  std::vector<std::string> out;
  for (const Json& order : scenario.at("missions")) {
    const Json& m = planned.at(order.at("id"));
    Json o = order;
    o["start"] = Json::object({{"hangar", m.at("start")}});
    o["goal"] = Json::object({{"hangar", m.at("goal")}});
    out.push_back(Json{{"missions", {o}}}.dump());
  }
  return out;
}

std::string lines_file(const std::string& name, const std::vector<std::string>& lines) {
  const std::string path = test::temp_path(name);
  std::ofstream f(path);
  for (const std::string& l : lines) f << l << "\n";
  return path;
}

std::string serve_args(const std::string& store, const std::string& lines) {
  return "book " + q(store) + " --serve --cache-dir " + test::temp_path("cache") + " < " + lines;
}

void served_booker(Backend& backend) {
  // Order by order: each by a `book` of its own, and all by one booker that stays up, into two
  // empty stores: the same missions and pad bookings, to the byte. The ends named by hangar id
  // (nothing built per order) and by cell (placed as `book` places them).
  const std::vector<std::string> by_hangar = hangar_orders();
  std::vector<std::string> by_cell;
  for (std::size_t k = 0; k < 40; ++k) by_cell.push_back(test::read_text(orders_file("orders-" + std::to_string(k) + ".json", [k](std::size_t j) { return j == k; })));
  for (const std::vector<std::string>* lines : {&by_hangar, static_cast<const std::vector<std::string>*>(&by_cell)}) {
    const std::string form = lines == &by_hangar ? "hangar" : "cell";
    const std::string one_by_one = new_store(backend, "served-one-" + form + ".db"), served = new_store(backend, "served-" + form + ".db");
    for (std::size_t k = 0; k < lines->size(); ++k) {
      const std::string file = test::temp_path("order-line.json");
      std::ofstream(file) << (*lines)[k];
      int code = -1;
      test::run_command(kCli + " " + book_args(one_by_one, file), &code);
      CHECK((code == 0 || code == 1));
    }
    int code = -1;
    const std::string log = test::run_command(kCli + " " + serve_args(served, lines_file("lines.txt", *lines)), &code);
    INFO(log);
    CHECK((code == 0 || code == 1));
    CHECK(log.find("ready: ") != std::string::npos);
    CHECK(log.find("line 40: ") != std::string::npos);
    const Json a = store_plan(one_by_one), b = store_plan(served);
    CHECK(a.at("missions").size() >= 35);
    CHECK(b.at("missions") == a.at("missions"));
    CHECK(b.at("pad_bookings") == a.at("pad_bookings"));
    run("check " + q(served), 0);
  }

  // A booker that stays up sees what others did meanwhile: a cancellation (the room it leaves is
  // booked again, by the same route), and missions another booker committed (booked round them).
  const std::string store = new_store(backend, "served-live.db");
  const auto handle = open_store(store), other = open_store(store);
  Booker booker(*handle, WorldBuildOptions{.cache_dir = test::temp_path("cache")}, silent_diagnostics());
  std::map<std::string, OrderOutcome> first;
  for (std::size_t k = 0; k < 20; ++k) {
    const OrderOutcome o = booker.book(by_hangar[k], "line").at(0);
    first[o.id] = o;
  }
  REQUIRE(first.at("f1").result == OrderResult::booked);
  CHECK(cancel_missions(*other, {"f1"}) == std::vector<bool>{true});
  const OrderOutcome again = booker.book(by_hangar[1], "line").at(0);
  CHECK(again.result == OrderResult::booked);
  CHECK(again.takeoff_s == first.at("f1").takeoff_s);
  CHECK(again.landing_s == first.at("f1").landing_s);
  const std::string rest = lines_file("rest.txt", std::vector<std::string>(by_hangar.begin() + 20, by_hangar.begin() + 30));
  int served_code = -1;
  const std::string served_log = test::run_command(kCli + " " + serve_args(store, rest), &served_code);
  INFO(served_log);
  CHECK(served_code == 0);
  for (std::size_t k = 30; k < 40; ++k) {
    const OrderOutcome o = booker.book(by_hangar[k], "line").at(0);
    INFO(o.id << ": " << o.reason);
    CHECK(o.result == OrderResult::booked);
  }
  // An id the other booker took is refused as booked, not booked twice.
  CHECK(booker.book(by_hangar[25], "line").at(0).result == OrderResult::duplicate);
  const std::string check = run("check " + q(store), 0);
  CHECK(check.find("0 violations") != std::string::npos);
  CHECK(store_plan(store).at("missions").size() >= 35);

  // A bad line is named and skipped; the lines after it are booked.
  const std::string fresh = new_store(backend, "served-bad.db");
  const std::string bad = run(serve_args(fresh, lines_file("bad.txt", {by_hangar[0], "{\"missions\": [", by_hangar[2], by_hangar[0]})), 2);
  CHECK(bad.find("error: standard input, line 2") != std::string::npos);
  CHECK(bad.find("line 2: not booked (bad input)") != std::string::npos);
  CHECK(bad.find("line 3: 1 of 1 orders booked") != std::string::npos);
  CHECK(bad.find("refused f0: the id \"f0\" is in the store already") != std::string::npos);
  CHECK(store_plan(fresh).at("missions").size() == 2);
  run("book " + q(fresh) + " --cache-dir " + test::temp_path("cache"), 2);
}

void index_window(Backend& backend) {
  const std::string path = backend.place("index.db");
  // The network's hangars: the ones the holds below name.
  nlohmann::json hangars = nlohmann::json::array({{{"id", "H \"1\", {2}\\"}}, {{"id", "NULL"}}});
  for (const char* id : {"early", "late", "parked", "next", "odd", "second", "after-early", "slow", "fast"})
    for (const char* side : {"A-", "B-"}) hangars.push_back({{"id", side + std::string(id)}});
  create_store(path, StoreHeader{kStoreFormat, nlohmann::json{{"hangars", hangars}}.dump(), "{}", "2026-01-01T00:00:00Z", "test", 60.0});
  auto store = open_store(path);
  auto mission = [](const std::string& id, double t0, double t1, std::optional<double> hold_to) {
    StoreMission m;
    m.id = id;
    m.order_json = "{}";
    m.plan_json = "{}";
    m.takeoff_s = t0;
    m.holds = {{"A-" + id, 0, t0 - 10.0, t0}, {"B-" + id, 0, t1, hold_to}};
    m.flights = {{{0, 0, 30}, {1000, 0, 30}, t0, (t0 + t1) / 2}, {{1000, 0, 30}, {1000, 1000, 30}, (t0 + t1) / 2, t1}};
    return m;
  };
  store->begin_write();
  store->insert(mission("early", 0.0, 100.0, 200.0));
  store->insert(mission("late", 5000.0, 5100.0, 5200.0));
  store->insert(mission("parked", 100.0, 150.0, std::nullopt));
  store->insert(StoreOutage{0, "H3", 3000.0, 4000.0});
  store->commit();
  auto ids = [](const StoreContents& c) {
    std::vector<std::string> out;
    for (const StoreMission& m : c.missions) out.push_back(m.id);
    for (const StoreOutage& o : c.outages) out.push_back("outage " + o.hangar);
    return out;
  };
  CHECK(ids(store->read(1000.0, 2000.0)) == std::vector<std::string>{"parked"});  // held to the end
  CHECK(ids(store->read(150.0, 160.0)) == std::vector<std::string>{"early", "parked"});
  CHECK(ids(store->read(3500.0, 5050.0)) == std::vector<std::string>{"late", "parked", "outage H3"});
  // A read from a mark: what was committed after the read that gave it.
  const StoreMark mark = store->read_all().mark;
  store->begin_write();
  const std::int64_t next_seq = store->insert(mission("next", 200.0, 300.0, 400.0));
  store->insert(StoreOutage{0, "H4", 3000.0, 4000.0});
  store->commit();
  CHECK(ids(store->read(0.0, 1e9, mark)) == std::vector<std::string>{"next", "outage H4"});
  const std::unordered_set<std::int64_t> have{next_seq};  // the writer has its own
  CHECK(ids(store->read(0.0, 1e9, mark, MissionRows::whole, &have)) == std::vector<std::string>{"outage H4"});
  CHECK(ids(store->read(1000.0, 2000.0, mark)).empty());  // and in the window only
  CHECK(store->read_all().missions_in_store == 4);
  store->begin_write();
  CHECK(store->remove("next"));
  store->commit();
  // A booking read back is the booking written, to the bit.
  const StoreMission late = store->read(5050.0, 5060.0).missions.at(0);
  CHECK(late.flights.size() == 2);
  CHECK(late.flights[1].t1 == 5100.0);
  CHECK(late.holds[1].to_s == 5200.0);
  CHECK(late.plan_json == "{}");
  // What a booking reads of the others: their reservations, not their documents.
  const StoreMission bare = store->read(5050.0, 5060.0, {}, MissionRows::reservations).missions.at(0);
  CHECK(bare.id == "late");
  CHECK(bare.plan_json.empty());
  CHECK(bare.order_json.empty());
  CHECK(bare.takeoff_s == late.takeoff_s);
  CHECK(bare.flights.size() == 2);
  CHECK(bare.holds.size() == 2);
  CHECK(ids(store->read_all()).size() == 5);  // three missions, two outages
  store->begin_write();
  CHECK(store->remove("late"));
  CHECK_FALSE(store->remove("late"));
  store->commit();
  CHECK(ids(store->read(5050.0, 5060.0)) == std::vector<std::string>{"parked"});
  // Hangar ids that PostgreSQL's array literals must quote, numbers that only 17 digits give back,
  // and flights read back in their flight order.
  StoreMission odd = mission("odd", 7000.0, 7100.0, 7200.0);
  odd.holds = {{"H \"1\", {2}\\", 1, 7000.1, std::nullopt}, {"NULL", 0, 0.1 + 0.2, 7000.0 / 3.0}};
  odd.flights.clear();
  for (int k = 0; k < 7; ++k) {
    const double d = k;
    odd.flights.push_back({{d * 0.1, -d / 3.0, 30.0}, {(d + 1.0) * 0.1, -(d + 1.0) / 3.0, 30.0}, 7000.0 + d / 7.0, 7000.0 + (d + 1.0) / 7.0});
  }
  store->begin_write();
  store->insert(odd);
  store->commit();
  bool found = false;
  for (const StoreMission& m : store->read(7000.5, 7000.6).missions) {
    if (m.id != "odd") continue;
    found = true;
    REQUIRE(m.holds.size() == odd.holds.size());
    for (std::size_t k = 0; k < m.holds.size(); ++k) {
      CHECK(m.holds[k].hangar == odd.holds[k].hangar);
      CHECK(m.holds[k].pad == odd.holds[k].pad);
      CHECK(m.holds[k].from_s == odd.holds[k].from_s);
      CHECK(m.holds[k].to_s == odd.holds[k].to_s);
    }
    REQUIRE(m.flights.size() == odd.flights.size());
    for (std::size_t k = 0; k < m.flights.size(); ++k) {
      CHECK(m.flights[k].a == odd.flights[k].a);
      CHECK(m.flights[k].b == odd.flights[k].b);
      CHECK(m.flights[k].t0 == odd.flights[k].t0);
      CHECK(m.flights[k].t1 == odd.flights[k].t1);
    }
  }
  CHECK(found);
  store->begin_write();
  CHECK(store->remove("odd"));
  store->commit();
  if (backend.postgres) {
    // The exclusion constraint: a second mission on a held pad, overlapping its hold (with the
    // turnaround), is refused by the database itself; one a turnaround after it is not.
    StoreMission second = mission("second", 160.0, 170.0, 180.0);
    second.holds = {{"B-parked", 0, 1000.0, 1010.0}};
    store->begin_write();
    CHECK_THROWS_WITH(store->insert(second), Catch::Contains("exclusion constraint"));
    store->rollback();
    StoreMission after_early = mission("after-early", 300.0, 400.0, 410.0);
    after_early.holds = {{"B-early", 0, 200.0 + 60.0, 270.0}};
    store->begin_write();
    CHECK_NOTHROW(store->insert(after_early));
    store->commit();
    after_early.id = "too-soon";
    after_early.holds = {{"B-early", 0, 200.0 + 59.0, 270.0}};
    store->begin_write();
    CHECK_THROWS(store->insert(after_early));
    store->rollback();
    // Two writers in areas apart commit side by side, the one with the higher seq first: a reader
    // that read between the two commits still gets the other from its mark.
    auto other = open_store(path);
    const StoreMark before = store->read_all().mark;
    store->begin_write({{1, 2}, {}});
    store->insert(mission("slow", 600.0, 700.0, 800.0));
    other->begin_write({{3, 4}, {}});  // does not wait for the first
    other->insert(mission("fast", 610.0, 710.0, 810.0));
    other->commit();
    auto reader = open_store(path);
    const StoreContents between = reader->read(0.0, 1e9, before);
    CHECK(ids(between) == std::vector<std::string>{"fast"});
    store->commit();
    // (and perhaps "fast" again: readers skip the seqs they have)
    const std::vector<std::string> after = ids(reader->read(0.0, 1e9, between.mark));
    CHECK(std::find(after.begin(), after.end(), "slow") != after.end());
  }
}

// Every case above on both back ends.
TEST_CASE("Booking a scenario's missions into an empty store gives the plan that plan gives (SQLite)", "[store][cli][e2e]") {
  Backend b(false);
  same_answers(b);
}
TEST_CASE("Booking a scenario's missions into an empty store gives the plan that plan gives (PostgreSQL)", "[store][cli][e2e][postgres]") {
  Backend b(true);
  if (b.available()) same_answers(b);
}
TEST_CASE("A store refuses an id it holds, frees what a cancelled mission held, and says when an id is not there (SQLite)", "[store][cli][e2e]") {
  Backend b(false);
  duplicates_and_cancel(b);
}
TEST_CASE("A store refuses an id it holds, frees what a cancelled mission held, and says when an id is not there (PostgreSQL)", "[store][cli][e2e][postgres]") {
  Backend b(true);
  if (b.available()) duplicates_and_cancel(b);
}
TEST_CASE("Two bookers racing on one store never double-book a pad nor break separation (SQLite)", "[store][cli][e2e]") {
  Backend b(false);
  racing_bookers(b);
}
TEST_CASE("Two bookers racing on one store never double-book a pad nor break separation (PostgreSQL)", "[store][cli][e2e][postgres]") {
  Backend b(true);
  if (b.available()) racing_bookers(b);
}
TEST_CASE("A booker killed at any moment leaves only whole missions, a clean check, and a store the next booker uses (SQLite)", "[store][cli][e2e]") {
  Backend b(false);
  killed_booker(b);
}
TEST_CASE("A booker killed at any moment leaves only whole missions, a clean check, and a store the next booker uses (PostgreSQL)", "[store][cli][e2e][postgres]") {
  Backend b(true);
  if (b.available()) killed_booker(b);
}
TEST_CASE("An outage re-plans the missions through the hangar that have not taken off, and reports those in the air (SQLite)", "[store][cli][e2e]") {
  Backend b(false);
  outage(b);
}
TEST_CASE("An outage re-plans the missions through the hangar that have not taken off, and reports those in the air (PostgreSQL)", "[store][cli][e2e][postgres]") {
  Backend b(true);
  if (b.available()) outage(b);
}
TEST_CASE("A store is refused with a clear message when it is not one, not of this version, or not reachable (SQLite)", "[store][cli]") {
  Backend b(false);
  refusals(b);
}
TEST_CASE("A store is refused with a clear message when it is not one, not of this version, or not reachable (PostgreSQL)", "[store][cli][postgres]") {
  Backend b(true);
  if (b.available()) refusals(b);
}
TEST_CASE("A booker that stays up books what book books order by order and sees what others cancel and book meanwhile (SQLite)", "[store][cli][e2e]") {
  Backend b(false);
  served_booker(b);
}
TEST_CASE("A booker that stays up books what book books order by order and sees what others cancel and book meanwhile (PostgreSQL)", "[store][cli][e2e][postgres]") {
  Backend b(true);
  if (b.available()) served_booker(b);
}
TEST_CASE("A PostgreSQL store made by the hangarplan before is upgraded when opened and books on", "[store][cli][e2e][postgres]") {
  Backend b(true);
  if (b.available()) older_postgres_store(b);
}
TEST_CASE("The store's index finds the reservations in a time window, and only those (SQLite)", "[store]") {
  Backend b(false);
  index_window(b);
}
TEST_CASE("The store's index finds the reservations in a time window, and only those (PostgreSQL)", "[store][postgres]") {
  Backend b(true);
  if (b.available()) index_window(b);
}
