#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include <cxxopts.hpp>

#include "fracopt/dem/bench.hpp"
#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"

#include "bench_fidelity.hpp"
#include "command_args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

namespace {

std::string bench_json(const dem::BenchResult& r) {
  std::string s = "{\"code\":\"fracopt\",\"scenario\":\"" + r.scenario +
                  "\",\"particles\":" + std::to_string(r.particles) +
                  ",\"threads\":" + std::to_string(r.threads) + ",\"segments\":[";
  char buf[512];
  for (std::size_t k = 0; k < r.segments.size(); ++k) {
    const auto& g = r.segments[k];
    std::snprintf(buf, sizeof buf,
                  "%s{\"name\":\"%s\",\"steps\":%llu,\"seconds\":%.4f,\"contacts\":%zu,"
                  "\"particles_at_end\":%zu,\"particle_steps_per_s_per_core\":%.4g}",
                  k ? "," : "", g.name.c_str(), static_cast<unsigned long long>(g.steps), g.seconds,
                  g.contacts, g.particles_at_end, g.particle_steps_per_s_per_core);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "],\"dt\":%.4g,\"max_overlap_ratio\":%.4g}", r.dt,
                r.max_overlap_ratio);
  return s + buf;
}

}  // namespace

int cmd_bench(int argc, char** argv) {
  cxxopts::Options opts(argv[0], "Benchmark an engine and print one JSON line.");
  // clang-format off
  opts.add_options()
    ("engine", "dem | fidelity", cxxopts::value<std::string>())
    ("scenario", "upper | dense", cxxopts::value<std::string>()->default_value("upper"))
    ("particles", "number of particles", cxxopts::value<int>()->default_value("20000"))
    ("threads", "OpenMP threads", cxxopts::value<int>()->default_value("1"))
    ("seed", "dem: fill seed", cxxopts::value<int>()->default_value("1"))
    ("seeds", "fidelity: seeds to run every variant with, comma-separated (default: the design's)",
     cxxopts::value<std::vector<int>>())
    ("dt", "time step [s]", cxxopts::value<double>()->default_value("3e-6"))
    ("design", "fidelity: the calibration scene (design file)", cxxopts::value<std::string>())
    ("out", "fidelity: folder for fidelity.csv and fidelity.png",
     cxxopts::value<std::string>()->default_value("reports/fidelity"))
    ("only", "fidelity: run only these variants (and the baseline), comma-separated",
     cxxopts::value<std::vector<std::string>>())
    ("baseline", "fidelity: the variant every row is measured against; another than reference "
     "only where reference cannot be afforded (the rows' baseline column names it)",
     cxxopts::value<std::string>()->default_value("reference"))
    ("redraw", "fidelity: only redraw fidelity.png from the --out folder's fidelity.csv")
    ("append", "fidelity: keep the --out folder's fidelity.csv and add to it; what it already "
     "holds for this design, seed and knobs (the reference included) is not run again")
    ("h,help", "show this help");
  // clang-format on
  const auto parsed = parse_command(opts, argc, argv, "engine", "ENGINE");
  if (!parsed) return kOk;
  const auto& args = *parsed;
  if (!args.count("engine"))
    throw InputError("fracopt bench: an engine is required (dem | fidelity)");
  const std::string engine = args["engine"].as<std::string>();
  if (engine == "fidelity") {
    if (args.count("redraw")) {
      // Without a design, the folder's name titles the chart.
      const std::filesystem::path out =
          std::filesystem::absolute(args["out"].as<std::string>()).lexically_normal();
      const std::string scene =
          args.count("design") ? design::load_design_file(args["design"].as<std::string>()).name
          : out.has_filename() ? out.filename().string()
                               : out.parent_path().filename().string();
      return redraw_fidelity_chart(args["out"].as<std::string>(), scene);
    }
    if (!args.count("design")) throw InputError("fracopt bench fidelity: --design is required");
    const int t = args["threads"].as<int>();
    if (t < 0) throw InputError("fracopt bench: --threads must be >= 0, got " + std::to_string(t));
    const std::vector<std::string> only = args.count("only")
                                              ? args["only"].as<std::vector<std::string>>()
                                              : std::vector<std::string>{};
    std::vector<std::uint64_t> seeds;
    if (args.count("seeds")) {
      for (const int s : args["seeds"].as<std::vector<int>>()) {
        if (s < 0)
          throw InputError("fracopt bench fidelity: --seeds must be >= 0, got " +
                           std::to_string(s));
        if (std::find(seeds.begin(), seeds.end(), static_cast<std::uint64_t>(s)) != seeds.end())
          throw InputError("fracopt bench fidelity: --seeds lists " + std::to_string(s) + " twice");
        seeds.push_back(static_cast<std::uint64_t>(s));
      }
    }
    return bench_fidelity(args["design"].as<std::string>(), args["out"].as<std::string>(), t, only,
                          seeds, args.count("append") > 0, args["baseline"].as<std::string>());
  }
  if (engine != "dem")
    throw InputError("fracopt bench: engine must be dem or fidelity, got " + engine);
  const std::string sc = args["scenario"].as<std::string>();
  if (sc != "upper" && sc != "dense")
    throw InputError("fracopt bench: --scenario must be upper or dense, got " + sc);
  const int n = args["particles"].as<int>();
  const int t = args["threads"].as<int>();
  const double dt = args["dt"].as<double>();
  if (n <= 0) throw InputError("fracopt bench: --particles must be > 0, got " + std::to_string(n));
  if (t <= 0) throw InputError("fracopt bench: --threads must be > 0, got " + std::to_string(t));
  if (!(dt > 0)) throw InputError("fracopt bench: --dt must be > 0");
  const auto r = dem::run_bench(sc, static_cast<std::size_t>(n), t,
                                static_cast<std::uint64_t>(args["seed"].as<int>()), dt);
  std::cout << bench_json(r) << '\n';
  return kOk;
}

}  // namespace fracopt::cli
