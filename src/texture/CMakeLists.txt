# Textures: the RGBA8 mip chain and its sampler (docs/textures.md). The core builds without any
# image library, for the WebAssembly build, where the browser decodes images and hands RGBA8 to
# make_texture; the file decoders need libpng and libjpeg-turbo.
if(NOT PHONG_IMAGE_CODECS)
  phong_add_module(texture SOURCES texture.cpp cache.cpp decode_unavailable.cpp
                   DEPENDS phong::math TESTS sampler_test.cpp)
  return()
endif()

find_package(JPEG REQUIRED)

phong_add_module(texture
  SOURCES texture.cpp cache.cpp decode.cpp
  DEPENDS phong::math
  # phong::image for the PNG chunk check it shares with `phong compare`'s reader.
  PRIVATE_DEPENDS phong::image PNG::PNG JPEG::JPEG
  TESTS sampler_test.cpp decode_test.cpp)
if(TARGET phong_texture_tests)
  # The tests write their PNG and JPEG fixtures with the libraries directly.
  target_link_libraries(phong_texture_tests PRIVATE PNG::PNG ZLIB::ZLIB JPEG::JPEG)
endif()
