#include "store_benchmark.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench_support.h"
#include "hangarplan/data/json_view.h"
#include "hangarplan/data/plan_writer.h"
#include "hangarplan/data/scenario_reader.h"
#include "hangarplan/geometry/atomic_file.h"
#include "hangarplan/geometry/voxel_cache.h"
#include "hangarplan/store/booker.h"
#include "hangarplan/store/store_booking.h"
#include "planner_benchmark.h"
#include "table.h"

namespace hp {
namespace {

using Json = nlohmann::ordered_json;

struct Bench {
  const StoreBenchmarkOptions& o;
  std::string cli, dir, cache;
  WorldBuildOptions world;
  std::vector<Json> orders;  // the scenario's planned missions as orders, in release order
  int databases = 0;

  std::string file(const std::string& name, std::size_t from, std::size_t to) const {
    Json list = Json::array();
    for (std::size_t k = from; k < to; ++k) list.push_back(orders[k]);
    const std::string path = dir + "/" + name;
    std::ofstream(path) << Json{{"missions", list}}.dump();
    return path;
  }
  // A new, empty store: a SQLite file, or a database made on the PostgreSQL server.
  std::string fresh_store(bool postgres, const StoreHeader& header) {
    std::string where;
    if (postgres) {
      const std::string name = "hangarbench_store_" + std::to_string(getpid()) + "_" + std::to_string(databases++);
      output_of("psql '" + o.postgres + "' -q -c 'CREATE DATABASE " + name + "' 2>&1");
      const std::size_t slash = o.postgres.find('/', o.postgres.find("://") + 3);
      const std::size_t query = o.postgres.find('?', slash);
      where = o.postgres.substr(0, slash + 1) + name + (query == std::string::npos ? "" : o.postgres.substr(query));
    } else {
      where = dir + "/store" + std::to_string(databases++) + ".db";
    }
    create_store(where, header);
    return where;
  }
  // book --serve fed the files' orders a line each: its start-up (until it says it is ready) and
  // the orders per second after.
  std::pair<double, double> serve_cli(const std::string& store, const std::vector<std::string>& files) const {
    const std::string lines = dir + "/lines.txt";
    {
      std::ofstream l(lines);
      for (const std::string& f : files) l << Json::parse(std::ifstream(f)).dump() << "\n";
    }
    const double t0 = now_s();
    FILE* p = popen((cli + " book '" + store + "' --serve --cache-dir " + cache + " < " + lines + " 2>&1").c_str(), "r");
    if (!p) throw InfeasibleError("cannot run " + cli);
    double ready = 0.0;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, p))
      if (ready == 0.0 && std::string(buffer).rfind("ready:", 0) == 0) ready = now_s();
    pclose(p);
    const double end = now_s();
    return {ready - t0, static_cast<double>(files.size()) / (end - ready)};
  }
  double book_cli(const std::string& store, const std::string& orders_file) const {
    const double t0 = now_s();
    output_of(cli + " book '" + store + "' " + orders_file + " --cache-dir " + cache + " 2>&1");
    return now_s() - t0;
  }
};

std::size_t booked(const std::vector<OrderOutcome>& outcomes) {
  return static_cast<std::size_t>(std::count_if(outcomes.begin(), outcomes.end(), [](const OrderOutcome& o) { return o.result == OrderResult::booked; }));
}

