// hangarplan: plans drone routes through a network of charging hangars.
// Exit codes: 0 planned, 1 infeasible (some mission cannot be planned), 2 bad input or usage,
// 3 internal error.

#include <cstdio>
#include <iostream>

#include <CLI/CLI.hpp>

#include "input_error.h"
#include "plan_command.h"

int main(int argc, char** argv) {
  CLI::App app{"hangarplan: spatiotemporal route planning for drone hangar networks"};
  app.require_subcommand(1);
  hp::PlanCommandOptions plan_options;
  CLI::App* plan = app.add_subcommand("plan", "Plan every mission of a scenario");
  plan->add_option("scenario", plan_options.scenario, "scenario.json")->required();
  plan->add_option("-o,--output", plan_options.output, "write plan.json here");
  plan->add_option("--seed", plan_options.seed, "random seed (overrides the scenario's)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*plan) return hp::run_plan_command(plan_options, std::cout, std::cerr);
  } catch (const hp::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
  return 2;
}
