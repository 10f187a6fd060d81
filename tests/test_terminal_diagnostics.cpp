#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "terminal_diagnostics.h"

namespace {

// What the body writes to stderr (fd 2 pointed at a file meanwhile, so it is not a terminal).
template <class F>
std::string stderr_of(F body) {
  std::fflush(stderr);
  char name[] = "/tmp/hangarplan-stderr-XXXXXX";
  const int file = mkstemp(name);
  REQUIRE(file >= 0);
  const int saved = dup(2);
  dup2(file, 2);
  body();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  close(file);
  std::ifstream in(name);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(name);
  return text.str();
}

}  // namespace

TEST_CASE("a log gets a progress line once a run has gone on for the interval, and none before", "[cli]") {
  using namespace std::chrono_literals;
  CHECK(stderr_of([] {
          hp::TerminalDiagnostics short_run(1h);
          short_run.progress("fleet pass", 0.5);
        }).empty());
  CHECK(stderr_of([] {
          hp::TerminalDiagnostics long_run(0s);
          long_run.progress("fleet pass", 0.25);
          long_run.progress("fleet pass", 0.5);
        }) == "progress: fleet pass 25%\nprogress: fleet pass 50%\n");
}
