// The mrsc subcommands: each file registers one on the CLI11 app and sets `run` when chosen.
// Commands stay thin: parse options into a plain struct, call a library function, print.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace mrsc::cli {

using Runner = std::function<int()>;

void register_check(CLI::App& app, Runner& run);
void register_simulate(CLI::App& app, Runner& run);
void register_analyze(CLI::App& app, Runner& run);
void register_crosscheck(CLI::App& app, Runner& run);
void register_export(CLI::App& app, Runner& run);
void register_query(CLI::App& app, Runner& run);
void register_color(CLI::App& app, Runner& run);
void register_synth(CLI::App& app, Runner& run);
void register_construction(CLI::App& app, Runner& run);
void register_curves(CLI::App& app, Runner& run);
void register_merge(CLI::App& app, Runner& run);
void register_sweep(CLI::App& app, Runner& run);

}  // namespace mrsc::cli
