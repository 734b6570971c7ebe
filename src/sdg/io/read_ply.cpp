// .ply: ascii, binary_little_endian or binary_big_endian. The vertex element's
// x, y, z (any scalar type; floats convert exactly) become the vertices; the
// face element's vertex_indices (or vertex_index) list becomes the faces;
// every other element and property is read past and ignored. Any header that
// does not match its body (counts larger than the data, truncated binary body,
// unknown types) is an InputError naming the line or byte offset.
#include "sdg/io/decimal.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/io/text_lines.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

namespace sdg {
namespace {

enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<Scalar> scalar_type(std::string_view t) {
  if (t == "char" || t == "int8") return Scalar::i8;
  if (t == "uchar" || t == "uint8") return Scalar::u8;
  if (t == "short" || t == "int16") return Scalar::i16;
  if (t == "ushort" || t == "uint16") return Scalar::u16;
  if (t == "int" || t == "int32") return Scalar::i32;
  if (t == "uint" || t == "uint32") return Scalar::u32;
  if (t == "float" || t == "float32") return Scalar::f32;
  if (t == "double" || t == "float64") return Scalar::f64;
  return std::nullopt;
}

std::size_t scalar_size(Scalar s) {
  switch (s) {
    case Scalar::i8: case Scalar::u8: return 1;
    case Scalar::i16: case Scalar::u16: return 2;
    case Scalar::i32: case Scalar::u32: case Scalar::f32: return 4;
    case Scalar::f64: return 8;
  }
  return 0;
}

bool is_integral(Scalar s) { return s != Scalar::f32 && s != Scalar::f64; }

struct Property {
  std::string name;
  Scalar type;
  std::optional<Scalar> list_count_type;  // set for list properties
};

struct Element {
  std::string name;
  std::size_t count;
  std::vector<Property> properties;
};

enum class Format { ascii, little, big };

struct Header {
  Format format;
  std::vector<Element> elements;
  std::size_t body_offset;   // first byte after "end_header\n"
  std::size_t body_line;     // line number of the first body line (ascii)
};

Header read_header(const std::string& name, const std::string& bytes) {
  if (bytes.rfind("ply", 0) != 0) throw InputError(name + ":1: expected the magic line 'ply'");
  const std::size_t end = bytes.find("end_header");
  if (end == std::string::npos) throw InputError(name + ": PLY header has no 'end_header'");
  std::size_t body = bytes.find('\n', end);
  body = body == std::string::npos ? bytes.size() : body + 1;
  const std::string head = bytes.substr(0, body);
  TextLines lines(name, head);
  lines.next();  // "ply"
  Header h{Format::ascii, {}, body, 0};
  bool have_format = false;
  while (lines.next()) {
    const auto& t = lines.tokens();
    if (t[0] == "end_header") {
      h.body_line = lines.line_number() + 1;
      break;
    }
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2) throw lines.error("incomplete format line");
      if (t[1] == "ascii") h.format = Format::ascii;
      else if (t[1] == "binary_little_endian") h.format = Format::little;
      else if (t[1] == "binary_big_endian") h.format = Format::big;
      else throw lines.error("unknown PLY format '" + std::string(t[1]) + "'");
      have_format = true;
    } else if (t[0] == "element") {
      if (t.size() != 3) throw lines.error("expected 'element NAME COUNT'");
      h.elements.push_back({std::string(t[1]), lines.count(2), {}});
    } else if (t[0] == "property") {
      if (h.elements.empty()) throw lines.error("property before any element");
      Property p;
      if (t.size() == 5 && t[1] == "list") {
        const auto ct = scalar_type(t[2]), it = scalar_type(t[3]);
        if (!ct || !is_integral(*ct)) throw lines.error("unsupported PLY list count type '" + std::string(t[2]) + "'");
        if (!it) throw lines.error("unsupported PLY property type '" + std::string(t[3]) + "'");
        p = {std::string(t[4]), *it, ct};
      } else if (t.size() == 3) {
        const auto st = scalar_type(t[1]);
        if (!st) throw lines.error("unsupported PLY property type '" + std::string(t[1]) + "'");
        p = {std::string(t[2]), *st, std::nullopt};
      } else {
        throw lines.error("expected 'property TYPE NAME' or 'property list COUNT_TYPE ITEM_TYPE NAME'");
      }
      h.elements.back().properties.push_back(p);
    } else {
      throw lines.error("unknown PLY header keyword '" + std::string(t[0]) + "'");
    }
  }
  if (!have_format) throw InputError(name + ": PLY header has no format line");
  // Every value needs at least one byte (binary) or two (a digit and a separator),
  // so absurd counts are refused before any memory is reserved for them.
  const std::size_t available = bytes.size() - body + 1;
  for (const Element& e : h.elements) {
    std::size_t row = 0;
    for (const Property& p : e.properties)
      row += h.format == Format::ascii ? 2 : scalar_size(p.list_count_type ? *p.list_count_type : p.type);
    if (row > 0 && e.count > available / row + 1)
      throw InputError(name + ": element " + e.name + " declares " + std::to_string(e.count) +
                       " rows, more than the file can hold");
  }
  return h;
}

// A reader of property values from the body, ascii or binary.
class BodyReader {
 public:
  BodyReader(const std::string& name, const std::string& bytes, const Header& h)
      : name_(name), bytes_(bytes), format_(h.format), pos_(h.body_offset) {
    if (format_ == Format::ascii) {
      body_ = bytes.substr(h.body_offset);
      lines_.emplace(name, body_);
      line_base_ = h.body_line - 1;
    }
  }

