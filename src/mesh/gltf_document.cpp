// The glTF container (GLB chunks), its buffers and accessors (glTF 2.0 sections 3.6 and 4.4).
#include "gltf_document.hpp"

#include "phong/mesh/model_paths.hpp"
#include "text_scan.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace phong::gltf_detail {

using json_detail::child_pointer;
using json_detail::format_number;

void Document::fail(const std::string& pointer, const std::string& reason) const {
  throw InputError(name + " " + (pointer.empty() ? "/" : pointer) + ": " + reason);
}

void Document::warn(const std::string& pointer, const std::string& reason) const {
  std::string warning = name + " " + (pointer.empty() ? "/" : pointer) + ": " + reason;
  if (std::find(warnings->begin(), warnings->end(), warning) == warnings->end())
    warnings->push_back(std::move(warning));
}

namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;     // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;    // "JSON"
constexpr std::uint32_t kBinaryChunk = 0x004E4942;  // "BIN\0"

std::uint32_t little_endian_u32(std::string_view data, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(data[at + i]);
  return v;
}

struct Glb {
  std::string_view json;
  std::optional<std::string_view> binary;
};

// GLB (section 4.4): a 12-byte header, a JSON chunk, an optional BIN chunk; each chunk's length
// is checked against the bytes left before it is used.
Glb read_glb(std::string_view data, const std::string& name) {
  auto fail = [&](std::size_t byte, const std::string& reason) {
    throw InputError(name + ": byte " + std::to_string(byte) + ": " + reason);
  };
  if (data.size() < 20)
    fail(0, "a GLB file is at least 20 bytes, this one " + std::to_string(data.size()));
  const std::uint32_t version = little_endian_u32(data, 4);
  if (version != 2) fail(4, "GLB version " + std::to_string(version) + " (phong reads 2)");
  const std::uint32_t length = little_endian_u32(data, 8);
  if (length > data.size())
    fail(8, "the header says " + std::to_string(length) + " bytes, the file has " +
                std::to_string(data.size()));
  Glb glb;
  std::size_t at = 12;
  for (int chunk = 0; at < length; ++chunk) {
    if (length - at < 8) fail(at, "a chunk header is cut off");
    const std::uint32_t chunk_length = little_endian_u32(data, at);
    const std::uint32_t type = little_endian_u32(data, at + 4);
    if (chunk_length > length - at - 8)
      fail(at, "a chunk of " + std::to_string(chunk_length) + " bytes is longer than the " +
                   std::to_string(length - at - 8) + " bytes left");
    std::string_view bytes = data.substr(at + 8, chunk_length);
    if (chunk == 0) {
      if (type != kJsonChunk) fail(at + 4, "the first chunk is not JSON");
      glb.json = bytes;
    } else if (chunk == 1 && type == kBinaryChunk) {
      glb.binary = bytes;
    }  // other chunks are ignored, as the spec asks
    at += 8 + std::size_t(chunk_length);
  }
  return glb;
}

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+' || c == '-') return 62;
  if (c == '/' || c == '_') return 63;
  return -1;
}

std::optional<std::vector<std::uint8_t>> decode_base64(std::string_view text) {
  while (!text.empty() && text.back() == '=') text.remove_suffix(1);
  std::vector<std::uint8_t> out;
  out.reserve(text.size() / 4 * 3 + 3);
  std::uint32_t bits = 0;
  int held = 0;
  for (char c : text) {
    int v = base64_value(c);
    if (v < 0) return std::nullopt;
    bits = (bits << 6) | std::uint32_t(v);
    held += 6;
    if (held >= 8) {
      held -= 8;
      out.push_back(std::uint8_t(bits >> held));
    }
  }
  return out;
}

std::optional<std::string> percent_decode(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 2 >= text.size() || !std::isxdigit(static_cast<unsigned char>(text[i + 1])) ||
        !std::isxdigit(static_cast<unsigned char>(text[i + 2])))
      return std::nullopt;
    out += char(std::stoi(std::string(text.substr(i + 1, 2)), nullptr, 16));
    i += 2;
  }
  return out;
}

