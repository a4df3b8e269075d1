#pragma once
// One status line on a terminal, rewritten in place. Each update goes back to the line's start
// and clears it (ESC [K) before the new text, so a shorter text leaves nothing of a longer one
// behind (it showed "energy 8.9559804" for 8.955980 when the energy lost a digit).
#include <cstdio>
#include <string>

namespace zipit::cli {

/// What to write to replace the terminal's current line by `text`.
inline std::string progress_update(const std::string& text) { return "\r\x1b[K" + text; }

/// Writes `text` over the current line of `out` (stderr when it is a terminal).
inline void show_progress_line(std::FILE* out, const std::string& text) {
  const std::string update = progress_update(text);
  std::fputs(update.c_str(), out);
  std::fflush(out);
}

} // namespace zipit::cli
