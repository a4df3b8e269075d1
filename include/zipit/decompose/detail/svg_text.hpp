#pragma once
// Small text helpers shared by zipit's SVG writers: deterministic numbers, colours, escaping.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "zipit/decompose/segmentation_view.hpp"

namespace zipit::detail {

/// Fixed 2 decimals, locale-independent, and never "-0.00": output bytes depend only on the input.
inline std::string num(double v) {
  double r = std::round(v * 100) / 100;
  if (r == 0) r = 0;
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, r, std::chars_format::fixed, 2);
  return std::string(buf, res.ptr);
}

/// "#rrggbb".
inline std::string hex(const Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

/// Each channel times `factor`, clamped.
inline Rgb scaled(const Rgb& c, double factor) {
  auto s = [&](unsigned char v) {
    return static_cast<unsigned char>(std::clamp(std::lround(v * factor), 0L, 255L));
  };
  return {s(c.r), s(c.g), s(c.b)};
}

/// Text safe inside SVG elements and attribute values.
inline std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    default: out += c;
    }
  }
  return out;
}

/// Rough width of sans-serif text, enough to size boxes and legend rows.
inline double text_width(const std::string& text, double font_px) { return 0.6 * font_px * double(text.size()); }

} // namespace zipit::detail
