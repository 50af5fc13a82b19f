phong_add_module(sheet
  SOURCES contact_sheet.cpp label_font.cpp
  DEPENDS phong::image
  PRIVATE_DEPENDS Freetype::Freetype
  TESTS sheet_test.cpp)

# The label font is Debian's fonts-dejavu-core; --font names another at run time.
find_file(PHONG_LABEL_FONT DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH)
if(NOT PHONG_LABEL_FONT)
  set(PHONG_LABEL_FONT /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
  message(STATUS "DejaVuSans.ttf not found: contact sheets will need --font FILE")
endif()
target_compile_definitions(phong_sheet PRIVATE PHONG_LABEL_FONT="${PHONG_LABEL_FONT}")
