// Speed of the JSON writer (docs/benchmarks.md records the figures): a dense matrix written as
// the CLI's --json output writes the references' matrices, in bytes per second.
#include <sstream>

#include <benchmark/benchmark.h>

#include "natgrad/io/json_writer.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad {
namespace {

void BM_JsonMatrix(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  RandomEngine engine = RandomStream(5, 0);
  const Eigen::MatrixXd M = StandardNormalVector(n * n, engine).reshaped(n, n);
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream out;
    JsonWriter(out).BeginObject().Key("M").Value(M).EndObject();
    bytes = out.str().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_JsonMatrix)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace natgrad
