// pneuma-selftest: see spec.cpp.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "catalog.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "io/stage_cli.h"

namespace {

void meet_peer(const std::vector<std::string>& markers) {
  if (markers.empty()) return;
  if (markers.size() != 2) throw pneuma::UsageError("parameter 'rendezvous' needs exactly two paths");
  std::ofstream(markers[0]) << "here\n";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!std::filesystem::exists(markers[1])) {
    if (std::chrono::steady_clock::now() > deadline)
      throw pneuma::Error("rendezvous: peer marker " + markers[1] + " did not appear within 20 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void run(pneuma::StageContext& ctx) {
  const auto& p = ctx.params();
  meet_peer(p["rendezvous"].get<std::vector<std::string>>());
  if (const int ms = p["sleep_ms"].get<int>(); ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(ms));
  {
    std::ofstream out(ctx.output("result"), std::ios::binary);
    out << p["message"].get<std::string>();
    for (const auto& in : ctx.inputs("source")) out << pneuma::read_file(in);
  }
  if (p["crash"].get<bool>()) ::kill(::getpid(), SIGKILL);
  if (p["fail"].get<bool>()) throw pneuma::Error("failing as asked (parameter 'fail')");
}

}  // namespace

int main(int argc, char** argv) { return pneuma::run_stage(pneuma::selftest_stage_spec(), argc, argv, run); }
