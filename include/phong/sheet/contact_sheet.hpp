// Contact sheets: rendered frames in a grid, each cell with lines of text under it, drawn in a
// real font (DejaVu Sans through FreeType). Cells are frames shrunk by a whole factor (box
// filter); cell i sits in row i / columns, column i % columns.
#pragma once

#include "phong/image/image.hpp"
#include "phong/result.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

// DejaVuSans.ttf from Debian's fonts-dejavu-core, as CMake found it when phong was built.
std::filesystem::path default_label_font();

// A font at one pixel size. Move-only: it owns its FreeType library and face.
class LabelFont {
 public:
  static Result<LabelFont> open(const std::filesystem::path& file, int pixel_height);
  LabelFont(LabelFont&&) noexcept;
  LabelFont& operator=(LabelFont&&) noexcept;
  ~LabelFont();

  int pixel_height() const;
  int text_width(std::string_view utf8) const;
  // Draws text with its baseline at y, starting at x, blended over what is there; pixels
  // outside the image are skipped.
  void draw(Image& image, int x, int baseline_y, std::string_view utf8, Color color) const;
  // text, or "..." and its end if it is wider than max_width (the end holds the value).
  std::string fit(std::string_view utf8, int max_width) const;

 private:
  struct Face;
  explicit LabelFont(std::unique_ptr<Face> face);
  std::unique_ptr<Face> face_;
};

struct SheetOptions {
  int columns = 0;       // 0: as many as the last varied value has (or about square)
  int cell_width = 320;  // frames wider than this are shrunk by the smallest whole factor
  std::filesystem::path font = default_label_font();
  Color background{0.12f, 0.12f, 0.13f};
  Color text{0.92f, 0.92f, 0.92f};
};

struct SheetLayout {
  int cells = 0, columns = 1, rows = 1;
  int shrink = 1;  // frame pixels per cell pixel, each way
  int cell_width = 0, cell_height = 0;
  int label_lines = 0, font_pixels = 0, line_height = 0;
  int gap = 0;                // between cells and around the sheet
  int width = 0, height = 0;  // the whole sheet

  int cell_x(int index) const { return gap + (index % columns) * (cell_width + gap); }
  int cell_y(int index) const {
    return gap + (index / columns) * (cell_height + label_lines * line_height + gap + gap / 2);
  }
};

SheetLayout layout_sheet(int cells, int frame_width, int frame_height, int label_lines, int columns,
                         int cell_width);

// Shrinks by a whole factor, each cell pixel the mean of the frame pixels it covers.
Image shrink_image(const Image& frame, int factor);

class ContactSheet {
 public:
  static Result<ContactSheet> create(const SheetLayout& layout, const SheetOptions& options);
  // frame must have the size the layout was made for; labels holds up to label_lines lines.
  void place(int index, const Image& frame, const std::vector<std::string>& labels);
  const Image& image() const { return image_; }
  const SheetLayout& layout() const { return layout_; }

 private:
  ContactSheet(SheetLayout layout, LabelFont font, const SheetOptions& options);
  SheetLayout layout_;
  LabelFont font_;
  Color text_;
  Image image_;
};

}  // namespace phong