Json backend_figures(Bench& b, bool postgres, const StoreHeader& header, Table& table) {
  const std::size_t n = b.orders.size();
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(b.o.orders), n / 2);
  const std::string base = b.file("base.json", 0, n - k);
  std::vector<std::string> singles;
  for (std::size_t j = n - k; j < n; ++j) singles.push_back(b.file("one" + std::to_string(j) + ".json", j, j + 1));
  std::vector<double> batch_s, one_s, booker_one_s, cli_orders_per_s, serve_start_s, serve_orders_per_s, one_booker_s, two_bookers_s;
  std::size_t base_booked = 0, two_booked = 0;
  for (int run = 0; run < b.o.runs; ++run) {
    const std::string store = b.fresh_store(postgres, header);
    auto opened = open_store(store);
    double t0 = now_s();
    base_booked = booked(book_orders(*opened, base, b.world, silent_diagnostics()));
    batch_s.push_back(now_s() - t0);
    std::vector<std::string> ids;
    for (const std::string& single : singles) {
      t0 = now_s();
      const auto outcome = book_orders(*opened, single, b.world, silent_diagnostics());
      one_s.push_back(now_s() - t0);
      ids.push_back(outcome.at(0).id);
    }
    cancel_missions(*opened, ids);
    {
      // The same orders into a booker that stays up (made, as the world is warm, before the clock).
      Booker booker(*opened, b.world, silent_diagnostics());
      ids.clear();
      for (const std::string& single : singles) {
        const std::string text = read_json_text(single);
        t0 = now_s();
        const auto outcome = booker.book(text, single);
        booker_one_s.push_back(now_s() - t0);
        ids.push_back(outcome.at(0).id);
      }
    }
    cancel_missions(*opened, ids);
    double cli_s = 0.0;
    for (const std::string& single : singles) cli_s += b.book_cli(store, single);
    cli_orders_per_s.push_back(static_cast<double>(k) / cli_s);
    cancel_missions(*opened, ids);
    const auto [start_s, served_per_s] = b.serve_cli(store, singles);
    serve_start_s.push_back(start_s);
    serve_orders_per_s.push_back(served_per_s);
    // The whole set by one booker, then by two at once (every other order each), on fresh stores.
    const std::string all = b.file("all.json", 0, n);
    one_booker_s.push_back(b.book_cli(b.fresh_store(postgres, header), all));
    Json halves[2] = {Json::array(), Json::array()};
    for (std::size_t j = 0; j < n; ++j) halves[j % 2].push_back(b.orders[j]);
    std::string files[2];
    for (int h = 0; h < 2; ++h) {
      files[h] = b.dir + "/half" + std::to_string(h) + ".json";
      std::ofstream(files[h]) << Json{{"missions", halves[h]}}.dump();
    }
    const std::string shared = b.fresh_store(postgres, header);
    t0 = now_s();
    std::thread second([&] { b.book_cli(shared, files[1]); });
    b.book_cli(shared, files[0]);
    second.join();
    two_bookers_s.push_back(now_s() - t0);
    two_booked = open_store(shared)->read_all().missions.size();
  }
  const std::string name = postgres ? "PostgreSQL" : "SQLite";
  const double one_order_ms = 1000.0 * median(one_s);
  const double speedup = median(one_booker_s) / median(two_bookers_s);
  table.add_row({name, std::to_string(base_booked) + " / " + std::to_string(n - k), fixed(median(batch_s), 2) + " s", fixed(one_order_ms, 0) + " ms",
             fixed(1000.0 * median(booker_one_s), 1) + " ms", fixed(median(cli_orders_per_s), 1),
             fixed(median(serve_orders_per_s), 1) + " (start-up " + fixed(median(serve_start_s), 2) + " s)", fixed(median(one_booker_s), 2) + " s", fixed(median(two_bookers_s), 2) + " s (" + std::to_string(two_booked) + " booked)",
             fixed(speedup, 2) + "x"});
  return {{"backend", name},
          {"orders_in_store", base_booked},
          {"batch_booking_s_median", median(batch_s)},
          {"batch_booking_s", batch_s},
          {"one_order_in_process_ms_median", one_order_ms},
          {"one_order_in_process_s", one_s},
          {"one_order_booker_ms_median", 1000.0 * median(booker_one_s)},
          {"one_order_booker_s", booker_one_s},
          {"cli_orders_per_s_median", median(cli_orders_per_s)},
          {"serve_orders_per_s_median", median(serve_orders_per_s)},
          {"serve_orders_per_s", serve_orders_per_s},
          {"serve_start_s_median", median(serve_start_s)},
          {"cli_orders_per_s", cli_orders_per_s},
          {"one_booker_s_median", median(one_booker_s)},
          {"two_bookers_s_median", median(two_bookers_s)},
          {"two_bookers_booked", two_booked},
          {"two_bookers_throughput_over_one", speedup}};
}

}  // namespace

int run_store_benchmark(const StoreBenchmarkOptions& o, const std::string& hangarplan_cli, std::ostream& out) {
  char tmpl[] = "/tmp/hangarbench-store-XXXXXX";
  if (!mkdtemp(tmpl)) throw InfeasibleError("cannot make a temporary folder");
  Bench b{o, hangarplan_cli, tmpl, default_voxel_cache_dir(), {}, {}, 0};
  b.world.cache_dir = b.cache;
  // The orders: the scenario's missions as planned (explicit hangars and releases), in release order.
  const Scenario scenario = load_scenario(o.scenario);
  const ScenarioPlan planned = plan_scenario(scenario, b.world, silent_diagnostics());
  const PlanDoc doc = plan_document(scenario, planned);
  for (const PlanMissionDoc& m : doc.missions)
    b.orders.push_back({{"id", m.id}, {"start", {{"hangar", m.start}}}, {"goal", {{"hangar", m.goal}}}, {"release_s", m.release_s}});
  std::stable_sort(b.orders.begin(), b.orders.end(), [](const Json& x, const Json& y) { return x["release_s"].get<double>() < y["release_s"].get<double>(); });
  const StoreHeader header = store_init(o.scenario, b.world, silent_diagnostics()).header;

  Table table({"store", "orders in it", "booked in one call", "one more order, `book`", "one more order, booker", "orders/s, `book`",
               "orders/s, `book --serve`", "all, one booker", "all, two bookers", "two over one"});
  Json results = Json::array();
  results.push_back(backend_figures(b, false, header, table));
  if (!o.postgres.empty()) results.push_back(backend_figures(b, true, header, table));
  std::filesystem::remove_all(b.dir);
  out << "Booking into a store: " << o.scenario << ", " << b.orders.size() << " orders, medians of " << o.runs << " runs\n\n" << table.markdown();
  const Json report = {{"scenario", o.scenario}, {"orders", b.orders.size()}, {"runs", o.runs}, {"single_orders", o.orders}, {"results", results}};
  if (!o.json.empty()) write_file_atomically(o.json, report.dump(1) + "\n");
  return 0;
}

}  // namespace hp
