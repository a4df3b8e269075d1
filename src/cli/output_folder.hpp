#pragma once
// Every subcommand that writes a file creates the folder it goes into, as `make --out` does, or
// refuses with one line naming the folder and the option (a file in the way, no permission).
#include <filesystem>
#include <string>
#include <system_error>

#include "zipit/mesh/error.hpp"

namespace zipit::cli {

/// Creates the folder that will hold `file` (and its missing parents). Throws zipit::Error
/// naming `option` when it cannot.
inline void create_folder_for(const std::filesystem::path& file, const std::string& option) {
  const std::filesystem::path folder = file.parent_path();
  if (folder.empty()) return;
  std::error_code ec;
  if (std::filesystem::is_directory(folder, ec)) return;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder)) {
    throw Error(option + ": cannot create the folder '" + folder.string() + "' (" +
                (ec ? ec.message() : std::string("a file is in the way")) + "); choose another " + option);
  }
}

} // namespace zipit::cli
