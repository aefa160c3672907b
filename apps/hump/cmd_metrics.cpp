// `hump metrics FILE.csv`: the human-likeness measures of a hand path, as JSON on stdout.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "hump/io/csv.hpp"
#include "hump/io/input_error.hpp"
#include "hump/metrics/measures.hpp"

namespace hump::cli {
namespace {

struct MetricsArgs {
  std::string file;
  MeasureOptions options;
};

int run_metrics(const MetricsArgs& args) {
  const HandPath path =
      args.file == "-" ? read_hand_path_csv(std::cin, "<stdin>") : read_hand_path_csv(args.file);
  const Measures m = measure(path, args.options);
  // Undefined measures are NaN in the library and null in JSON. Keys in a fixed order.
  const nlohmann::ordered_json out = {
      {"file", args.file},
      {"samples", path.size()},
      {"njs", m.njs},
      {"njs_chord", m.njs_chord},
      {"nmu", m.nmu},
      {"nmu_threshold", args.options.nmu_threshold},
      {"ldlj", m.ldlj},
      {"sparc", m.sparc},
      {"duration", m.duration},
      {"path_length", m.path_length},
      {"chord_length", m.chord_length},
      {"peak_speed", m.peak_speed},
      {"peak_speed_time", m.peak_speed_time},
  };
  std::cout << out.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

Command add_metrics_command(CLI::App& root) {
  auto args = std::make_shared<MetricsArgs>();
  CLI::App* sub =
      root.add_subcommand("metrics", "Print the smoothness measures of a hand path (CSV) as JSON");
  sub->footer(
      "FILE has the header t,x,y,z (s, m) and one sample per line. Output keys: njs (L = path "
      "length), njs_chord (L = start-goal distance), nmu, ldlj, sparc, duration (s), "
      "path_length (m), peak_speed (m/s), peak_speed_time (s); null where undefined. "
      "See docs/metrics.md.");
  sub->add_option("file", args->file, "hand path CSV file, '-' for standard input")->required();
  sub->add_option("--nmu-threshold", args->options.nmu_threshold,
                  "NMU rise threshold as a fraction of the peak speed")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  return {sub, [args] { return run_metrics(*args); }};
}

}  // namespace hump::cli
