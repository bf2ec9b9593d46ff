#pragma once
// Line plots of time courses (the paper's Figure 5: morph weights over time), drawn with
// cairo into PNG or SVG by the file's extension. Panels are stacked top to bottom and
// share the x axis range.

#include <filesystem>
#include <string>
#include <vector>

namespace facestudy::report {

struct Series {
  std::string label;
  std::vector<double> x, y;  // same length
};

struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
};

// Writes the panels (width x height pixels / points) to `path` (.png or .svg),
// atomically. Throws InputError for another extension or an unwritable path.
void WriteLinePanels(const std::vector<Panel>& panels, const std::filesystem::path& path,
                     int width = 1000, int height = 700);

}  // namespace facestudy::report