const Json& root_array(const Document& doc, std::string_view array) {
  static const Json empty = Json::array();
  auto it = doc.root.find(array);
  if (it == doc.root.end()) return empty;
  if (!it->is_array())
    doc.fail("/" + std::string(array), std::string("expected an array, found ") + it->type_name());
  return *it;
}

void read_buffers(Document& doc, std::optional<std::string_view> glb_binary,
                  const MeshLimits& limits) {
  const Json& buffers = root_array(doc, "buffers");
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    const std::string pointer = child_pointer("/buffers", i);
    const Json& buffer = buffers[i];
    if (!buffer.is_object()) doc.fail(pointer, "expected an object");
    const std::uint64_t length =
        unsigned_of(doc, buffer, pointer, "byteLength", std::nullopt, limits.max_file_bytes);
    total += length;
    if (total > limits.max_file_bytes)
      doc.fail(child_pointer(pointer, "byteLength"),
               "the buffers add up to more than the model limit of " +
                   std::to_string(limits.max_file_bytes) + " bytes");
    std::optional<std::string> uri = string_of(doc, buffer, pointer, "uri");
    std::vector<std::uint8_t> bytes;
    if (uri) {
      bytes = read_uri(doc, *uri, child_pointer(pointer, "uri"), limits);
    } else if (i == 0 && glb_binary) {
      bytes.assign(glb_binary->begin(), glb_binary->end());
    } else {
      doc.fail(pointer, glb_binary || i != 0 ? "has no uri and is not the GLB's binary chunk"
                                             : "has no uri (and the file is not a GLB)");
    }
    // A GLB's chunk may be padded by up to 3 bytes; a file may be longer than it needs to be.
    if (bytes.size() < length)
      doc.fail(
          child_pointer(pointer, "byteLength"),
          std::to_string(length) + " bytes, but its data has only " + std::to_string(bytes.size()));
    bytes.resize(std::size_t(length));
    doc.buffers.push_back(std::move(bytes));
  }
}

// Names are for people; one of the wrong type is no reason to refuse the asset.
void warn_about_names(const Document& doc) {
  for (auto& [array, items] : doc.root.items()) {
    if (!items.is_array()) continue;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Json& name = member(items[i], "name");
      if (!name.is_null() && !name.is_string())
        doc.warn(child_pointer(child_pointer("/" + array, i), "name"),
                 std::string("expected a string, found ") + name.type_name() + "; ignored");
    }
  }
}

int component_bytes(std::uint64_t type) {
  switch (type) {
    case 5120:
    case 5121: return 1;  // BYTE, UNSIGNED_BYTE
    case 5122:
    case 5123: return 2;  // SHORT, UNSIGNED_SHORT
    case 5125:
    case 5126: return 4;  // UNSIGNED_INT, FLOAT
    default: return 0;
  }
}

