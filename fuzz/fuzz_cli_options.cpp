// libFuzzer harness: zipit's command-line option parsing (CLI11 plus zipit's own --bed and
// list parsing) on arbitrary argument vectors: a parse error or zipit::Error, never a crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "../src/cli/options.hpp"
#include "zipit/mesh/error.hpp"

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
    if (*options.make_cmd) zipit::cli::parse_bed(options.make_args.bed);
  } catch (const CLI::Error&) {
  } catch (const zipit::Error&) {
  }
  return 0;
}
