#include "phong/sheet/contact_sheet.hpp"

#include <gtest/gtest.h>

namespace phong {
namespace {

int ink_in(const Image& image, int x0, int y0, int x1, int y1, Color background) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (image.at(x, y).r != background.r) ++n;
  return n;
}

TEST(LayoutSheet, PutsCellsInRowsOfTheColumnCount) {
  SheetLayout l = layout_sheet(7, 640, 480, 2, 3, 320);
  EXPECT_EQ(l.rows, 3);
  EXPECT_EQ(l.shrink, 2);
  EXPECT_EQ(l.cell_width, 320);
  EXPECT_EQ(l.cell_height, 240);
  EXPECT_EQ(l.cell_x(4), l.cell_x(1));
  EXPECT_GT(l.cell_y(3), l.cell_y(2) + l.cell_height + 2 * l.line_height);
  EXPECT_GE(l.width, 3 * 320);
  EXPECT_GE(l.height, l.cell_y(6) + l.cell_height + 2 * l.line_height);
}

TEST(ShrinkImage, AveragesEachBlock) {
  Image frame(3, 2);
  frame.at(0, 0) = {1, 1, 1};
  frame.at(2, 1) = {0.5f, 0.5f, 0.5f};
  Image cell = shrink_image(frame, 2);
  ASSERT_EQ(cell.width, 2);
  ASSERT_EQ(cell.height, 1);
  EXPECT_FLOAT_EQ(cell.at(0, 0).r, 0.25f);
  EXPECT_FLOAT_EQ(cell.at(1, 0).r, 0.25f);  // the partial block averages what it covers
}

TEST(LabelFont, DrawsInkWhereTheTextIs) {
  auto font = LabelFont::open(default_label_font(), 16);
  ASSERT_TRUE(font) << font.error().message;
  Image image(200, 30);
  font.value().draw(image, 4, 20, "shininess = 64", {1, 1, 1});
  int width = font.value().text_width("shininess = 64");
  EXPECT_GT(width, 60);
  EXPECT_LT(width, 190);
  EXPECT_GT(ink_in(image, 4, 0, 4 + width, 30, {}), 100);
  EXPECT_EQ(ink_in(image, 6 + width, 0, 200, 30, {}), 0);
}

TEST(LabelFont, DifferentTextsDrawDifferently) {
  auto font = LabelFont::open(default_label_font(), 16);
  ASSERT_TRUE(font);
  Image a(120, 24), b(120, 24);
  font.value().draw(a, 2, 18, "= 16", {1, 1, 1});
  font.value().draw(b, 2, 18, "= 64", {1, 1, 1});
  EXPECT_NE(a.pixels, b.pixels);
}

TEST(LabelFont, FitKeepsTheEndOfALongLabel) {
  auto font = LabelFont::open(default_label_font(), 14);
  ASSERT_TRUE(font);
  std::string fitted = font.value().fit("/materials/a_very_long_material_name/shininess = 64", 120);
  EXPECT_LE(font.value().text_width(fitted), 120);
  EXPECT_EQ(fitted.substr(fitted.size() - 4), "= 64");
  EXPECT_EQ(fitted.substr(0, 3), "\xE2\x80\xA6");
}

TEST(LabelFont, ReportsAMissingFile) {
  auto font = LabelFont::open("no-such-font.ttf", 14);
  ASSERT_FALSE(font);
  EXPECT_NE(font.error().message.find("no-such-font.ttf: cannot open the label font"),
            std::string::npos);
}

TEST(ContactSheet, LabelsEveryCell) {
  SheetLayout l = layout_sheet(4, 64, 48, 1, 2, 320);
  SheetOptions options;
  auto sheet = ContactSheet::create(l, options);
  ASSERT_TRUE(sheet) << sheet.error().message;
  for (int i = 0; i < 4; ++i)
    sheet.value().place(i, Image(64, 48, {1, 0, 0}), {"v = " + std::to_string(i)});
  const Image& img = sheet.value().image();
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(img.at(l.cell_x(i) + 10, l.cell_y(i) + 10).r, 1);
    int label_top = l.cell_y(i) + l.cell_height;
    EXPECT_GT(ink_in(img, l.cell_x(i), label_top, l.cell_x(i) + l.cell_width,
                     label_top + l.line_height + l.gap, options.background),
              20)
        << "cell " << i;
  }
}

}  // namespace
}  // namespace phong
