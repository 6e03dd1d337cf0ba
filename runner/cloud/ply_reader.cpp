#include "runner/cloud/ply_reader.h"

#include <bit>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "runner/common/error.h"

namespace slamperf::cloud {
namespace fs = std::filesystem;
namespace {

struct Property {
  std::string name;
  int size = 0;        // bytes in binary
  bool is_float = false;
  bool is_signed = false;
  bool is_list = false;
  int count_size = 0;  // list: bytes of the count
  int item_size = 0;   // list: bytes of one item
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

int type_size(const std::string& type, bool& is_float, bool& is_signed) {
  is_float = type == "float" || type == "float32" || type == "double" || type == "float64";
  is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" ||
              type == "int" || type == "int32";
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

[[noreturn]] void fail(const fs::path& file, const std::string& where, const std::string& why) {
  throw UserError(file.string() + ":" + where + ": " + why);
}

uint64_t read_uint_le(const char* p, int size) {
  uint64_t v = 0;
  for (int i = size - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

double read_binary_value(const char* p, const Property& prop) {
  static_assert(std::endian::native == std::endian::little, "PLY binary reader assumes a little-endian host");
  if (prop.is_float && prop.size == 4) {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }
  if (prop.is_float) {
    double d;
    std::memcpy(&d, p, 8);
    return d;
  }
  uint64_t raw = read_uint_le(p, prop.size);
  if (prop.is_signed && prop.size < 8 && (raw >> (8 * prop.size - 1)) != 0)
    return static_cast<double>(static_cast<int64_t>(raw | (~0ull << (8 * prop.size))));
  return static_cast<double>(raw);
}

}  // namespace

std::vector<float> read_ply_vertices(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw UserError(file.string() + ": cannot open PLY file");
  std::string line;
  size_t line_no = 0;
  auto next_line = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!next_line() || line != "ply") fail(file, "1", "not a PLY file (no 'ply' magic)");
  std::string format;
  std::vector<Element> elements;
  while (true) {
    if (!next_line()) fail(file, std::to_string(line_no), "header has no end_header");
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info" || keyword.empty()) continue;
    if (keyword == "format") {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian")
        fail(file, std::to_string(line_no), "PLY format '" + format + "' is not supported (ascii or binary_little_endian)");
    } else if (keyword == "element") {
      Element e;
      if (!(words >> e.name >> e.count)) fail(file, std::to_string(line_no), "malformed element line");
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) fail(file, std::to_string(line_no), "property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> p.name;
        bool f1, f2, s1, s2;
        p.is_list = true;
        p.count_size = type_size(count_type, f1, s1);
        p.item_size = type_size(item_type, f2, s2);
        if (p.count_size == 0 || p.item_size == 0 || f1)
          fail(file, std::to_string(line_no), "unknown list property types");
      } else {
        words >> p.name;
        p.size = type_size(type, p.is_float, p.is_signed);
        if (p.size == 0) fail(file, std::to_string(line_no), "unknown property type '" + type + "'");
      }
      elements.back().properties.push_back(p);
    } else {
      fail(file, std::to_string(line_no), "unknown header keyword '" + keyword + "'");
    }
  }
  if (format.empty()) fail(file, std::to_string(line_no), "header has no format line");

  std::vector<float> xyz;
  bool found_vertex = false;
  uint64_t offset = static_cast<uint64_t>(in.tellg());  // binary body position, for messages
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex";
    int ix = -1, iy = -1, iz = -1;
    for (size_t k = 0; k < e.properties.size(); ++k) {
      if (e.properties[k].name == "x") ix = static_cast<int>(k);
      if (e.properties[k].name == "y") iy = static_cast<int>(k);
      if (e.properties[k].name == "z") iz = static_cast<int>(k);
    }
    if (is_vertex) {
      found_vertex = true;
      if (ix < 0 || iy < 0 || iz < 0) fail(file, "header", "vertex element lacks x, y or z");
      if (e.count > (1ull << 31)) fail(file, "header", "implausible vertex count " + std::to_string(e.count));
      xyz.reserve(e.count * 3);
    }
    double values[3] = {0, 0, 0};
    for (uint64_t r = 0; r < e.count; ++r) {
      if (format == "ascii") {
        if (!next_line()) fail(file, std::to_string(line_no + 1), "truncated: expected " + std::to_string(e.count) + " " + e.name + " rows");
        const char* p = line.data();
        const char* end = line.data() + line.size();
        for (size_t k = 0; k < e.properties.size(); ++k) {
          const Property& prop = e.properties[k];
          uint64_t items = 1;
          if (prop.is_list) {
            while (p < end && *p == ' ') ++p;
            auto [q, ec] = std::from_chars(p, end, items);
            if (ec != std::errc()) fail(file, std::to_string(line_no), "malformed list count");
            p = q;
          }
          for (uint64_t it = 0; it < items; ++it) {
            while (p < end && (*p == ' ' || *p == '\t')) ++p;
            double v = 0;
            auto [q, ec] = std::from_chars(p, end, v);
            if (ec != std::errc()) fail(file, std::to_string(line_no), "malformed or missing value of '" + prop.name + "'");
            p = q;
            if (is_vertex && !prop.is_list) {
              if (static_cast<int>(k) == ix) values[0] = v;
              if (static_cast<int>(k) == iy) values[1] = v;
              if (static_cast<int>(k) == iz) values[2] = v;
            }
          }
        }
      } else {
        for (size_t k = 0; k < e.properties.size(); ++k) {
          const Property& prop = e.properties[k];
          char buf[8];
          if (prop.is_list) {
            if (!in.read(buf, prop.count_size)) fail(file, "offset " + std::to_string(offset), "truncated binary body");
            uint64_t items = read_uint_le(buf, prop.count_size);
            offset += prop.count_size + items * prop.item_size;
            in.seekg(static_cast<std::streamoff>(items * prop.item_size), std::ios::cur);
            continue;
          }
          if (!in.read(buf, prop.size)) fail(file, "offset " + std::to_string(offset), "truncated binary body (" + e.name + " " + std::to_string(r) + " of " + std::to_string(e.count) + ")");
          offset += prop.size;
          if (is_vertex) {
            double v = read_binary_value(buf, prop);
            if (static_cast<int>(k) == ix) values[0] = v;
            if (static_cast<int>(k) == iy) values[1] = v;
            if (static_cast<int>(k) == iz) values[2] = v;
          }
        }
      }
      if (is_vertex)
        for (double v : values) xyz.push_back(static_cast<float>(v));
    }
    if (is_vertex) break;  // nothing after the vertices is needed
  }
  if (!found_vertex) fail(file, "header", "no vertex element");
  return xyz;
}

}  // namespace slamperf::cloud
