#include "phong/sheet/contact_sheet.hpp"

#include <algorithm>

namespace phong {

SheetLayout layout_sheet(int cells, int frame_width, int frame_height, int label_lines, int columns,
                         int cell_width) {
  SheetLayout l;
  l.cells = std::max(cells, 1);
  l.columns = std::clamp(columns, 1, l.cells);
  l.rows = (l.cells + l.columns - 1) / l.columns;
  l.shrink = std::max(1, (frame_width + cell_width - 1) / std::max(cell_width, 1));
  l.cell_width = (frame_width + l.shrink - 1) / l.shrink;
  l.cell_height = (frame_height + l.shrink - 1) / l.shrink;
  l.label_lines = label_lines;
  // About 20 characters a cell line, never below a size that reads easily.
  l.font_pixels = std::clamp(l.cell_width / 20, 12, 20);
  l.line_height = l.font_pixels + (l.font_pixels + 2) / 3;
  l.gap = std::max(8, l.font_pixels / 2);
  l.width = l.gap + l.columns * (l.cell_width + l.gap);
  l.height = l.gap + l.rows * (l.cell_height + l.gap / 2 + l.label_lines * l.line_height + l.gap);
  return l;
}

Image shrink_image(const Image& frame, int factor) {
  if (factor <= 1) return frame;
  Image out((frame.width + factor - 1) / factor, (frame.height + factor - 1) / factor);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      Color sum{};
      int count = 0;
      for (int sy = y * factor; sy < std::min(frame.height, (y + 1) * factor); ++sy)
        for (int sx = x * factor; sx < std::min(frame.width, (x + 1) * factor); ++sx) {
          sum = sum + frame.at(sx, sy);
          ++count;
        }
      out.at(x, y) = sum / float(count);
    }
  return out;
}

Result<ContactSheet> ContactSheet::create(const SheetLayout& layout, const SheetOptions& options) {
  auto font = LabelFont::open(options.font, layout.font_pixels);
  if (!font) return font.error();
  return ContactSheet(layout, std::move(font).value(), options);
}

ContactSheet::ContactSheet(SheetLayout layout, LabelFont font, const SheetOptions& options)
    : layout_(layout),
      font_(std::move(font)),
      text_(options.text),
      image_(layout.width, layout.height, options.background) {}

void ContactSheet::place(int index, const Image& frame, const std::vector<std::string>& labels) {
  Image cell = shrink_image(frame, layout_.shrink);
  int x0 = layout_.cell_x(index), y0 = layout_.cell_y(index);
  for (int y = 0; y < std::min(cell.height, layout_.cell_height); ++y)
    for (int x = 0; x < std::min(cell.width, layout_.cell_width); ++x)
      image_.at(x0 + x, y0 + y) = cell.at(x, y);
  // Baselines leave room for descenders under each line.
  int baseline = y0 + layout_.cell_height + layout_.gap / 2 + layout_.font_pixels;
  for (std::size_t i = 0; i < labels.size() && int(i) < layout_.label_lines; ++i) {
    font_.draw(image_, x0, baseline, font_.fit(labels[i], layout_.cell_width), text_);
    baseline += layout_.line_height;
  }
}

}  // namespace phong
