# Typed, range-checked reading of JSON documents with messages by JSON pointer: the scene-file
# reader and the glTF loader share it. Its header is internal to phong's modules (json_detail).
phong_add_module(json
  SOURCES json_reader.cpp
  DEPENDS phong::math nlohmann_json::nlohmann_json)
target_include_directories(phong_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
