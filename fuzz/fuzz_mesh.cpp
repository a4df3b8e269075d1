// libFuzzer harness: the mesh readers (OFF, OBJ, PLY, STL, picked by the first byte) on
// arbitrary bytes either build a valid mesh or throw zipit::Error.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "zipit/mesh/error.hpp"
#include "zipit/mesh/mesh_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const ext[] = {".off", ".obj", ".ply", ".stl"};
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("zipit-fuzz-" + std::to_string(getpid()) + ext[data[0] % 4]);
  {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  try {
    const zipit::BuiltMesh m = zipit::read_mesh(file);
    if (m.mesh.number_of_faces() == 0 || !m.mesh.is_valid(false)) __builtin_trap();
  } catch (const zipit::Error&) {
  }
  std::error_code ec;
  std::filesystem::remove(file, ec);
  return 0;
}
