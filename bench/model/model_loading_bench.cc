// LoadUrdfModelFromString on generated serial chains of N revolute links (N = 1,000 ... 10,000),
// to show that loading grows linearly (or n log n) with N. Results: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/model/urdf_loader.h"

namespace {

std::string Chain(int links) {
  std::string xml = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i < links; ++i) {
    const std::string n = std::to_string(i), p = std::to_string(i - 1);
    xml += "<link name=\"l" + n +
           "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" "
           "iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial></link>\n"
           "<joint name=\"j" +
           n + "\" type=\"revolute\"><parent link=\"l" + p + "\"/><child link=\"l" + n +
           "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/>"
           "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  return xml + "</robot>\n";
}

void BM_LoadChain(benchmark::State& state) {
  const std::string xml = Chain(static_cast<int>(state.range(0)));
  wbp::UrdfLoadOptions options;
  options.floating_base = false;
  for (auto _ : state) {
    std::vector<std::string> warnings;
    wbp::Model model = wbp::LoadUrdfModelFromString(xml, "chain.urdf", "", options, &warnings);
    benchmark::DoNotOptimize(model.nq);
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_LoadChain)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(5000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

}  // namespace

BENCHMARK_MAIN();