  Rational read(Scalar type) {
    if (format_ == Format::ascii) return read_ascii(type);
    const std::size_t size = scalar_size(type);
    if (pos_ + size > bytes_.size())
      throw input_error_at_byte(name_, pos_, "truncated binary body: " + context_);
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + pos_, size);
    pos_ += size;
    if (format_ == Format::big) std::reverse(raw, raw + size);
    return decode(type, raw);
  }

  void set_context(std::string c) { context_ = std::move(c); }
  // Binary bodies must be used up exactly; ascii bodies may not have extra values.
  void finish() {
    if (format_ == Format::ascii) {
      if (next_token_ < lines_->tokens().size() || lines_->next())
        throw input_error_at_line(name_, line_base_ + lines_->line_number(), "more data than the header declares");
    } else if (pos_ != bytes_.size()) {
      throw input_error_at_byte(name_, pos_, "more data than the header declares");
    }
  }

 private:
  Rational read_ascii(Scalar type) {
    while (next_token_ >= lines_->tokens().size()) {
      if (!lines_->next()) throw InputError(name_ + ": unexpected end of file: " + context_);
      next_token_ = 0;
    }
    const std::string_view tok = lines_->tokens()[next_token_++];
    const auto value = parse_decimal(tok);
    const std::size_t line = line_base_ + lines_->line_number();
    if (!value) throw input_error_at_line(name_, line, decimal_error(tok) + ": " + printable_token(tok));
    if (is_integral(type) && value->get_den() != 1)
      throw input_error_at_line(name_, line, "expected an integer: '" + std::string(tok) + "'");
    return *value;
  }

  Rational decode(Scalar type, const unsigned char* raw) {
    auto as = [&](auto v) { std::memcpy(&v, raw, sizeof v); return v; };
    double d = 0;
    switch (type) {
      case Scalar::i8: return Rational(as(std::int8_t{}));
      case Scalar::u8: return Rational(as(std::uint8_t{}));
      case Scalar::i16: return Rational(as(std::int16_t{}));
      case Scalar::u16: return Rational(as(std::uint16_t{}));
      case Scalar::i32: return Rational(static_cast<long>(as(std::int32_t{})));
      case Scalar::u32: return Rational(static_cast<unsigned long>(as(std::uint32_t{})));
      case Scalar::f32: d = as(float{}); break;
      case Scalar::f64: d = as(double{}); break;
    }
    if (!std::isfinite(d)) throw input_error_at_byte(name_, pos_ - scalar_size(type), "NaN or infinite value");
    return Rational(d);  // exact: every finite double is a dyadic rational
  }

  const std::string& name_;
  const std::string& bytes_;
  Format format_;
  std::size_t pos_;
  std::string body_;
  std::optional<TextLines> lines_;
  std::size_t line_base_ = 0;
  std::size_t next_token_ = 0;
  std::string context_;
};

std::size_t as_index(const Rational& v, const std::string& name, const std::string& where) {
  if (v.get_den() != 1 || sgn(v) < 0 || !v.get_num().fits_ulong_p())
    throw InputError(name + ": " + where + ": invalid count or index " + v.get_str());
  return v.get_num().get_ui();
}

}  // namespace

RawMesh read_ply(const std::string& name, const std::string& bytes) {
  const Header h = read_header(name, bytes);
  BodyReader body(name, bytes, h);
  RawMesh mesh;
  bool have_vertices = false;
  for (const Element& e : h.elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    int xyz[3] = {-1, -1, -1};
    int face_list = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      if (is_vertex && !p.list_count_type) {
        if (p.name == "x") xyz[0] = int(k);
        if (p.name == "y") xyz[1] = int(k);
        if (p.name == "z") xyz[2] = int(k);
      }
      if (is_face && p.list_count_type && (p.name == "vertex_indices" || p.name == "vertex_index")) face_list = int(k);
    }
    if (is_vertex) {
      if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) throw InputError(name + ": PLY vertex element lacks x, y or z");
      for (std::size_t k = 0; k < e.properties.size(); ++k)
        if (int(k) != xyz[0] && int(k) != xyz[1] && int(k) != xyz[2])
          mesh.ignored += (mesh.ignored.empty() ? "vertex properties " : ", ") + e.properties[k].name;
      have_vertices = true;
      mesh.vertices.resize(e.count);
    }
    for (std::size_t row = 0; row < e.count; ++row) {
      body.set_context("element " + e.name + " row " + std::to_string(row) + " of " + std::to_string(e.count));
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (!p.list_count_type) {
          Rational v = body.read(p.type);
          if (is_vertex) {
            if (int(k) == xyz[0]) mesh.vertices[row].x = std::move(v);
            else if (int(k) == xyz[1]) mesh.vertices[row].y = std::move(v);
            else if (int(k) == xyz[2]) mesh.vertices[row].z = std::move(v);
          }
          continue;
        }
        const std::size_t n = as_index(body.read(*p.list_count_type), name, "list length in element " + e.name);
        std::vector<std::size_t> items;
        for (std::size_t i = 0; i < n; ++i) {
          Rational v = body.read(p.type);
          if (int(k) == face_list) items.push_back(as_index(v, name, "face " + std::to_string(row)));
        }
        if (int(k) == face_list) {
          for (std::size_t idx : items)
            if (idx >= mesh.vertices.size())
              throw InputError(name + ": face " + std::to_string(row) + ": vertex index " + std::to_string(idx) +
                               " out of range");
          mesh.faces.push_back(std::move(items));
        }
      }
    }
  }
  body.finish();
  if (!have_vertices) throw InputError(name + ": PLY file has no vertex element");
  return mesh;
}

}  // namespace sdg
