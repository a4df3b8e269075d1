#pragma once
// Reading a PDF back with poppler's command-line tools (Debian poppler-utils): page count and
// sizes from pdfinfo, a page's pixels from pdftoppm.
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace zipit::test::pdf {

/// Whether pdfinfo and pdftoppm can be run.
inline bool poppler_available() {
  return std::system("pdfinfo -v > /dev/null 2>&1") == 0 && std::system("pdftoppm -v > /dev/null 2>&1") == 0;
}

struct PageSize {
  double width_pt = 0, height_pt = 0;
};

struct Info {
  bool ok = false;
  int pages = 0;
  std::vector<PageSize> sizes; ///< per page
  std::string text;            ///< pdfinfo's output, for messages
};

/// pdfinfo's page count and every page's size in points.
inline Info read_info(const std::filesystem::path& pdf, const ScratchDir& work) {
  Info info;
  const auto out = work / "pdfinfo.txt";
  const std::string q = "'" + pdf.string() + "'";
  if (std::system(("pdfinfo " + q + " > '" + out.string() + "' 2>&1").c_str()) != 0) {
    info.text = read_text(out);
    return info;
  }
  const std::string all = read_text(out);
  std::smatch m;
  if (!std::regex_search(all, m, std::regex(R"(Pages:\s+(\d+))"))) return info;
  info.pages = std::stoi(m[1]);
  std::system(("pdfinfo -f 1 -l " + std::to_string(info.pages) + " " + q + " > '" + out.string() + "' 2>&1").c_str());
  info.text = read_text(out);
  const std::regex size(R"(Page\s+(\d+) size:\s+([0-9.]+) x ([0-9.]+) pts)");
  for (auto it = std::sregex_iterator(info.text.begin(), info.text.end(), size); it != std::sregex_iterator(); ++it) {
    info.sizes.push_back({std::stod((*it)[2]), std::stod((*it)[3])});
  }
  info.ok = int(info.sizes.size()) == info.pages;
  return info;
}

struct Gray {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
  /// Pixels darker than `below` (255 is white).
  std::size_t dark(int below = 200) const {
    std::size_t n = 0;
    for (unsigned char p : pixels) n += p < below;
    return n;
  }
};

/// Page `page` (from 1) rendered in gray at `dpi`; empty when pdftoppm fails.
inline Gray render(const std::filesystem::path& pdf, int page, int dpi, const ScratchDir& work) {
  Gray g;
  const auto prefix = work / ("page" + std::to_string(page));
  const std::string command = "pdftoppm -gray -singlefile -r " + std::to_string(dpi) + " -f " + std::to_string(page) +
                              " -l " + std::to_string(page) + " '" + pdf.string() + "' '" + prefix.string() + "' 2>/dev/null";
  if (std::system(command.c_str()) != 0) return g;
  std::ifstream in(prefix.string() + ".pgm", std::ios::binary);
  std::string magic;
  int maxval = 0;
  in >> magic >> g.width >> g.height >> maxval;
  in.get();
  if (magic != "P5" || maxval != 255 || g.width <= 0 || g.height <= 0) return Gray{};
  g.pixels.resize(std::size_t(g.width) * std::size_t(g.height));
  in.read(reinterpret_cast<char*>(g.pixels.data()), std::streamsize(g.pixels.size()));
  if (!in) return Gray{};
  return g;
}

/// Points from millimetres.
inline double pt(double mm) { return mm * 72 / 25.4; }

} // namespace zipit::test::pdf
