// libFuzzer harness: zipit's command-line option parsing (CLI11 plus zipit's own --bed,
// --simplify and list parsing) on arbitrary argument vectors, then the library's range checks
// on `make`'s values (detail::check_option_ranges, as PipelineOptions::validate() runs them):
// a parse error, zipit::Error or OptionError, never a crash, and every accepted value finite.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <cmath>
#include <cstdlib>

#include "../src/cli/make_options.hpp"
#include "../src/cli/options.hpp"
#include "zipit/mesh/error.hpp"
#include "zipit/pipeline/detail/option_ranges.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Arguments are separated by NUL bytes.
  std::vector<std::string> args{"zipit"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current += char(data[i]);
    }
  }
  args.push_back(current);
  if (args.size() > 64) return 0;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  zipit::cli::Options options;
  CLI::App app{"zipit"};
  zipit::cli::add_options(app, options);
  try {
    app.parse(int(argv.size()), argv.data());
    if (*options.make_cmd) {
      const zipit::PipelineOptions o = zipit::cli::pipeline_options(options.make_args);
      zipit::detail::check_option_ranges(o);
      // What passed the checks is what the stages may rely on.
      bool finite = std::isfinite(o.size_mm) && std::isfinite(o.width_mm) && std::isfinite(o.unfold.bed_width) &&
                    std::isfinite(o.unfold.bed_height) && std::isfinite(o.plan.seam_allowance);
      for (double w : o.spiral.windings) finite = finite && std::isfinite(w);
      if (!finite) std::abort();
    }
  } catch (const CLI::Error&) {
  } catch (const zipit::Error&) {
  }
  return 0;
}
