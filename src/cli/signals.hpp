#pragma once
// SIGINT/SIGTERM: the first one asks the running scene to stop cleanly (app::request_interrupt;
// it unwinds, removes its staging folder and exits 130); a second one quits at once with 130,
// for a computation that has no point where it checks (its staging folders, if any, are removed
// at the next run of that scene).
namespace quench::cli {

void install_interrupt_handlers();

}  // namespace quench::cli
