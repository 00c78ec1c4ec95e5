#ifndef PLATEBIF_TESTS_CLI_SVG_GEOMETRY_H_
#define PLATEBIF_TESTS_CLI_SVG_GEOMETRY_H_

// What a picture test reads from a gnuplot SVG: texts with their boxes, the
// plot's border, the plotted curves' segments, the key's entries, colours.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace testing_svg {

// The first group of every match of `pattern` in `text`.
inline std::vector<std::string> SvgMatches(const std::string& text, const std::string& pattern) {
  std::vector<std::string> found;
  const std::regex expression(pattern);
  for (std::sregex_iterator it(text.begin(), text.end(), expression), end; it != end; ++it) found.push_back((*it)[1]);
  return found;
}

struct SvgBox {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;  // x0 <= x1, y0 <= y1 (SVG y grows downwards)
  bool Contains(double x, double y, double slack = 0.0) const {
    return x0 - slack <= x && x <= x1 + slack && y0 - slack <= y && y <= y1 + slack;
  }
};

struct SvgText {
  std::string text;
  SvgBox box;
};

inline int CodePoints(const std::string& text) {
  int count = 0;
  for (const char c : text) count += (static_cast<unsigned char>(c) & 0xc0) != 0x80 ? 1 : 0;
  return count;
}

// Every text of the picture with a box that holds it: DejaVu Sans at 12 px is
// at most ~0.65 em per character on average (digits and lower case ~0.55-0.63
// em) and spans 0.8 em above to 0.25 em below its baseline; the box is widened
// to those bounds, so a text that clears the curves with it clears them.
inline std::vector<SvgText> Texts(const std::string& svg) {
  std::vector<SvgText> texts;
  const std::regex text(
      "<g transform=\"translate\\(([-0-9.]+),([-0-9.]+)\\)( rotate\\(([-0-9.]+)\\))?\"[^>]*text-anchor=\"(start|middle|"
      "end)\">\\s*<text>([\\s\\S]*?)</text>");
  for (std::sregex_iterator it(svg.begin(), svg.end(), text), end; it != end; ++it) {
    SvgText entry;
    entry.text = std::regex_replace(std::string((*it)[6]), std::regex("<[^>]*>"), "");
    if (entry.text.empty()) continue;  // a label of a point alone (a marker) draws no text
    const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
    const double width = 0.65 * 12.0 * CodePoints(entry.text), above = 0.8 * 12.0, below = 0.25 * 12.0;
    const std::string anchor = (*it)[5];
    const double start = anchor == "start" ? 0.0 : anchor == "middle" ? -width / 2.0 : -width;
    if ((*it)[4].matched && std::stod((*it)[4]) == 270.0) {  // reads upwards: along -y
      entry.box = {x - above, y - start - width, x + below, y - start};
    } else {
      entry.box = {x + start, y - above, x + start + width, y + below};
    }
    texts.push_back(entry);
  }
  return texts;
}

// The plot's border: the largest closed rectangle drawn in black.
inline SvgBox PlotArea(const std::string& svg) {
  SvgBox area;
  double largest = 0.0;
  const std::regex rectangle(
      "d='M([-0-9.]+),([-0-9.]+) L([-0-9.]+),([-0-9.]+) L([-0-9.]+),([-0-9.]+) L([-0-9.]+),([-0-9.]+) "
      "L[-0-9.]+,[-0-9.]+ Z");
  for (std::sregex_iterator it(svg.begin(), svg.end(), rectangle), end; it != end; ++it) {
    std::vector<double> xs, ys;
    for (int i = 0; i < 4; ++i) {
      xs.push_back(std::stod((*it)[1 + 2 * i]));
      ys.push_back(std::stod((*it)[2 + 2 * i]));
    }
    const SvgBox box{*std::min_element(xs.begin(), xs.end()), *std::min_element(ys.begin(), ys.end()),
                     *std::max_element(xs.begin(), xs.end()), *std::max_element(ys.begin(), ys.end())};
    const double size = (box.x1 - box.x0) * (box.y1 - box.y0);
    if (size > largest) {
      largest = size;
      area = box;
    }
  }
  return area;
}

