// libFuzzer harness: the labels reader must either return labels that pass check_labels or
// throw zipit::Error - never crash, hang or throw anything else.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "zipit/mesh/error.hpp"
#include "zipit/decompose/labels.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  // The first byte picks the face count the file must match.
  const std::size_t faces = data[0] % 64;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  try {
    const zipit::FaceLabels labels = zipit::parse_labels(in, faces, "fuzz.labels");
    zipit::check_labels(labels, faces); // what the reader returns must be valid
    if (labels.size() != faces) __builtin_trap();
  } catch (const zipit::Error&) {
  }
  return 0;
}