int component_count(std::string_view type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

// One component at p as a float: normalized integers as glTF section 3.11 maps them.
float component_value(const std::uint8_t* p, std::uint64_t type, bool normalized) {
  switch (type) {
    case 5120: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case 5121: return normalized ? float(*p) / 255.0f : float(*p);
    case 5122: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case 5123: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case 5125: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? float(double(v) / 4294967295.0) : float(v);
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

std::uint32_t index_value(const std::uint8_t* p, std::uint64_t type) {
  switch (type) {
    case 5121: return *p;
    case 5123: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// Where an accessor's elements are: the first byte, the stride, checked so that every element
// of count lies inside its buffer view and the view inside its buffer.
struct ElementRange {
  const std::uint8_t* first = nullptr;  // null: no buffer view (all zeros)
  std::size_t stride = 0;
};

struct ViewBytes {
  std::span<const std::uint8_t> bytes;
  std::uint64_t stride = 0;  // 0: tightly packed
};

ViewBytes view_of(const Document& doc, std::size_t view) {
  const std::string pointer = child_pointer("/bufferViews", view);
  const Json& v = element(doc, "bufferViews", Json(view), pointer);
  const std::size_t buffer = index_of(doc, "buffers", v.contains("buffer") ? v["buffer"] : Json(),
                                      child_pointer(pointer, "buffer"));
  const std::uint64_t offset = unsigned_of(doc, v, pointer, "byteOffset", 0);
  const std::uint64_t length = unsigned_of(doc, v, pointer, "byteLength", std::nullopt);
  const std::uint64_t stride = unsigned_of(doc, v, pointer, "byteStride", 0, 252);
  if (v.contains("byteStride") && (stride < 4 || stride % 4 != 0))
    doc.fail(child_pointer(pointer, "byteStride"),
             std::to_string(stride) + " is not a multiple of 4 in [4, 252]");
  const std::vector<std::uint8_t>& data = doc.buffers[buffer];
  if (offset > data.size() || length > data.size() - offset)
    doc.fail(pointer, "bytes " + std::to_string(offset) + " to " + std::to_string(offset + length) +
                          " reach past the end of /buffers/" + std::to_string(buffer) + " (" +
                          std::to_string(data.size()) + " bytes)");
  return {std::span<const std::uint8_t>(data.data() + offset, std::size_t(length)), stride};
}

ElementRange element_range(const Document& doc, const std::string& pointer, const Json& view_index,
                           std::uint64_t byte_offset, std::size_t element_bytes, std::size_t count,
                           bool strided) {
  ViewBytes view =
      view_of(doc, index_of(doc, "bufferViews", view_index, child_pointer(pointer, "bufferView")));
  const std::uint64_t stride = strided && view.stride ? view.stride : element_bytes;
  if (strided && view.stride && view.stride < element_bytes)
    doc.fail(pointer, "elements of " + std::to_string(element_bytes) +
                          " bytes do not fit the buffer view's stride of " +
                          std::to_string(view.stride));
  const std::uint64_t end = byte_offset + stride * (count - 1) + element_bytes;
  if (byte_offset > view.bytes.size() || end > view.bytes.size())
    doc.fail(pointer, std::to_string(count) + " elements from byte " + std::to_string(byte_offset) +
                          " reach byte " + std::to_string(end) +
                          ", past the end of its buffer view (" +
                          std::to_string(view.bytes.size()) + " bytes)");
  return {view.bytes.data() + byte_offset, std::size_t(stride)};
}

struct AccessorHeader {
  std::uint64_t component_type = 0;
  int components = 0;
  bool normalized = false;
  std::size_t count = 0;
};

AccessorHeader header_of(const Document& doc, const Json& a, const std::string& pointer,
                         std::size_t max_count) {
  AccessorHeader h;
  h.component_type = unsigned_of(doc, a, pointer, "componentType", std::nullopt);
  if (!component_bytes(h.component_type))
    doc.fail(child_pointer(pointer, "componentType"),
             std::to_string(h.component_type) + " is not a glTF component type");
  std::optional<std::string> type = string_of(doc, a, pointer, "type");
  if (!type) doc.fail(pointer, "has no type");
  h.components = component_count(*type);
  if (!h.components)
    doc.fail(child_pointer(pointer, "type"), "\"" + *type + "\" is not a glTF type");
  if (a.contains("normalized")) {
    if (!a["normalized"].is_boolean())
      doc.fail(child_pointer(pointer, "normalized"), "expected true or false");
    h.normalized = a["normalized"].get<bool>();
  }
  const std::uint64_t count = unsigned_of(doc, a, pointer, "count", std::nullopt);
  if (count == 0) doc.fail(child_pointer(pointer, "count"), "is 0 (at least 1)");
  if (count > max_count)
    doc.fail(child_pointer(pointer, "count"), std::to_string(count) + " is more than the " +
                                                  std::to_string(max_count) +
                                                  " elements the model limits allow here");
  h.count = std::size_t(count);
  return h;
}

}  // namespace

const Json& element(const Document& doc, std::string_view array, const Json& index,
                    const std::string& pointer) {
  return root_array(doc, array)[index_of(doc, array, index, pointer)];
}

std::size_t index_of(const Document& doc, std::string_view array, const Json& index,
                     const std::string& pointer) {
  const Json& items = root_array(doc, array);
  if (!index.is_number_integer() || index.get<std::int64_t>() < 0)
    doc.fail(pointer, "expected an index of /" + std::string(array) + ", found " +
                          (index.is_null() ? std::string("nothing") : index.dump()));
  const std::uint64_t i = index.get<std::uint64_t>();
  if (i >= items.size())
    doc.fail(pointer, std::to_string(i) + " is not an index of /" + std::string(array) + " (" +
                          std::to_string(items.size()) + " " +
                          (items.size() == 1 ? "element" : "elements") + ")");
  if (!items[i].is_object())
    doc.fail("/" + std::string(array) + "/" + std::to_string(i),
             std::string("expected an object, found ") + items[i].type_name());
  return std::size_t(i);
}

const Json& member(const Json& object, std::string_view key) {
  static const Json null;
  if (!object.is_object()) return null;
  auto it = object.find(key);
  return it == object.end() ? null : *it;
}

std::size_t count_of(const Document& doc, std::string_view array) {
  return root_array(doc, array).size();
}

std::uint64_t unsigned_of(const Document& doc, const Json& object, const std::string& pointer,
                          std::string_view key, std::optional<std::uint64_t> fallback,
                          std::uint64_t max) {
  auto it = object.find(key);
  if (it == object.end()) {
    if (!fallback) doc.fail(pointer, "has no " + std::string(key));
    return *fallback;
  }
  const std::string place = child_pointer(pointer, key);
  if (!it->is_number())
    doc.fail(place, std::string("expected an integer, found ") + it->type_name());
  const double x = it->get<double>();
  if (!std::isfinite(x) || x != std::floor(x) || x < 0)
    doc.fail(place, format_number(x) + " is not a non-negative integer");
  if (x > double(max)) doc.fail(place, format_number(x) + " is more than " + std::to_string(max));
  return it->is_number_unsigned() ? it->get<std::uint64_t>() : std::uint64_t(x);
}

double number_of(const Document& doc, const Json& object, const std::string& pointer,
                 std::string_view key, double fallback) {
  auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (!it->is_number())
    doc.fail(child_pointer(pointer, key),
             std::string("expected a number, found ") + it->type_name());
  const double x = it->get<double>();
  if (!std::isfinite(x)) doc.fail(child_pointer(pointer, key), "is not a finite number");
  return x;
}

std::vector<double> numbers_of(const Document& doc, const Json& object, const std::string& pointer,
                               std::string_view key, std::size_t n, std::vector<double> fallback) {
  auto it = object.find(key);
  if (it == object.end()) return fallback;
  const std::string place = child_pointer(pointer, key);
  if (!it->is_array() || it->size() != n)
    doc.fail(place, "expected an array of " + std::to_string(n) + " numbers");
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Json& x = (*it)[i];
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      doc.fail(child_pointer(place, i), "expected a finite number, found " + x.dump());
    out[i] = x.get<double>();
  }
  return out;
}

std::optional<std::string> string_of(const Document& doc, const Json& object,
                                     const std::string& pointer, std::string_view key) {
  auto it = object.find(key);
  if (it == object.end()) return std::nullopt;
  if (!it->is_string())
    doc.fail(child_pointer(pointer, key),
             std::string("expected a string, found ") + it->type_name());
  return it->get<std::string>();
}

std::string name_of(const Json& object, const std::string& fallback) {
  const Json& name = member(object, "name");
  return name.is_string() ? name.get<std::string>() : fallback;
}

bool is_data_uri(std::string_view uri) { return uri.substr(0, 5) == "data:"; }

std::filesystem::path path_of_uri(const Document& doc, const std::string& uri,
                                  const std::string& pointer) {
  std::optional<std::string> decoded = percent_decode(uri);
  if (!decoded) doc.fail(pointer, "\"" + uri + "\" has a bad percent escape");
  if (decoded->find("://") != std::string::npos)
    doc.fail(pointer, "\"" + uri + "\" is not a relative path (phong reads no URLs)");
  if (!doc.folder) doc.fail(pointer, "\"" + uri + "\": this asset was given without its folder");
  auto path = resolve_model_reference(*doc.folder, *decoded, doc.paths);
  if (!path) doc.fail(pointer, path.error().message);
  return std::move(path).value();
}

std::vector<std::uint8_t> read_uri(const Document& doc, const std::string& uri,
                                   const std::string& pointer, const MeshLimits& limits) {
  if (is_data_uri(uri)) {
    const std::size_t comma = uri.find(',');
    if (comma == std::string::npos) doc.fail(pointer, "a data: URI without a comma");
    const std::string_view head = std::string_view(uri).substr(0, comma);
    if (head.size() < 7 || head.substr(head.size() - 7) != ";base64")
      doc.fail(pointer, "a data: URI that is not base64 (phong reads base64 data URIs)");
    auto bytes = decode_base64(std::string_view(uri).substr(comma + 1));
    if (!bytes) doc.fail(pointer, "a data: URI with characters that are not base64");
    return std::move(*bytes);
  }
  const std::filesystem::path path = path_of_uri(doc, uri, pointer);
  auto file = mesh_detail::read_model_file(path, limits.max_file_bytes);
  if (!file) doc.fail(pointer, file.error().message);
  const std::string& text = file.value();
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

Document read_document(std::string_view data, const std::string& name,
                       const std::optional<std::filesystem::path>& folder, const MeshLimits& limits,
                       std::vector<std::string>& warnings) {
  Document doc;
  doc.name = name;
  doc.folder = folder;
  doc.warnings = &warnings;
  doc.paths = limits.paths;
  std::optional<std::string_view> binary;
  std::string_view json = data;
  if (data.size() >= 4 && little_endian_u32(data, 0) == kGlbMagic) {
    Glb glb = read_glb(data, name);
    json = glb.json;
    binary = glb.binary;
  }
  doc.root = json_detail::parse_json_strictly(json, name);
  if (!doc.root.is_object()) doc.fail("", "a glTF asset is a JSON object");
  auto asset = doc.root.find("asset");
  if (asset == doc.root.end() || !asset->is_object()) doc.fail("/asset", "is missing");
  std::optional<std::string> version = string_of(doc, *asset, "/asset", "version");
  if (!version) doc.fail("/asset", "has no version");
  if (version->substr(0, 2) != "2.")
    doc.fail("/asset/version", "\"" + *version + "\" (phong reads glTF 2.x)");
  // Checked before the buffers are read: a file with a bad scene need not have its data.
  if (doc.root.contains("scene") && !doc.root["scene"].is_number_unsigned())
    doc.fail("/scene", "expected an index of /scenes, found " + doc.root["scene"].dump());
  warn_about_names(doc);
  read_buffers(doc, binary, limits);
  return doc;
}

std::span<const std::uint8_t> buffer_view_bytes(const Document& doc, std::size_t view) {
  return view_of(doc, view).bytes;
}

FloatAccessor read_floats(const Document& doc, std::size_t accessor, std::size_t max_count) {
  const std::string pointer = child_pointer("/accessors", accessor);
  const Json& a = element(doc, "accessors", Json(accessor), pointer);
  const AccessorHeader h = header_of(doc, a, pointer, max_count);
  const std::size_t size = std::size_t(component_bytes(h.component_type));
  // Matrix columns start on 4-byte boundaries (section 3.6.2.4): MAT2 and MAT3 of bytes and
  // shorts are padded.
  const std::size_t column_rows = h.components == 4 && a["type"] == "MAT2" ? 2
                                  : h.components == 9                      ? 3
                                  : h.components == 16                     ? 4
                                                       : std::size_t(h.components);
  const std::size_t columns = std::size_t(h.components) / column_rows;
  const std::size_t column_bytes = (column_rows * size + 3) / 4 * 4;
  const std::size_t element_bytes =
      columns > 1 ? column_bytes * columns : std::size_t(h.components) * size;
  const std::size_t column_stride = columns > 1 ? column_bytes : 0;

  FloatAccessor out;
  out.components = h.components;
  out.count = h.count;
  out.values.assign(h.count * std::size_t(h.components), 0.0f);
  auto read_element = [&](const std::uint8_t* p, float* to) {
    for (std::size_t c = 0; c < columns; ++c)
      for (std::size_t r = 0; r < column_rows; ++r)
        to[c * column_rows + r] =
            component_value(p + c * column_stride + r * size, h.component_type, h.normalized);
  };
  if (a.contains("bufferView")) {
    const std::uint64_t offset = unsigned_of(doc, a, pointer, "byteOffset", 0);
    ElementRange range =
        element_range(doc, pointer, a["bufferView"], offset, element_bytes, h.count, true);
    for (std::size_t i = 0; i < h.count; ++i)
      read_element(range.first + i * range.stride,
                   out.values.data() + i * std::size_t(h.components));
  }
  if (a.contains("sparse")) {
    const std::string sp = child_pointer(pointer, "sparse");
    const Json& sparse = a["sparse"];
    if (!sparse.is_object()) doc.fail(sp, "expected an object");
    const std::uint64_t n = unsigned_of(doc, sparse, sp, "count", std::nullopt, h.count);
    if (n == 0) doc.fail(child_pointer(sp, "count"), "is 0 (at least 1)");
    const Json* indices = sparse.contains("indices") ? &sparse["indices"] : nullptr;
    const Json* values = sparse.contains("values") ? &sparse["values"] : nullptr;
    if (!indices || !indices->is_object()) doc.fail(sp, "has no indices object");
    if (!values || !values->is_object()) doc.fail(sp, "has no values object");
    const std::string ip = child_pointer(sp, "indices"), vp = child_pointer(sp, "values");
    const std::uint64_t index_type = unsigned_of(doc, *indices, ip, "componentType", std::nullopt);
    if (index_type != 5121 && index_type != 5123 && index_type != 5125)
      doc.fail(child_pointer(ip, "componentType"),
               std::to_string(index_type) + " is not an unsigned integer type");
    if (!indices->contains("bufferView")) doc.fail(ip, "has no bufferView");
    if (!values->contains("bufferView")) doc.fail(vp, "has no bufferView");
    ElementRange index_range = element_range(
        doc, ip, (*indices)["bufferView"], unsigned_of(doc, *indices, ip, "byteOffset", 0),
        std::size_t(component_bytes(index_type)), std::size_t(n), false);
    ElementRange value_range = element_range(doc, vp, (*values)["bufferView"],
                                             unsigned_of(doc, *values, vp, "byteOffset", 0),
                                             element_bytes, std::size_t(n), false);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t at = index_value(index_range.first + i * index_range.stride, index_type);
      if (at >= h.count)
        doc.fail(ip, "index " + std::to_string(at) + " is out of range (" +
                         std::to_string(h.count) + " elements)");
      read_element(value_range.first + i * value_range.stride,
                   out.values.data() + std::size_t(at) * std::size_t(h.components));
    }
  }
  for (std::size_t i = 0; i < out.values.size(); ++i)
    if (!std::isfinite(out.values[i]))
      doc.fail(pointer,
               "element " + std::to_string(i / std::size_t(h.components)) + " is not finite");
  return out;
}

std::vector<std::uint32_t> read_indices(const Document& doc, std::size_t accessor,
                                        std::size_t max_count) {
  const std::string pointer = child_pointer("/accessors", accessor);
  const Json& a = element(doc, "accessors", Json(accessor), pointer);
  const AccessorHeader h = header_of(doc, a, pointer, max_count);
  if (h.components != 1) doc.fail(child_pointer(pointer, "type"), "indices are SCALAR");
  if (h.component_type != 5121 && h.component_type != 5123 && h.component_type != 5125)
    doc.fail(child_pointer(pointer, "componentType"),
             std::to_string(h.component_type) + ": indices are unsigned bytes, shorts or ints");
  if (a.contains("sparse")) {
    // Rare for indices; read through the float path would lose 32-bit precision.
    doc.fail(child_pointer(pointer, "sparse"), "sparse index accessors are not read by phong");
  }
  std::vector<std::uint32_t> out(h.count, 0);
  if (!a.contains("bufferView")) return out;
  const std::size_t size = std::size_t(component_bytes(h.component_type));
  ElementRange range =
      element_range(doc, pointer, a["bufferView"], unsigned_of(doc, a, pointer, "byteOffset", 0),
                    size, h.count, false);
  for (std::size_t i = 0; i < h.count; ++i)
    out[i] = index_value(range.first + i * range.stride, h.component_type);
  return out;
}

}  // namespace phong::gltf_detail