using SvgSegment = std::pair<std::pair<double, double>, std::pair<double, double>>;

// The segments of every plotted curve (paths of the gnuplot_plot_N groups)
// inside the plot area: the data, not the key's samples (in the key, outside).
inline std::vector<SvgSegment> CurveSegments(const std::string& svg) {
  const SvgBox area = PlotArea(svg);
  std::vector<SvgSegment> segments;
  const std::string marker = "<g id=\"gnuplot_plot_";
  const std::regex command("([ML])([-0-9.]+),([-0-9.]+)");
  for (std::size_t at = svg.find(marker); at != std::string::npos;) {
    const std::size_t next = svg.find(marker, at + 1);
    const std::string group = svg.substr(at, next == std::string::npos ? std::string::npos : next - at);
    at = next;
    for (const std::string& d : SvgMatches(group, "<path stroke='rgb\\([^']*\\)'[^>]*?d='([^']*)'")) {
      bool have = false;
      std::pair<double, double> last;
      for (std::sregex_iterator it(d.begin(), d.end(), command), end; it != end; ++it) {
        const std::pair<double, double> point(std::stod((*it)[2]), std::stod((*it)[3]));
        if ((*it)[1] == "L" && have && area.Contains(last.first, last.second, 0.5) &&
            area.Contains(point.first, point.second, 0.5)) {
          segments.emplace_back(last, point);
        }
        last = point;
        have = true;
      }
    }
  }
  return segments;
}

// Whether a segment meets a box (Liang-Barsky clipping).
inline bool Meets(const SvgSegment& segment, const SvgBox& box) {
  const double x = segment.first.first, y = segment.first.second;
  const double dx = segment.second.first - x, dy = segment.second.second - y;
  double low = 0.0, high = 1.0;
  const double p[] = {-dx, dx, -dy, dy}, q[] = {x - box.x0, box.x1 - x, y - box.y0, box.y1 - y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) low = std::max(low, t);
    if (p[i] > 0.0) high = std::min(high, t);
  }
  return low <= high;
}

// WCAG 2.1 contrast ratio of an SVG "rgb(r, g, b)" against white.
inline double ContrastOnWhite(const std::string& rgb) {
  const std::vector<std::string> parts = SvgMatches(rgb, "([0-9]+)");
  EXPECT_EQ(parts.size(), 3u) << rgb;
  if (parts.size() != 3) return 0.0;
  double channel[3];
  for (int i = 0; i < 3; ++i) {
    const double c = std::stod(parts[i]) / 255.0;
    channel[i] = c <= 0.03928 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  const double luminance = 0.2126 * channel[0] + 0.7152 * channel[1] + 0.0722 * channel[2];
  return 1.05 / (luminance + 0.05);
}

// The key entries of a picture: the titles of its plot groups (untitled
// groups are named gnuplot_plot_N).
inline std::vector<std::string> KeyEntries(const std::string& svg) {
  std::vector<std::string> entries;
  for (const std::string& title : SvgMatches(svg, "<g id=\"gnuplot_plot_[0-9]+\" ><title>([^<]*)</title>")) {
    if (title.rfind("gnuplot_plot_", 0) != 0) entries.push_back(title);
  }
  return entries;
}

// No text of the picture covers a plotted curve.
inline void ExpectNoTextOnCurves(const std::filesystem::path& picture) {
  const std::string svg = testing_cli::ReadFile(picture);
  const std::vector<SvgSegment> segments = CurveSegments(svg);
  ASSERT_GT(segments.size(), 10u) << picture << ": the curves were not found";
  for (const SvgText& text : Texts(svg)) {
    for (const SvgSegment& segment : segments) {
      if (!Meets(segment, text.box)) continue;
      ADD_FAILURE() << picture.filename() << ": the text '" << text.text << "' covers the curve segment ("
                    << segment.first.first << ", " << segment.first.second << ") - (" << segment.second.first << ", "
                    << segment.second.second << ")";
      break;
    }
  }
}

}  // namespace testing_svg
}  // namespace platebif

#endif  // PLATEBIF_TESTS_CLI_SVG_GEOMETRY_H_
