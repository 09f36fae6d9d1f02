#include "reproduce/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "reproduce/bitmap_font.h"
#include "util/error.h"

namespace grasptune {

namespace {

constexpr Rgb kText{235, 235, 235}, kHeader{255, 210, 80}, kGrid{70, 70, 70},
    kGroup{40, 120, 200}, kPanel{22, 22, 22};
constexpr int kLine = 1, kGroupLine = 3, kPad = 4;

GrayImage Scaled(const Dataset& d, size_t index, int scale) {
  GrayImage g(d.width * scale, d.height * scale);
  const uint8_t* src = d.image(index);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) g.at(x, y) = src[(y / scale) * d.width + x / scale];
  return g;
}

std::string Degrees(double v) { return fmt::format("{:g}", std::round(v * 10) / 10); }

}  // namespace

bool ContactSheetOptions::IsValid(std::string* error) const {
  auto fail = [&](std::string m) {
    if (error) *error = std::move(m);
    return false;
  };
  if (actions < 1 || actions > 100) return fail(fmt::format("actions {}: must be 1..100", actions));
  if (frames < 1 || frames > 100) return fail(fmt::format("frames {}: must be 1..100", frames));
  if (views < 0 || views > 100) return fail(fmt::format("views {}: must be 0..100", views));
  if (scale < 1 || scale > 8) return fail(fmt::format("scale {}: must be 1..8", scale));
  return true;
}

std::vector<int> EvenlySpaced(int n, int count) {
  std::vector<int> out;
  if (n <= 0) return out;
  count = std::min(count, n);
  for (int i = 0; i < count; ++i)
    out.push_back(count == 1 ? 0 : int(std::lround(double(i) * (n - 1) / (count - 1))));
  return out;
}

RgbImage MakeContactSheet(const Dataset& d, const ContactSheetOptions& options,
                          ContactSheetSummary* summary) {
  std::string why;
  if (!options.IsValid(&why)) Fail("preview: {}", why);
  if (d.size() == 0) Fail("preview: the data set has no frames");

  // Index every frame by (class, action, view, frame).
  std::map<std::tuple<int, int, float, float, int>, size_t> where;
  std::set<std::pair<float, float>> view_set;  // (azimuth, elevation)
  std::map<int, std::set<int>> actions_of;
  std::map<std::pair<int, int>, int> frames_of;  // (class, action) -> frame count
  for (size_t i = 0; i < d.size(); ++i) {
    const float az = d.view_azimuth_deg[i], el = d.view_elevation_deg[i];
    where.emplace(std::make_tuple(d.grasp_class[i], d.action[i], az, el, d.frame[i]), i);
    view_set.insert({az, el});
    actions_of[d.grasp_class[i]].insert(d.action[i]);
    int& nf = frames_of[{d.grasp_class[i], d.action[i]}];
    nf = std::max(nf, d.frame[i] + 1);
  }
  std::vector<std::pair<float, float>> all_views(view_set.begin(), view_set.end());
  std::vector<std::pair<float, float>> views;
  for (int v : EvenlySpaced(int(all_views.size()), options.views ? options.views : 1 << 20))
    views.push_back(all_views[v]);
  struct Row {
    int cls, action, frames;
  };
  std::vector<Row> rows;
  for (const auto& [cls, acts] : actions_of) {
    std::vector<int> ids(acts.begin(), acts.end());
    for (int k : EvenlySpaced(int(ids.size()), options.actions))
      rows.push_back({cls, ids[k], frames_of[{cls, ids[k]}]});
  }
  int max_frames = 0;
  for (const auto& r : rows) max_frames = std::max(max_frames, r.frames);
  const int columns_per_view = std::min(options.frames, max_frames);

  // Geometry.
  const int s = options.scale, cw = d.width * s, ch = d.height * s;
  std::string longest;
  for (const auto& r : rows) {
    std::string label = fmt::format("{} A{}", d.class_names[r.cls], r.action);
    if (label.size() > longest.size()) longest = label;
  }
  const int label_w = TextWidth(longest, 2) + 2 * kPad;
  const int header_h = 2 * (kGlyphHeight * 2 + kPad) + kPad;
  const int group_w = columns_per_view * (cw + kLine) - kLine;
  const int width = label_w + int(views.size()) * (group_w + kGroupLine) + kGroupLine;
  int height = header_h + kGroupLine;
  std::vector<int> row_y;
  for (size_t r = 0; r < rows.size(); ++r) {
    const bool new_class = r > 0 && rows[r].cls != rows[r - 1].cls;
    if (new_class) height += kGroupLine - kLine;
    row_y.push_back(height);
    height += ch + kLine;
  }
  height += kGroupLine - kLine;
  RgbImage sheet(width, height);
  FillRect(sheet, 0, 0, width, height, kGrid);
  FillRect(sheet, 0, 0, width, header_h, kPanel);
  FillRect(sheet, 0, 0, label_w, height, kPanel);

  int filled = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    const int gx = label_w + kGroupLine + int(v) * (group_w + kGroupLine);
    FillRect(sheet, gx - kGroupLine, 0, kGroupLine, height, kGroup);
    const std::string title = fmt::format("AZ {} EL {}", Degrees(views[v].first),
                                          Degrees(views[v].second));
    DrawText(sheet, gx + (group_w - TextWidth(title, 2)) / 2, kPad, title, kHeader, 2);
    // Column headers use the frame numbers of the longest action.
    const std::vector<int> header_frames = EvenlySpaced(max_frames, columns_per_view);
    for (int c = 0; c < columns_per_view; ++c) {
      const std::string f = fmt::format("F{}", header_frames[c]);
      DrawText(sheet, gx + c * (cw + kLine) + (cw - TextWidth(f, 2)) / 2,
               2 * kPad + 2 * kGlyphHeight, f, kText, 2);
    }
    for (size_t r = 0; r < rows.size(); ++r) {
      const std::vector<int> frames = EvenlySpaced(rows[r].frames, columns_per_view);
      for (size_t c = 0; c < frames.size(); ++c) {
        const int x = gx + int(c) * (cw + kLine), y = row_y[r];
        auto it = where.find({rows[r].cls, rows[r].action, views[v].first, views[v].second,
                              frames[c]});
        if (it == where.end()) {
          FillRect(sheet, x, y, cw, ch, kPanel);
          continue;
        }
        sheet.Paste(Scaled(d, it->second, s), x, y);
        ++filled;
      }
    }
  }
  FillRect(sheet, width - kGroupLine, 0, kGroupLine, height, kGroup);
  FillRect(sheet, 0, header_h, width, kGroupLine, kGroup);
  FillRect(sheet, 0, height - kGroupLine, width, kGroupLine, kGroup);
  for (size_t r = 0; r < rows.size(); ++r) {
    if (r > 0 && rows[r].cls != rows[r - 1].cls)
      FillRect(sheet, 0, row_y[r] - kGroupLine, width, kGroupLine, kGroup);
    const std::string label = fmt::format("{} A{}", d.class_names[rows[r].cls], rows[r].action);
    DrawText(sheet, kPad, row_y[r] + (ch - 2 * kGlyphHeight) / 2, label, kText, 2);
  }
  if (summary) {
    summary->rows = int(rows.size());
    summary->view_groups = int(views.size());
    summary->columns = columns_per_view;
    summary->cells_filled = filled;
  }
  return sheet;
}

}  // namespace grasptune
